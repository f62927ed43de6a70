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

GrowthIntegralValues LiftGrowthIntegrals::integrand(double y) const {
  const double one_minus_f0 = 1.0 - indicial_lift(y);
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

GrowthIntegralValues RunningGrowthIntegrals::shifted_increment(double to) {
  const auto& rule = numerics::gauss_legendre(kShortNodes);
  const double width = to - gamma_;
  const double half = 0.5 * width, mid = gamma_ + half;
  const bool same_width = last_width_ > 0.0 && std::abs(width - last_width_) <= 1e-9 * width;
  GrowthIntegralValues sum;
  for (std::size_t k = 0; k < kShortNodes; ++k) {
    // A progression costs two direct evaluations to set up, so it is set up only once an
    // increment repeats the previous one's width, seeded where the previous node was: the
    // same state (and values) as if it had been seeded there, without paying for it on
    // series whose widths keep changing (Gauss nodes, a kernel's uneven nodes).
    double y = 0.0, f0 = 0.0;
    if (same_width) {
      if (!progressions_seeded_) nodes_[k] = IndicialLiftProgression(last_node_[k], last_width_);
      nodes_[k].advance();
      // The progression's own argument drifts from mid + half*node by rounding only.
      y = nodes_[k].argument();
      f0 = nodes_[k].value();
    } else {
      y = mid + half * rule.nodes[k];
      f0 = indicial_lift(y);  // = a progression's value at its seed
    }
    last_node_[k] = y;
    const double one_minus_f0 = 1.0 - f0;
    const double w = 1.0 / (1.0 + integrals_->alpha_ * y);
    const double w3 = w * w * w;
    const double weight = rule.weights[k] * half;
    sum.g += weight * one_minus_f0 * w3;
    sum.h += weight * one_minus_f0 * w3 * w;
    sum.i += weight * one_minus_f0 * w3 * w * w;
  }
  progressions_seeded_ = same_width;
  last_width_ = width;
  return sum;
}

const GrowthIntegralValues& RunningGrowthIntegrals::advance_to(double gamma) {
  if (gamma < gamma_) throw std::logic_error("running growth integrals must advance monotonically");
  const double from = std::min(gamma_, LiftGrowthIntegrals::kSettledArgument);
  const double to = std::min(gamma, LiftGrowthIntegrals::kSettledArgument);
  if (to > from && integrals_->is_short_panel(from, to) && from == gamma_) {
    value_ += shifted_increment(to);
  } else {
    value_ += integrals_->between(gamma_, gamma);
    last_width_ = -1.0;
  }
  gamma_ = gamma;
  return value_;
}

}  // namespace aeroresp::aero
