// The Mach box lifting surface against closed forms, limits and symmetries
// (docs/physics/lifting-surface.md).
#include "core/lifting_surface/mach_box_lifting_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "core/lifting_surface/mach_box_influence.hpp"
#include "core/unsteady_aero/piston_theory.hpp"
#include "core/unsteady_aero/supersonic_oscillating_airfoil.hpp"
#include "core/numerics/gauss_legendre.hpp"

namespace aeroresp::flutter {
namespace {

using cd = std::complex<double>;

double beta_of(double mach) { return std::sqrt(mach * mach - 1.0); }

// Steady lift-curve slope of the whole wing, per rad.
double lift_slope(const TrapezoidalPlanform& p, double mach, int boxes) {
  const MachBoxLiftingSurface surface(p, mach, boxes);
  const LiftingSurfaceSolution s = surface.solve(surface.sample(rigid_plunge_and_pitch(0.0)), 0.0);
  return -s.Q(0, 1).real() / p.half_area_m2();  // Q_h,alpha is the downward force per q alpha
}

TrapezoidalPlanform delta_wing(double tan_semi_apex) {
  return {1.0, 0.0, tan_semi_apex, std::atan(1.0 / tan_semi_apex)};
}

TEST(MachBoxInfluence, SteadyQuadratureEqualsTheClosedForm) {
  const Eigen::MatrixXcd table = mach_box_influence(12, 12, 0.0, 1.7);
  for (int m = 0; m < 12; ++m) {
    for (int n = 0; n <= m; ++n) {
      EXPECT_NEAR(table(m, n).real(), steady_mach_box_influence(m, n), 1e-8) << m << ", " << n;
      EXPECT_EQ(table(m, n).imag(), 0.0);
    }
    EXPECT_NEAR(steady_mach_box_influence(m, m + 1), 0.0, 1e-14);  // outside the Mach cone
  }
  EXPECT_NEAR(table(0, 0).real(), std::numbers::pi / 2.0, 1e-14);  // the receiver's own box: pi X over [0, 1/2]
}

// Summed over a whole row of boxes across the span the kernel is Garrick & Rubinow's
// two-dimensional one: Sum_n I(m, n) = pi Int_row e^{-i w X} J0(w X / M) dX.
TEST(MachBoxInfluence, RowSumIsTheTwoDimensionalBesselKernel) {
  for (const double w : {0.3, 1.0, 2.5}) {
    const double mach = 1.4;
    const Eigen::MatrixXcd table = mach_box_influence(10, 10, w, mach);
    for (int m = 0; m < 10; ++m) {
      cd row = table(m, 0);
      for (int n = 1; n <= m; ++n) row += 2.0 * table(m, n);
      const double lo = std::max(0.0, m - 0.5), hi = m + 0.5;
      cd exact = 0.0;
      const auto& rule = numerics::gauss_legendre(32);
      for (std::size_t g = 0; g < rule.nodes.size(); ++g) {
        const double x = 0.5 * (lo + hi) + 0.5 * (hi - lo) * rule.nodes[g];
        exact += 0.5 * (hi - lo) * rule.weights[g] * std::numbers::pi * std::cyl_bessel_j(0.0, w * x / mach) * std::polar(1.0, -w * x);
      }
      EXPECT_LT(std::abs(row - exact), 1e-7 * std::abs(exact) + 1e-12) << "w " << w << " m " << m;
    }
  }
}

// Rectangular wing with the tip Mach cones not crossing (beta A >= 1): C_La = (4/beta)(1 - 1/(2 beta A)).
// The Mach box method converges to it like 1/N (N boxes across the semispan): the error halves
// as N doubles, so the Richardson value 2 C(2N) - C(N) is within 0.15 %.
TEST(MachBoxLiftingSurface, RectangularWingLiftSlopeConvergesToTheClosedForm) {
  struct Case {
    double mach, semispan;
    int finest;
  };
  for (const Case c : {Case{1.5, 1.0, 64}, Case{2.0, 0.5 / beta_of(2.0) * 1.0001, 32}, Case{1.2, 1.0, 32}}) {
    const TrapezoidalPlanform p{1.0, 1.0, c.semispan, 0.0};
    const double beta = beta_of(c.mach), aspect = p.aspect_ratio();
    ASSERT_GE(beta * aspect, 1.0);
    const double exact = 4.0 / beta * (1.0 - 1.0 / (2.0 * beta * aspect));
    double previous_error = 0.0, previous = 0.0;
    for (int boxes = 8; boxes <= c.finest; boxes *= 2) {
      const double slope = lift_slope(p, c.mach, boxes);
      const double error = slope / exact - 1.0;
      EXPECT_GT(error, 0.0);
      if (boxes > 8) {
        EXPECT_GT(previous_error / error, 1.8) << "M " << c.mach << " boxes " << boxes;
        EXPECT_LT(previous_error / error, 2.4) << "M " << c.mach << " boxes " << boxes;
        if (boxes == c.finest) {
          EXPECT_NEAR((2.0 * slope - previous) / exact, 1.0, 0.0015) << "M " << c.mach;
        }
      }
      previous_error = error;
      previous = slope;
    }
    EXPECT_LT(previous_error, 0.012) << "M " << c.mach;
  }
}

TEST(MachBoxLiftingSurface, DeltaWingWithSupersonicLeadingEdgesHasAckeretsLiftSlope) {
  for (const double mach : {2.5, 3.0}) {
    const double beta = beta_of(mach);
    const TrapezoidalPlanform p = delta_wing(0.5);  // beta tan(eps) = 1.15, 1.41
    ASSERT_GT(beta * 0.5, 1.0);
    EXPECT_NEAR(lift_slope(p, mach, 48) / (4.0 / beta), 1.0, 0.004) << mach;
  }
}

// Stewart (NACA TN 1097, 1946): C_La = 2 pi tan(eps) / E(sqrt(1 - beta^2 tan^2 eps)) for
// subsonic leading edges; the flow is conical, so the centre of pressure is at 2/3 of the root chord.
TEST(MachBoxLiftingSurface, DeltaWingWithSubsonicLeadingEdgesHasStewartsLiftSlope) {
  const double mach = 1.5, beta = beta_of(mach);
  for (const double beta_tan : {0.3, 0.56, 0.8}) {
    const double tan_eps = beta_tan / beta;
    const TrapezoidalPlanform p = delta_wing(tan_eps);
    const double stewart = 2.0 * std::numbers::pi * tan_eps / std::comp_ellint_2(std::sqrt(1.0 - beta_tan * beta_tan));
    const MachBoxLiftingSurface surface(p, mach, 40);
    const LiftingSurfaceSolution s = surface.solve(surface.sample(rigid_plunge_and_pitch(0.0)), 0.0);
    EXPECT_NEAR(-s.Q(0, 1).real() / p.half_area_m2() / stewart, 1.0, 0.03) << beta_tan;
    // x_cp = x_axis + Q_aa / Q_ha with the axis at the apex.
    EXPECT_NEAR(s.Q(1, 1).real() / s.Q(0, 1).real(), 2.0 / 3.0, 0.006) << beta_tan;
  }
}

// Brown's / Ursell & Ward's reverse-flow theorem: in steady supersonic flow a flat wing at an
// angle of attack has the same lift in forward and reversed flow. Reversing a delta wing makes
// its subsonic leading edges subsonic trailing edges, so this checks the wake boxes too.
TEST(MachBoxLiftingSurface, ReversedFlowGivesTheSameLiftSlope) {
  const double mach = 1.5, tan_eps = 0.5;  // beta tan(eps) = 0.56: subsonic edges
  const TrapezoidalPlanform forward = delta_wing(tan_eps);
  const TrapezoidalPlanform reversed{1.0, 0.0, tan_eps, 0.0};  // unswept leading edge, swept-forward trailing edges
  ASSERT_GT(-reversed.tan_sweep_te(), beta_of(mach));  // the trailing edges are subsonic
  EXPECT_NEAR(lift_slope(reversed, mach, 40) / lift_slope(forward, mach, 40), 1.0, 0.03);
  // A trapezoid and its reverse (supersonic leading edge, subsonic trailing edge).
  const TrapezoidalPlanform swept{1.0, 0.5, 1.0, std::atan(0.6)};
  const TrapezoidalPlanform swept_reversed{1.0, 0.5, 1.0, std::atan(-swept.tan_sweep_te())};
  EXPECT_NEAR(lift_slope(swept_reversed, 1.3, 40) / lift_slope(swept, 1.3, 40), 1.0, 0.02);
}

// Unswept rectangular wing: a strip inboard of the tip's Mach cone is two-dimensional, so its
// sectional generalized forces are Garrick & Rubinow's (supersonic_coefficients, exact
// kernel), for plunge and pitch about the quarter chord; the error falls with the box count.
TEST(MachBoxLiftingSurface, StripsAwayFromTheTipsApproachTheTwoDimensionalCoefficients) {
  const TrapezoidalPlanform p{2.0, 2.0, 4.0, 0.0};  // b = 1
  for (const double mach : {1.3, 2.0}) {
    for (const double k : {0.1, 0.5, 1.0}) {
      const OscillatoryCoefficients c = supersonic_coefficients(k, mach);
      Eigen::Matrix2cd exact;
      exact << c.L_h, c.L_alpha, c.M_h, c.M_alpha;
      double previous = 1e300;
      for (const int boxes : {20, 40, 80}) {
        const MachBoxLiftingSurface surface(p, mach, boxes);
        const LiftingSurfaceSolution s = surface.solve(surface.sample(rigid_plunge_and_pitch(0.5)), k);
        ASSERT_LT(surface.grid().strips[0].y_m + 2.0 / beta_of(mach), 4.0);  // outside the tip's cone
        const Eigen::Matrix2cd a = s.strip_Q[0] / surface.grid().dy_m / (2.0 * std::numbers::pi * k * k);
        const double error = (a - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff();
        EXPECT_LT(error, 1.5 * previous) << "M " << mach << " k " << k << " boxes " << boxes;
        previous = std::min(previous, error);
        if (boxes == 80) {
          EXPECT_LT(error, 0.004) << "M " << mach << " k " << k;
        }
      }
    }
  }
}

// The generalized forces are bilinear: Q of a combination of modes is the combination of the
// columns and rows, and the strips sum to the total.
TEST(MachBoxLiftingSurface, GeneralizedForcesAreBilinearAndStripsSumToTheTotal) {
  const TrapezoidalPlanform p{1.0, 0.4, 1.2, 0.6};
  const MachBoxLiftingSurface surface(p, 1.6, 12);
  std::vector<PlanformMode> modes = rigid_plunge_and_pitch(0.3);
  modes.push_back([](double x, double y) { return SurfaceDeflection{y * y + 0.5 * x * y, 0.5 * y}; });
  const std::vector<PlanformMode> base = modes;
  modes.push_back([base](double x, double y) {
    const SurfaceDeflection a = base[1](x, y), b = base[2](x, y);
    return SurfaceDeflection{2.0 * a.w - b.w, 2.0 * a.w_x - b.w_x};
  });
  const LiftingSurfaceSolution s = surface.solve(surface.sample(modes), 2.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(s.Q(i, 3) - (2.0 * s.Q(i, 1) - s.Q(i, 2))), 1e-12 * s.Q.cwiseAbs().maxCoeff());
    EXPECT_LT(std::abs(s.Q(3, i) - (2.0 * s.Q(1, i) - s.Q(2, i))), 1e-12 * s.Q.cwiseAbs().maxCoeff());
  }
  Eigen::MatrixXcd total = Eigen::MatrixXcd::Zero(4, 4);
  for (const Eigen::MatrixXcd& q : s.strip_Q) total += q;
  EXPECT_LT((total - s.Q).cwiseAbs().maxCoeff(), 1e-13 * s.Q.cwiseAbs().maxCoeff());
  // Steady plunge is no motion at all.
  const LiftingSurfaceSolution steady = surface.solve(surface.sample(modes), 0.0);
  EXPECT_EQ(steady.Q.col(0).cwiseAbs().maxCoeff(), 0.0);
}

// Low frequency: the lifting surface's damping-in-plunge term at small omega is the
// steady lift slope (Q_hh ~ -i omega/U C_La S: plunge velocity acts as an angle of attack).
TEST(MachBoxLiftingSurface, QuasiSteadyPlungeIsTheSteadyLiftSlope) {
  const TrapezoidalPlanform p{1.0, 0.5, 1.0, std::atan(0.8)};
  const MachBoxLiftingSurface surface(p, 1.8, 24);
  const SampledModes modes = surface.sample(rigid_plunge_and_pitch(0.0));
  const double omega = 1e-4;
  const LiftingSurfaceSolution slow = surface.solve(modes, omega);
  const LiftingSurfaceSolution steady = surface.solve(modes, 0.0);
  EXPECT_NEAR(slow.Q(0, 0).imag() / omega, steady.Q(0, 1).real(), 1e-6 * std::abs(steady.Q(0, 1).real()));
}

TEST(MachBoxLiftingSurface, RejectsBadInput) {
  EXPECT_THROW(MachBoxLiftingSurface(TrapezoidalPlanform{1.0, 1.0, 1.0, 0.0}, 0.9, 10), std::invalid_argument);
  EXPECT_THROW(MachBoxLiftingSurface(TrapezoidalPlanform{1.0, 1.0, 1.0, 0.0}, 1.5, 1), std::invalid_argument);
  EXPECT_THROW(MachBoxLiftingSurface(TrapezoidalPlanform{-1.0, 1.0, 1.0, 0.0}, 1.5, 10), std::invalid_argument);
  EXPECT_THROW(mach_box_influence(3, 3, -1.0, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace aeroresp::flutter

namespace aeroresp::flutter {
namespace {

// Thickness by local piston theory on the Mach box pressures (LocalPistonThickness): the
// steady centre of pressure of a pitching rectangular wing of large aspect ratio (8, where
// the Mach box is near two-dimensional) moves forward by what second-order piston theory gives
// a double-wedge strip. Piston theory (Ashley & Zartarian 1956): Delta p = 2 rho a W [1 + kappa
// dz_t/dx], kappa = (gamma + 1) M / 2; for a double wedge of t/c = tau with its ridge at
// mid-chord, dz_t/dx = +-tau and the centre of pressure of a uniform load moves by
// -kappa tau c / 4 = -(gamma + 1) M tau c / 8. The strip theory the service already has
// (piston_theory_coefficients, second order against first) gives the same shift, checked here
// too; the Mach box's agrees within 4 % at 48 boxes across the semispan (its tip regions, where
// the load is not uniform, and the box resolution of the ridge).
TEST(MachBoxThickness, SteadyCentreOfPressureMovesForwardAsSecondOrderPistonTheory) {
  const double chord = 1.0, mach = 2.0, tau = 0.06;
  const TrapezoidalPlanform wing{chord, chord, 4.0 * chord, 0.0};
  const MachBoxLiftingSurface surface(wing, mach, 48);
  const SampledModes modes = surface.sample(rigid_plunge_and_pitch(0.0));
  const auto centre_of_pressure = [&](double thickness_ratio) {
    const LiftingSurfaceSolution s = surface.solve(modes, 0.0, {thickness_ratio, 0.5, 1.4});
    return s.Q(1, 1).real() / s.Q(0, 1).real();  // moment about the leading edge over lift, per alpha
  };
  const double flat = centre_of_pressure(0.0), thick = centre_of_pressure(tau);
  const double piston_shift = -(1.4 + 1.0) * mach * tau * chord / 8.0;
  EXPECT_NEAR(flat / chord, 0.5, 0.03);  // the flat plate's centre of pressure near mid-chord
  EXPECT_NEAR((thick - flat) / piston_shift, 1.0, 0.04);
  // Strip second-order piston theory: M_alpha/L_alpha about the quarter chord in semichords, its
  // steady (k -> 0) parts J1/J0, changed by thickness by the same -kappa tau / 2 semichords.
  AirfoilSection section;
  section.thickness_ratio = tau;
  const double k = 1e-4;
  const auto strip_centre = [&](bool second) {
    const OscillatoryCoefficients c = piston_theory_coefficients(k, mach, second, section);
    return (c.M_alpha / c.L_alpha).real();
  };
  const double strip_shift_semichords = strip_centre(true) - strip_centre(false);
  EXPECT_NEAR(strip_shift_semichords * 0.5 * chord / piston_shift, 1.0, 1e-3);
  // The lift is unchanged (the factor averages to 1 over a symmetric double wedge).
  const LiftingSurfaceSolution a = surface.solve(modes, 0.0), b = surface.solve(modes, 0.0, {tau, 0.5, 1.4});
  EXPECT_NEAR(b.Q(0, 1).real() / a.Q(0, 1).real(), 1.0, 0.01);
}

// The correction is linear in t/c and vanishes with it; unsteady too.
TEST(MachBoxThickness, IsLinearInThicknessAndZeroForTheFlatPlate) {
  const TrapezoidalPlanform wing{0.254, 0.127, 0.3175, 0.8};
  const MachBoxLiftingSurface surface(wing, 1.935, 16);
  const SampledModes modes = surface.sample(rigid_plunge_and_pitch(0.15));
  const LiftingSurfaceSolution flat = surface.solve(modes, 8.0), zero = surface.solve(modes, 8.0, {0.0, 0.5, 1.4});
  EXPECT_EQ((flat.Q - zero.Q).norm(), 0.0);
  const Eigen::MatrixXcd d1 = surface.solve(modes, 8.0, {0.03, 0.5, 1.4}).Q - flat.Q;
  const Eigen::MatrixXcd d2 = surface.solve(modes, 8.0, {0.06, 0.5, 1.4}).Q - flat.Q;
  EXPECT_GT(d1.norm(), 1e-3 * flat.Q.norm());
  EXPECT_NEAR((d2 - 2.0 * d1).norm() / d2.norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace aeroresp::flutter
