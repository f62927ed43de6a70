// Flutter of the typical section with a trailing-edge flap (plunge, pitch, flap: Theodorsen's
// three degrees of freedom, NACA Rep. 496 and Theodorsen & Garrick, NACA Rep. 685).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/flutter/pk_method.hpp"
#include "core/flutter/typical_section.hpp"
#include "core/flutter/vg_method.hpp"

namespace aeroresp::flutter {
namespace {

// A section of Theodorsen & Garrick's kind: axis at 30 % chord, c.g. at 40 %, hinge at 80 %.
TypicalSection flapped_section(double x_beta, double flap_frequency_ratio) {
  TypicalSection s;
  s.elastic_axis_a = -0.4;
  s.center_of_gravity_x_alpha = 0.2;
  s.radius_of_gyration_squared = 0.25;
  s.mass_ratio_mu = 10.0;
  s.frequency_ratio_sigma = 0.5;
  s.flap = TrailingEdgeFlap{0.6, x_beta, 0.00625, flap_frequency_ratio};
  return s;
}

std::vector<double> speed_grid(const TypicalSection& s, double from, double to, int count) {
  std::vector<double> us;
  for (int i = 0; i < count; ++i) us.push_back(s.semichord_m * s.pitch_frequency_rad_s * (from + (to - from) * i / (count - 1)));
  return us;
}

std::vector<double> descending_flap_k(double from, double to) {
  std::vector<double> ks;
  for (double k = from; k > to; k *= 0.995) ks.push_back(k);
  return ks;
}

FlutterCrossing first_flap_onset(const FlutterSolution& solution) {
  const FlutterCrossing* c = solution.first_flutter();
  if (!c) throw std::runtime_error("no flutter found");
  return *c;
}

TEST(TypicalSectionFlap, MassMatrixHoldsTheFlapsProductOfInertia) {
  const TypicalSection s = flapped_section(0.02, 0.6);
  const Eigen::MatrixXd m = typical_section_mass_matrix(s);
  const double mass = s.mass_per_span_kg_m();
  ASSERT_EQ(m.rows(), 3);
  EXPECT_DOUBLE_EQ(m(0, 2), mass * 0.02);
  // I_beta + (c - a) b S_beta: the flap's inertia about the hinge carried to the elastic axis.
  EXPECT_DOUBLE_EQ(m(1, 2), mass * (0.00625 + (0.6 + 0.4) * 0.02));
  EXPECT_DOUBLE_EQ(m(2, 2), mass * 0.00625);
  EXPECT_EQ(typical_section_model(s).coordinate_names, (std::vector<std::string>{"h", "alpha", "beta"}));
}

TEST(TypicalSectionFlap, AStiffLightFlapLeavesTheTwoDegreeOfFreedomFlutterSpeed) {
  // As omega_beta grows with a balanced, light flap, the flap stops moving and the 3-DOF
  // flutter point converges to the plunge-pitch one (a limit, not an identity: the flap's own
  // mode moves to ever higher frequency).
  TypicalSection two = flapped_section(0.0, 1.0);
  two.flap.reset();
  const FlutterCrossing reference = first_flap_onset(solve_pk(typical_section_model(two), two.condition(), speed_grid(two, 0.05, 4.0, 400)));
  double previous = 1e300;
  for (double ratio : {4.0, 16.0, 64.0}) {
    TypicalSection s = flapped_section(0.0, ratio);
    s.flap->radius_of_gyration_squared = 1e-4;
    const FlutterCrossing f = first_flap_onset(solve_pk(typical_section_model(s), s.condition(), speed_grid(s, 0.05, 4.0, 400)));
    const double difference = std::abs(f.speed_ratio - reference.speed_ratio);
    EXPECT_LT(difference, previous) << "omega_beta/omega_alpha = " << ratio;
    previous = difference;
  }
  EXPECT_LT(previous, 0.01 * reference.speed_ratio);
}

TEST(TypicalSectionFlap, MassBalancingTheFlapRaisesItsFlutterSpeed) {
  // The classical cure for control-surface flutter: moving the flap's c.g. onto the hinge
  // (x_beta -> 0) removes the inertia coupling of flap and plunge, and the flutter speed rises.
  double previous = 0.0;
  for (double x_beta : {0.02, 0.01, 0.0}) {
    const TypicalSection s = flapped_section(x_beta, 0.6);
    const FlutterCrossing f = first_flap_onset(solve_pk(typical_section_model(s), s.condition(), speed_grid(s, 0.02, 4.0, 400)));
    EXPECT_GT(f.speed_ratio, previous) << "x_beta = " << x_beta;
    previous = f.speed_ratio;
  }
}

TEST(TypicalSectionFlap, KAndPkMethodsAgreeAtTheFlapFlutterPoint) {
  struct Case {
    AerodynamicTheory theory;
    double mach;
  };
  for (const Case c : {Case{AerodynamicTheory::Theodorsen, 0.0}, Case{AerodynamicTheory::Supersonic, 2.0},
                       Case{AerodynamicTheory::PistonFirstOrder, 2.0}}) {
    TypicalSection s = flapped_section(0.01, 0.6);
    s.theory = c.theory;
    if (c.theory != AerodynamicTheory::Theodorsen) s.mass_ratio_mu = 60.0;
    const FlutterModel model = typical_section_model(s);
    const FlutterCrossing vg = first_flap_onset(solve_vg(model, s.condition(c.mach), descending_flap_k(4.0, 0.01)));
    const FlutterCrossing pk = first_flap_onset(solve_pk(model, s.condition(c.mach), speed_grid(s, 0.02, 1.5 * vg.speed_ratio, 400)));
    EXPECT_NEAR(pk.speed_ratio, vg.speed_ratio, 0.01 * vg.speed_ratio) << static_cast<int>(c.theory);
    EXPECT_NEAR(pk.frequency_ratio, vg.frequency_ratio, 0.01 * vg.frequency_ratio) << static_cast<int>(c.theory);
  }
}

TEST(TypicalSectionFlap, DimensionlessFlutterPointIsInvariantToScale) {
  const TypicalSection unit = flapped_section(0.01, 0.6);
  const FlutterCrossing f0 = first_flap_onset(solve_pk(typical_section_model(unit), unit.condition(), speed_grid(unit, 0.02, 3.0, 300)));
  TypicalSection scaled = unit;
  scaled.semichord_m = 0.37;
  scaled.pitch_frequency_rad_s = 93.0;
  scaled.density_kg_m3 = 0.4;
  const FlutterCrossing f1 = first_flap_onset(solve_pk(typical_section_model(scaled), scaled.condition(), speed_grid(scaled, 0.02, 3.0, 300)));
  EXPECT_NEAR(f1.speed_ratio, f0.speed_ratio, 1e-6 * f0.speed_ratio);
  EXPECT_NEAR(f1.frequency_ratio, f0.frequency_ratio, 1e-6 * f0.frequency_ratio);
}

TEST(TypicalSectionFlap, RejectsAFlapWhoseInertiaCannotExist) {
  TypicalSection s = flapped_section(0.3, 0.6);  // static moment far beyond r_beta = 0.079
  EXPECT_THROW(typical_section_model(s), std::invalid_argument);
  s = flapped_section(0.0, 0.6);
  s.flap->hinge_c = 1.0;
  EXPECT_THROW(typical_section_model(s), std::invalid_argument);
  s = flapped_section(0.0, -0.1);
  EXPECT_THROW(typical_section_model(s), std::invalid_argument);
}

}  // namespace
}  // namespace aeroresp::flutter
