// The lifting-surface A(k, M) of a swept cantilever surface (core/unsteady_aero/lifting_surface_aerodynamics.hpp).
#include "core/unsteady_aero/lifting_surface_aerodynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "core/unsteady_aero/tabulated_aerodynamics.hpp"
#include "tests/core/flutter/flutter_test_models.hpp"

namespace aeroresp::flutter {
namespace {

// SWS-1 (docs/catalog/sws-stabilizers.md §1): the elastic axis at 40 % runs from 4.0 in at
// the root to 15.75 in at the tip, so the leading edge is at 13.75 in at the tip (tan 1.1).
TEST(LiftingSurfaceAerodynamics, PlanformOfTheSwsStabilizer) {
  const TrapezoidalPlanform p = planform_of(test_models::sws1_planform());
  EXPECT_NEAR(p.leading_edge_x(p.semispan_m), 13.75 * 0.0254, 2e-4);  // tan(43 deg 14') rounds 0.94
  EXPECT_NEAR(p.trailing_edge_x(p.semispan_m), 18.75 * 0.0254, 2e-4);
  EXPECT_NEAR(p.aspect_ratio(), 2.0 * (1.0 + 2.0 / 3.0), 1e-9);  // the panel's 1 2/3, mirrored
}

// Eq. 1's rigid pitch is a streamwise rotation about the pitch axis: w = x - x_ea0 - d, dw/dx = 1
// at every point, inside and outside the root and tip normals.
TEST(LiftingSurfaceAerodynamics, PlanformModesKeepEquationOnesGeometry) {
  const SweptSurface s = test_models::sws1_planform();
  const double d = 0.061722;
  const AssumedModes modes(s.elastic_axis_length_m(), {1, 1, true, ShapeFamily::SeedPolynomials},
                           RigidPitch{s.sweep_rad, d, 0.0, 0.0});
  const std::vector<PlanformMode> m = planform_modes(s, modes);
  const double x_ea0 = 0.4 * s.root_chord_m;
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, {0.25, 0.01}, {0.3, 0.2}, {0.47, 0.317}, {0.36, 0.317}}) {
    const SurfaceDeflection pitch = m[2](x, y);
    EXPECT_NEAR(pitch.w, x - x_ea0 - d, 1e-12);
    EXPECT_NEAR(pitch.w_x, 1.0, 1e-12);
  }
  // The root leading edge lies ahead of the root normal through the elastic axis: clamped.
  EXPECT_EQ(m[0](0.0, 0.0).w, 0.0);
  EXPECT_EQ(m[1](0.0, 0.0).w, 0.0);
  // On the elastic axis at the tip: bending 1 and no twist contribution.
  const double y_tip = s.semispan_m, x_tip = x_ea0 + y_tip * std::tan(s.sweep_rad);
  EXPECT_NEAR(m[0](x_tip, y_tip).w, 1.0, 1e-12);
  EXPECT_NEAR(m[1](x_tip, y_tip).w, 0.0, 1e-12);
  EXPECT_NEAR(m[1](x_tip, y_tip).w_x, std::cos(s.sweep_rad), 1e-12);  // unit tip twist about the swept axis
}

// The p-k tables (tabulated_aerodynamics.hpp) on the flutter job's grid for the lifting surface
// (kLiftingSurfaceTable*) reproduce the Mach box A(k) of the 3-mode SWS-1 surface between their
// nodes: k^2 A at 50 points between the nodes (stride 7.37 node spacings in u = ln k + k/kappa)
// against the exact march, relative to the largest entry of k^2 A at that k, M 1.3 and 2.0,
// k 0.01-2. Measured 2.5e-5 (the default grid of 24 per decade and 0.05: 2.1e-6; 8 and 0.15:
// 1.2e-4; 6 and 0.2: 2.8e-4).
TEST(LiftingSurfaceAerodynamics, TablesOnTheJobsGridInterpolateTheMarchTo1e4) {
  const SweptSurface s = test_models::sws1_planform();
  const AssumedModes modes(s.elastic_axis_length_m(), {1, 1, true, ShapeFamily::SeedPolynomials},
                           RigidPitch{s.sweep_rad, 0.061722, 0.00115, 0.0});
  const auto exact = std::make_shared<const LiftingSurfaceAerodynamics>(s, modes, LiftingSurfaceOptions{16});
  const TabulatedAerodynamics::Function f = [exact](double k, double mach) { return (*exact)(k, mach); };
  const int ppd = kLiftingSurfaceTablePointsPerDecade;
  const double dk = kLiftingSurfaceTableMaxKStep;
  const TabulatedAerodynamics table(f, {1.3, 2.0}, 0.01, 2.0, ppd, dk);
  const double step = std::log(10.0) / ppd, kappa = dk / step;
  double worst = 0.0;
  int samples = 0;
  for (const double mach : {1.3, 2.0}) {
    for (double u = std::log(0.012) + 0.012 / kappa; u < std::log(1.9) + 1.9 / kappa; u += 7.37 * step / 4.0) {
      double lnk = u;  // k from u = ln k + k/kappa (Newton)
      for (int i = 0; i < 60; ++i) lnk -= (lnk + std::exp(lnk) / kappa - u) / (1.0 + std::exp(lnk) / kappa);
      const double k = std::exp(lnk);
      const Eigen::MatrixXcd e = k * k * f(k, mach), t = k * k * table(k, mach);
      worst = std::max(worst, (t - e).cwiseAbs().maxCoeff() / e.cwiseAbs().maxCoeff());
      ++samples;
    }
  }
  EXPECT_GT(samples, 40);
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(worst, 1e-7);  // between the nodes, not on them
}

// For a long unswept wing the lifting surface approaches supersonic strip theory (streamwise
// strips, local chord, Garrick & Rubinow): the tips' Mach cones cover a share ~ c/(beta s) of
// the span, so the difference shrinks as the span grows.
TEST(LiftingSurfaceAerodynamics, LongUnsweptWingApproachesSupersonicStrips) {
  const double mach = 2.0, k = 0.3;
  double previous = 1e300;
  for (const double semispan : {1.0, 4.0}) {
    SweptSurface s;
    s.semispan_m = semispan;
    s.root_chord_m = s.tip_chord_m = 0.25;
    s.sweep_rad = 0.0;
    s.elastic_axis_chord_fraction = 0.4;
    s.cg_chord_fraction = 0.45;
    s.mass_kg_per_m = {2.0, 0.0};
    s.inertia_kgm2_per_m = {0.01, 0.0};
    const AssumedModes modes(s.elastic_axis_length_m(), {1, 1, false, ShapeFamily::BeamEigenfunctions});
    SurfaceAerodynamicsOptions strips;
    strips.theory = AerodynamicTheory::Supersonic;
    strips.strips = StripMethod::StripTheory;
    strips.chord = AerodynamicChord::Local;
    strips.quadrature_points = 32;
    const Eigen::MatrixXcd a_strip = SurfaceAerodynamics(s, modes, strips)(k, mach);
    const Eigen::MatrixXcd a_surface = LiftingSurfaceAerodynamics(s, modes, {static_cast<int>(40 * semispan)})(k, mach);
    const double difference = (a_surface - a_strip).cwiseAbs().maxCoeff() / a_strip.cwiseAbs().maxCoeff();
    EXPECT_LT(difference, 0.6 * previous) << semispan;
    previous = difference;
  }
  EXPECT_LT(previous, 0.03);
}

TEST(LiftingSurfaceAerodynamics, NeedsSupersonicFlow) {
  const SweptSurface s = test_models::sws1_planform();
  const AssumedModes modes(s.elastic_axis_length_m(), {1, 1, false, ShapeFamily::SeedPolynomials});
  const LiftingSurfaceAerodynamics a(s, modes, {});
  EXPECT_THROW(a(0.1, 0.95), std::invalid_argument);
  EXPECT_THROW(a(0.0, 1.5), std::invalid_argument);
  EXPECT_NO_THROW(a(0.1, 1.35));  // subsonic leading edge (beta tan = 1.0): the diaphragm boxes
}

}  // namespace
}  // namespace aeroresp::flutter
