#include "core/flutter/assumed_modes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace aeroresp::flutter {
namespace {

// A uniform cantilever: l = 2 m, m = 3 kg/m, I_alpha = 0.4 kg m, EI = 5e4 N m^2, GJ = 2e3 N m^2.
CantileverBeam uniform_beam() {
  CantileverBeam beam;
  beam.length_m = 2.0;
  beam.root_semichord_m = 0.5;
  beam.mass_kg_per_m = {3.0, 0.0};
  beam.inertia_kgm2_per_m = {0.4, 0.0};
  beam.bending_stiffness_nm2 = {5.0e4, 0.0};
  beam.torsion_stiffness_nm2 = {2.0e3, 0.0};
  return beam;
}

double bending_scale(const CantileverBeam& b) {
  return std::sqrt(b.bending_stiffness_nm2.root / (b.mass_kg_per_m.root * std::pow(b.length_m, 4)));
}
double torsion_scale(const CantileverBeam& b) {
  return std::sqrt(b.torsion_stiffness_nm2.root / (b.inertia_kgm2_per_m.root * b.length_m * b.length_m));
}

Eigen::VectorXd frequencies(const CantileverBeam& beam, const ModeSelection& selection) {
  const AssumedModes modes(beam.length_m, selection);
  return natural_frequencies_rad_s(generalized_mass(beam, modes), rayleigh_ritz_stiffness(beam, modes));
}

TEST(AssumedModes, UniformCantileverBeamFunctionsGiveTheClosedFormFrequencies) {
  // Clamped-free beam omega_j = (beta_j l)^2 sqrt(EI/(m l^4)), (beta l) = 1.8751, 4.6941, 7.8548,
  // 10.9955; uniform shaft omega_j = (2j-1)(pi/2) sqrt(GJ/(I l^2)).
  const CantileverBeam beam = uniform_beam();
  const Eigen::VectorXd bending = frequencies(beam, {4, 0, false, ShapeFamily::BeamEigenfunctions});
  const double beta[] = {1.875104068712, 4.694091132974, 7.854757438238, 10.995540734876};
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(bending(j) / bending_scale(beam), beta[j] * beta[j], 1e-8 * beta[j] * beta[j]) << j;
  }
  const Eigen::VectorXd torsion = frequencies(beam, {0, 3, false, ShapeFamily::BeamEigenfunctions});
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(torsion(j) / torsion_scale(beam), (2 * j + 1) * std::numbers::pi / 2.0, 1e-9) << j;
  }
}

TEST(AssumedModes, BeamFunctionsAreMassOrthogonalOnAUniformBeam) {
  const CantileverBeam beam = uniform_beam();
  const AssumedModes modes(beam.length_m, {3, 2, false, ShapeFamily::BeamEigenfunctions});
  const Eigen::MatrixXd m = generalized_mass(beam, modes);
  // Bending modes: int phi_i phi_j = l/4 * delta_ij for tip-normalized clamped-free modes
  // (|phi(1)| = 2 in the classical normalization where int phi^2 = l); shaft modes l/2.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(m(i, i), 3.0 * beam.length_m / 4.0, 1e-9);
    for (int j = 0; j < i; ++j) EXPECT_NEAR(m(i, j), 0.0, 1e-9);
  }
  EXPECT_NEAR(m(3, 3), 0.4 * beam.length_m / 2.0, 1e-12);
  EXPECT_NEAR(m(3, 4), 0.0, 1e-12);
  EXPECT_NEAR(m(0, 3), 0.0, 1e-12);  // x_alpha = 0: no bending-torsion inertia coupling
}

TEST(AssumedModes, PowerSeriesRayleighRitzConvergesFromAboveToTheBeamFrequency) {
  // One term eta^2: omega^2 = EI int 4 / (m l^4 int eta^4) = 20 (m l^4/EI units); more terms
  // approach 1.8751^2 = 3.5160 from above, monotonically (Rayleigh-Ritz upper bounds).
  const CantileverBeam beam = uniform_beam();
  const double exact = 1.875104068712 * 1.875104068712;
  double previous_error = 1e9;
  for (int terms = 1; terms <= 4; ++terms) {
    const double omega = frequencies(beam, {terms, 0, false, ShapeFamily::PowerSeries})(0) / bending_scale(beam);
    if (terms == 1) EXPECT_NEAR(omega, std::sqrt(20.0), 1e-12);
    const double error = omega - exact;
    EXPECT_GT(error, -1e-9) << terms;
    EXPECT_LT(error, previous_error) << terms;
    previous_error = error;
  }
  EXPECT_LT(previous_error / exact, 1e-4);
  // Torsion: one term eta gives sqrt(3) against pi/2; three terms within 0.1 %.
  EXPECT_NEAR(frequencies(beam, {0, 1, false, ShapeFamily::PowerSeries})(0) / torsion_scale(beam), std::sqrt(3.0),
              1e-12);
  EXPECT_NEAR(frequencies(beam, {0, 3, false, ShapeFamily::PowerSeries})(0) / torsion_scale(beam), std::numbers::pi / 2.0,
              1e-3 * std::numbers::pi / 2.0);
}

TEST(AssumedModes, TaperedBeamFrequencyConvergesWithMoreModes) {
  // The seed's taper (lambda = 1/2, m ~ c^2, EI ~ c^4): no closed form, but the two families
  // must converge to the same first bending frequency, from above.
  CantileverBeam beam = uniform_beam();
  beam.taper_ratio = 0.5;
  beam.mass_kg_per_m.exponent = 2.0;
  beam.inertia_kgm2_per_m.exponent = 4.0;
  beam.bending_stiffness_nm2.exponent = 4.0;
  beam.torsion_stiffness_nm2.exponent = 4.0;
  const double power4 = frequencies(beam, {4, 0, false, ShapeFamily::PowerSeries})(0);
  const double beam4 = frequencies(beam, {4, 0, false, ShapeFamily::BeamEigenfunctions})(0);
  const double beam1 = frequencies(beam, {1, 0, false, ShapeFamily::BeamEigenfunctions})(0);
  EXPECT_NEAR(power4, beam4, 2e-4 * beam4);
  EXPECT_GT(beam1, beam4);
  // Taper stiffens the cantilever relative to its root properties (less tip mass).
  EXPECT_GT(beam4 / bending_scale(beam), 1.875104068712 * 1.875104068712);
}

TEST(AssumedModes, SeedSecondBendingShapeMeetsItsThreeConditions) {
  // Eq. (42): cantilever root (F = F' = 0), node at 75 % span, tip 1, orthogonal to eta^2
  // under the stabilizers' mass law m ~ (1 - eta/2)^2.
  const AssumedModes modes(1.0, {2, 0, false, ShapeFamily::SeedPolynomials});
  EXPECT_EQ(modes.sample(1, 0.0).plunge, 0.0);
  EXPECT_EQ(modes.sample(1, 0.0).plunge_slope, 0.0);
  EXPECT_NEAR(modes.sample(1, 0.75).plunge, 0.0, 1e-3);
  EXPECT_NEAR(modes.sample(1, 1.0).plunge, 1.0, 1e-12);
  CantileverBeam beam = uniform_beam();
  beam.length_m = 1.0;
  beam.taper_ratio = 0.5;
  beam.mass_kg_per_m.exponent = 2.0;
  const Eigen::MatrixXd m = generalized_mass(beam, modes);
  EXPECT_LT(std::abs(m(0, 1)) / std::sqrt(m(0, 0) * m(1, 1)), 1e-3);
}

TEST(AssumedModes, StabilizerMassIntegralsReproduceSeedEqs43To58) {
  // The seed's analysis parameters (App. I): mu = 30, x_alpha = 0.2, r_alpha^2 = 0.25,
  // Omega = 43 deg 14 min, d/b_0 = 0.66798, (l/b_0) sin Omega = 3.22603, b/b_0 = 1 - eta/2,
  // m ~ b^2, I ~ b^4. In the seed's normalization a mass entry is M_ij mu / (m_0 l b_0^(p_i+p_j))
  // with p = 0 for bending and 1 for torsion and pitch; the constants of eqs. 43-58 are:
  const double sweep = (43.0 + 14.0 / 60.0) * std::numbers::pi / 180.0;
  CantileverBeam beam;
  beam.root_semichord_m = 1.0;
  beam.length_m = 3.22603 / std::sin(sweep);
  beam.taper_ratio = 0.5;
  beam.cg_offset_semichords = 0.2;
  beam.mass_kg_per_m = {1.0, 2.0};
  beam.inertia_kgm2_per_m = {0.25, 4.0};
  beam.bending_stiffness_nm2 = {1.0, 4.0};
  beam.torsion_stiffness_nm2 = {1.0, 4.0};
  const AssumedModes modes(beam.length_m, {2, 1, true, ShapeFamily::SeedPolynomials},
                           RigidPitch{sweep, 0.66798, 0.0, 0.0});
  const Eigen::MatrixXd m = generalized_mass(beam, modes, 32) * (30.0 / beam.length_m);
  const auto expect_seed = [&](int i, int j, double seed, const char* eq) {
    EXPECT_NEAR(m(i, j), seed, 5e-4 * std::abs(seed)) << eq;
    EXPECT_NEAR(m(j, i), seed, 5e-4 * std::abs(seed)) << eq;
  };
  // Order: bending1, bending2, torsion1, pitch.
  expect_seed(0, 0, 2.071439, "eq. 43 (A)");
  expect_seed(0, 2, 0.342857, "eq. 45 (C)");
  expect_seed(0, 3, 6.582193, "eq. 46 (D), eq. 55 (M)");
  expect_seed(1, 1, 3.417742, "eq. 48 (F)");
  expect_seed(1, 2, -0.212126, "eq. 49 (G)");
  expect_seed(1, 3, -1.161620, "eq. 50 (H), eq. 56 (N)");
  expect_seed(2, 2, 0.441964, "eq. 53 (K)");
  expect_seed(2, 3, 1.691275, "eq. 54 (L), eq. 57 (O)");
  expect_seed(3, 3, 23.195949, "eq. 58 (P)");
  // Eqs. 44 and 47 carry no mass term: F_h2 is orthogonal to F_h1 (eq. 42, condition 2).
  EXPECT_LT(std::abs(m(0, 1)), 2e-4);
}

TEST(AssumedModes, UncoupledFrequenciesSetTheDiagonalStiffness) {
  const CantileverBeam beam = uniform_beam();
  const AssumedModes modes(beam.length_m, {1, 1, false, ShapeFamily::BeamEigenfunctions});
  const Eigen::MatrixXd m = generalized_mass(beam, modes);
  const Eigen::MatrixXd k = stiffness_from_uncoupled_frequencies(m, Eigen::Vector2d(10.0, 40.0));
  EXPECT_DOUBLE_EQ(k(0, 0), 100.0 * m(0, 0));
  EXPECT_DOUBLE_EQ(k(1, 1), 1600.0 * m(1, 1));
  EXPECT_EQ(k(0, 1), 0.0);
  // x_alpha = 0: uncoupled, so the natural frequencies are the given ones.
  const Eigen::VectorXd w = natural_frequencies_rad_s(m, k);
  EXPECT_NEAR(w(0), 10.0, 1e-9);
  EXPECT_NEAR(w(1), 40.0, 1e-9);
  EXPECT_THROW(stiffness_from_uncoupled_frequencies(m, Eigen::Vector3d(1, 2, 3)), std::invalid_argument);
}

TEST(AssumedModes, PitchModeIsRigidAndAddsTheFittingInertia) {
  const double sweep = 0.6;
  CantileverBeam beam = uniform_beam();
  beam.cg_offset_semichords = 0.1;
  const AssumedModes modes(beam.length_m, {1, 1, true, ShapeFamily::BeamEigenfunctions},
                           RigidPitch{sweep, 0.3, 0.05, 700.0});
  const int p = modes.index_of(ModeKind::RigidPitch, 1);
  ASSERT_EQ(p, 2);
  const ModeSample tip = modes.sample(p, 1.0);
  EXPECT_NEAR(tip.plunge, beam.length_m * std::sin(sweep) - 0.3, 1e-12);
  EXPECT_EQ(tip.plunge_curvature, 0.0);
  EXPECT_EQ(tip.twist_rate, 0.0);
  const Eigen::MatrixXd k = rayleigh_ritz_stiffness(beam, modes);
  EXPECT_DOUBLE_EQ(k(p, p), 700.0);  // only the spring: the surface does not deform
  const AssumedModes without(beam.length_m, {1, 1, true, ShapeFamily::BeamEigenfunctions},
                             RigidPitch{sweep, 0.3, 0.0, 700.0});
  EXPECT_NEAR(generalized_mass(beam, modes)(p, p) - generalized_mass(beam, without)(p, p), 0.05, 1e-12);
}

TEST(AssumedModes, RejectsNonPhysicalBeamsAndModeSets) {
  CantileverBeam beam = uniform_beam();
  beam.mass_kg_per_m.root = -1.0;
  EXPECT_THROW(beam.validate(), std::invalid_argument);
  beam = uniform_beam();
  beam.cg_offset_semichords = 2.0;  // r_alpha^2 = 0.4/(3*0.25) = 0.53 < x_alpha^2 = 4
  EXPECT_THROW(beam.validate(), std::invalid_argument);
  EXPECT_THROW(AssumedModes(1.0, {0, 0, false}), std::invalid_argument);
  EXPECT_THROW(AssumedModes(1.0, {1, 1, true}), std::invalid_argument);  // pitch without its axis
  EXPECT_THROW(AssumedModes(1.0, {3, 1, false, ShapeFamily::SeedPolynomials}), std::invalid_argument);
  EXPECT_THROW(AssumedModes(1.0, {5, 1, false}), std::invalid_argument);
}

}  // namespace
}  // namespace aeroresp::flutter
