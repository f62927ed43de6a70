#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "core/aero/indicial_lift.hpp"
// The lift-growth integrals of CR-326 App. II:
//   G(g; a) = int_0^g (1 - f0(y)) / (1 + a y)^3 dy      (II-19)
//   H(g; a) = int_0^g (1 - f0(y)) / (1 + a y)^4 dy      (II-26)
//   I(g; a) = int_0^g (1 - f0(y)) / (1 + a y)^5 dy      (II-37)
// with a = M beta of a conic region. They carry everything unsteady in the closed-form growth
// functions; the rest is geometry. No elementary antiderivative exists, so they are integrated
// numerically with Gauss-Legendre panels small against the scales of f0 and of (1 + a y)^-p,
// which is exact to rounding for these analytic integrands.

namespace aeroresp::aero {

struct GrowthIntegralValues {
  double g = 0.0, h = 0.0, i = 0.0;

  GrowthIntegralValues& operator+=(const GrowthIntegralValues& o) {
    g += o.g; h += o.h; i += o.i;
    return *this;
  }
  friend GrowthIntegralValues operator-(GrowthIntegralValues a, const GrowthIntegralValues& b) {
    a.g -= b.g; a.h -= b.h; a.i -= b.i;
    return a;
  }
};

class LiftGrowthIntegrals {
 public:
  // alpha = M beta > 0 (expanding cones). Throws std::invalid_argument otherwise.
  explicit LiftGrowthIntegrals(double alpha);

  double alpha() const { return alpha_; }
  // Integrands G', H', I' (II-44)-(II-46).
  GrowthIntegralValues integrand(double y) const;
  // The same from f0(y) already known.
  GrowthIntegralValues integrand(double y, double f0) const;
  // The same and their slopes d/dy (from f0 and f0' of one evaluation), for y > 0.
  void integrand_and_slope(double y, GrowthIntegralValues& value, GrowthIntegralValues& slope) const;
  // Integral from `from` to `to` (to >= from >= 0).
  GrowthIntegralValues between(double from, double to) const;
  GrowthIntegralValues at(double gamma) const { return between(0.0, gamma); }
  // Limits as gamma -> infinity (a region starting from an apex, CR-326's first region).
  const GrowthIntegralValues& at_infinity() const { return at_infinity_; }

  // Beyond this reduced time 1 - f0 < 1e-18: the integrals have reached their limits.
  static constexpr double kSettledArgument = 220.0;

 private:
  friend class RunningGrowthIntegrals;
  double panel_width(double y) const;
  // Increments this short are integrated with the three-point rule.
  bool is_short_panel(double from, double to) const;
  double alpha_;
  GrowthIntegralValues at_infinity_;
};

// How the increments of a RunningGrowthIntegrals repeat, so that it can carry f0 at their
// Gauss nodes from one increment to the next of the same shape (IndicialLiftProgression)
// instead of evaluating it: a series on a uniform grid repeats its increment every step
// (period 1); the Gauss nodes of equal intervals, taken in order, repeat after as many
// increments as an interval has nodes.
struct IncrementPattern {
  std::size_t period = 1;
  // Also carry increments a full six-node panel wide (besides the short three-node ones): a
  // band's forcing grid in reduced time, a kernel's node-to-node increments (what
  // GrowthFunctions::series takes). Off, a full panel is integrated directly.
  bool full_panels = false;
};

// Accumulates G, H, I along a nondecreasing sequence of arguments, one increment at a time:
// the cost of a growth-function series is then one short panel per time step.
class RunningGrowthIntegrals {
 public:
  explicit RunningGrowthIntegrals(const LiftGrowthIntegrals& integrals, IncrementPattern pattern = {});
  // Value at gamma; gamma must not decrease between calls (throws std::logic_error otherwise).
  // An increment of the same width as the one `period` increments before, shifted by the same
  // amount as that one was from its own predecessor, reuses that one's Gauss nodes, shifted.
  const GrowthIntegralValues& advance_to(double gamma);

 private:
  static constexpr std::size_t kMaxPanelNodes = 6;
  // One phase of the pattern: the last increment taken in it, and f0 carried along its nodes.
  struct Phase {
    double width = -1.0;  // none yet, or not a single panel
    double from = 0.0;
    std::size_t node_count = 0;
    std::array<double, kMaxPanelNodes> node{};  // the node arguments
    std::array<IndicialLiftProgression, kMaxPanelNodes> progression;
    bool seeded = false;  // `progression` holds f0 at `node`
  };
  GrowthIntegralValues single_panel_increment(double from, double to, std::size_t node_count);
  const LiftGrowthIntegrals* integrals_;
  IncrementPattern pattern_;
  double gamma_ = 0.0;
  GrowthIntegralValues value_;
  std::size_t increments_ = 0;
  std::vector<Phase> phases_;
};

// The integrands G', H', I' at a nondecreasing sequence of arguments, f0 carried from one to
// the next along equal increments (IndicialLiftProgression) rather than evaluated: what a
// growth-function series of an impulse needs at each time besides the integrals (the rates of
// the regions' moments). As for RunningGrowthIntegrals' nodes, a progression is set up only
// once an increment repeats the one before (widths within 1e-9), and one whose argument strays
// from the one asked for by more than its rounding is seeded again there.
class RunningGrowthIntegrand {
 public:
  explicit RunningGrowthIntegrand(const LiftGrowthIntegrals& integrals) : integrals_(&integrals) {}
  GrowthIntegralValues at(double y);

 private:
  const LiftGrowthIntegrals* integrals_;
  IndicialLiftProgression progression_;
  double last_ = 0.0, step_ = 0.0;
  bool has_last_ = false, carried_ = false;
};

}  // namespace aeroresp::aero
