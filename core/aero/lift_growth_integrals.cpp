#include "core/aero/lift_growth_integrals.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/aero/indicial_lift.hpp"
#include "core/numerics/gauss_legendre.hpp"

namespace aeroresp::aero {
namespace {
// Six nodes (exact to degree 11) on full panels; three (degree 5) on the short increments a
// time series takes, where panel width times the integrand's rate scale is below 0.1 and the
// three-point error is below 1e-11 relative.
constexpr std::size_t kNodes = 6;
constexpr std::size_t kShortNodes = 3;
constexpr double kShortPanel = 0.1;
}

LiftGrowthIntegrals::LiftGrowthIntegrals(double alpha) : alpha_(alpha) {
  if (!(alpha > 0.0) || !std::isfinite(alpha)) {
    throw std::invalid_argument("lift-growth integrals need alpha = M beta > 0");
  }
  at_infinity_ = between(0.0, kSettledArgument);
}

GrowthIntegralValues LiftGrowthIntegrals::integrand(double y) const { return integrand(y, indicial_lift(y)); }

GrowthIntegralValues LiftGrowthIntegrals::integrand(double y, double f0) const {
  const double one_minus_f0 = 1.0 - f0;
  const double w = 1.0 / (1.0 + alpha_ * y);
  const double w3 = w * w * w;
  return {one_minus_f0 * w3, one_minus_f0 * w3 * w, one_minus_f0 * w3 * w * w};
}

void LiftGrowthIntegrals::integrand_and_slope(double y, GrowthIntegralValues& value, GrowthIntegralValues& slope) const {
  const IndicialLiftValue f0 = luke_indicial_lift(y);
  const double one_minus_f0 = 1.0 - f0.value;
  const double w = 1.0 / (1.0 + alpha_ * y);
  const double w3 = w * w * w;
  value = {one_minus_f0 * w3, one_minus_f0 * w3 * w, one_minus_f0 * w3 * w * w};
  // d/dy [(1 - f0) w^p] = -f0' w^p - p alpha (1 - f0) w^(p+1), w' = -alpha w^2.
  const double a = alpha_ * one_minus_f0;
  slope = {-f0.derivative * w3 - 3.0 * a * w3 * w, -f0.derivative * w3 * w - 4.0 * a * w3 * w * w,
           -f0.derivative * w3 * w * w - 5.0 * a * w3 * w * w * w};
}

double LiftGrowthIntegrals::panel_width(double y) const {
  // Small against the decay lengths of f0 (about 1) and of (1 + a y)^-5 (about (1 + a y)/(5 a)).
  const double weight_scale = (1.0 + alpha_ * y) / (5.0 * alpha_);
  return std::clamp(std::min(0.5 + 0.05 * y, weight_scale), 0.02, 4.0);
}

bool LiftGrowthIntegrals::is_short_panel(double from, double to) const {
  const double rate_scale = std::max(1.0, 5.0 * alpha_ / (1.0 + alpha_ * from));
  return (to - from) * rate_scale < kShortPanel;
}

GrowthIntegralValues LiftGrowthIntegrals::between(double from, double to) const {
  GrowthIntegralValues sum;
  from = std::min(from, kSettledArgument);
  to = std::min(to, kSettledArgument);
  if (!(to > from)) return sum;
  const auto& full = numerics::gauss_legendre(kNodes);
  const auto& short_rule = numerics::gauss_legendre(kShortNodes);
  double a = from;
  while (a < to) {
    const double b = std::min(to, a + panel_width(a));
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    const auto& rule = is_short_panel(a, b) ? short_rule : full;
    for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
      GrowthIntegralValues v = integrand(mid + half * rule.nodes[k]);
      const double w = rule.weights[k] * half;
      sum.g += w * v.g;
      sum.h += w * v.h;
      sum.i += w * v.i;
    }
    a = b;
  }
  return sum;
}

RunningGrowthIntegrals::RunningGrowthIntegrals(const LiftGrowthIntegrals& integrals, IncrementPattern pattern)
    : integrals_(&integrals), pattern_(pattern), phases_(std::max<std::size_t>(1, pattern.period)) {}

GrowthIntegralValues RunningGrowthIntegrals::single_panel_increment(double from, double to, std::size_t node_count) {
  const auto& rule = numerics::gauss_legendre(node_count);
  const double width = to - from;
  const double half = 0.5 * width, mid = from + half;
  Phase& phase = phases_[increments_ % phases_.size()];
  const bool same_shape = phase.width > 0.0 && phase.node_count == node_count && std::abs(width - phase.width) <= 1e-9 * width;
  const double shift = from - phase.from;
  // A progression costs two direct evaluations to set up, so it is set up only once an
  // increment repeats its phase's previous one, seeded where that one's nodes were: the same
  // state (and values) as if it had been seeded there, without paying for it on series whose
  // increments keep changing (a kernel's uneven nodes). Its argument must stay on the node:
  // widths equal to 1e-9 need not be equal shifts, and a progression stepping by a shift a
  // part in 1e10 off would walk away from the nodes, so one that has strayed by more than
  // its rounding is seeded again where the node is.
  const bool carried = same_shape && shift > 0.0;
  GrowthIntegralValues sum;
  for (std::size_t k = 0; k < node_count; ++k) {
    const double y = mid + half * rule.nodes[k];
    double f0 = 0.0;
    if (carried) {
      IndicialLiftProgression& progression = phase.progression[k];
      if (phase.seeded) {
        progression.advance();
        if (std::abs(progression.argument() - y) > 1e-13 * std::max(1.0, y)) progression = IndicialLiftProgression(y, shift);
      } else {
        progression = IndicialLiftProgression(phase.node[k], shift);
        progression.advance();
      }
      f0 = progression.value();
    } else {
      f0 = indicial_lift(y);  // = a progression's value at its seed
    }
    phase.node[k] = y;
    const double one_minus_f0 = 1.0 - f0;
    const double w = 1.0 / (1.0 + integrals_->alpha_ * y);
    const double w3 = w * w * w;
    const double weight = rule.weights[k] * half;
    sum.g += weight * one_minus_f0 * w3;
    sum.h += weight * one_minus_f0 * w3 * w;
    sum.i += weight * one_minus_f0 * w3 * w * w;
  }
  phase.seeded = carried;
  phase.width = width;
  phase.from = from;
  phase.node_count = node_count;
  return sum;
}

const GrowthIntegralValues& RunningGrowthIntegrals::advance_to(double gamma) {
  if (gamma < gamma_) throw std::logic_error("running growth integrals must advance monotonically");
  const double from = std::min(gamma_, LiftGrowthIntegrals::kSettledArgument);
  const double to = std::min(gamma, LiftGrowthIntegrals::kSettledArgument);
  if (to > from && from == gamma_ && integrals_->is_short_panel(from, to)) {
    value_ += single_panel_increment(from, to, kShortNodes);
  } else if (to > from && from == gamma_ && pattern_.full_panels && to - from <= integrals_->panel_width(from)) {
    value_ += single_panel_increment(from, to, kNodes);  // what between() takes for it
  } else {
    value_ += integrals_->between(gamma_, gamma);
    phases_[increments_ % phases_.size()].width = -1.0;
  }
  ++increments_;
  gamma_ = gamma;
  return value_;
}

GrowthIntegralValues RunningGrowthIntegrand::at(double y) {
  if (has_last_ && y < last_) throw std::logic_error("a running growth integrand must advance monotonically");
  const double step = has_last_ ? y - last_ : 0.0;
  const bool repeats = has_last_ && step > 0.0 && std::abs(step - step_) <= 1e-9 * step;
  double f0 = 0.0;
  if (repeats && last_ >= 0.0 && y <= 400.0) {  // beyond 400, f0 = 1 costs nothing (indicial_lift)
    if (carried_) {
      progression_.advance();
      if (std::abs(progression_.argument() - y) > 1e-13 * std::max(1.0, y)) progression_ = IndicialLiftProgression(y, step);
    } else {
      progression_ = IndicialLiftProgression(last_, step);
      progression_.advance();
      carried_ = true;
    }
    f0 = progression_.value();
  } else {
    f0 = indicial_lift(y);
    carried_ = false;
  }
  step_ = step;
  last_ = y;
  has_last_ = true;
  return integrals_->integrand(y, f0);
}

}  // namespace aeroresp::aero
