#include "core/dynamics/equations_of_motion.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <numbers>

#include "tests/support/catalog_fixtures.hpp"
#include "core/dynamics/gust_entry_response.hpp"
#include "core/dynamics/modal_analysis.hpp"

namespace aeroresp::dynamics {
namespace {

const vehicle::Vehicle& catalog() { return *aeroresp::testing::catalog_vehicle("saturn-c5-like"); }

// A uniform free-free-like band with everything optional switched off.
vehicle::VehicleBand bare_band(const geometry::BodyOfRevolution& body) {
  vehicle::VehicleBand b;
  b.flight_time_s = 0;
  b.mach = 1.0;
  b.velocity_mps = 300.0;
  b.dynamic_pressure_pa = 0.0;
  b.mass_kg = 1.0e5;
  b.pitch_inertia_kgm2 = 1.0e7;
  b.cg_station_m = 0.5 * body.length_m();
  b.gimbal_station_m = body.length_m();
  b.thrust_n = 0.0;
  b.gravity_mps2 = 0.0;
  return b;
}

geometry::BodyOfRevolution cone_on_cylinder() { return geometry::BodyOfRevolution({0, 10, 40}, {0, 2, 2}); }

// cos(pi x / L) tabulated every metre of the 40 m test body, 1 at the base (the gimbal).
geometry::ModeShape half_cosine_mode(const geometry::BodyOfRevolution& body) {
  std::vector<double> x, y;
  for (int i = 0; i <= 40; ++i) {
    x.push_back(i);
    y.push_back(std::cos(std::numbers::pi * i / 40.0));
  }
  return geometry::ModeShape(x, y, body.length_m());
}

TEST(EquationsOfMotion, C5CaseHasEighteenStatesAndSymmetricPositiveMass) {  // CR-326 (III-1)
  const auto& v = catalog();
  for (const auto& band : v.bands) {
    const auto model = assemble_equations_of_motion(band, v.body);
    EXPECT_EQ(model.state_space().F.rows(), 18) << band.flight_time_s;
    EXPECT_EQ(model.coordinates.front(), "y0");
    // The mechanical block (and the aerodynamic apparent mass) is symmetric and positive.
    const Eigen::MatrixXd mech = model.mass.topLeftCorner(6, 6);
    EXPECT_LT((mech - mech.transpose()).norm(), 1e-9 * mech.norm());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> s(mech);
    EXPECT_GT(s.eigenvalues().minCoeff(), 0.0);
  }
}

TEST(EquationsOfMotion, ReducedC5CoefficientsFollowI11ToI19) {
  const auto& v = catalog();
  const auto& band = *v.band_at(70.0);
  const auto model = assemble_equations_of_motion(band, v.body);
  std::vector<geometry::ModeShape> shapes;
  for (const auto& m : band.bending_modes) shapes.push_back(m.shape);
  const auto ai = aero::slender_body_integrals(v.body, shapes, band.cg_station_m);
  const double d0 = ai.reference_diameter_m, u = band.velocity_mps;
  const double q = 0.5 * std::numbers::pi * d0 * d0 * band.dynamic_pressure_pa, f = band.thrust_n;
  const int y = 0, phi = 1, eta1 = 2, xi1 = 4, bc = model.index_of("beta_c");
  ASSERT_EQ(bc, 6);
  // (I-11): -[F + 2 Q F0] phi, [F Y1'(xE) + Q E1] eta1, -(4/5) F beta_c; [m + Q J0/U^2] y0''.
  EXPECT_NEAR(model.stiffness(y, phi), -(f + 2 * q * ai.F[0]), 1e-9 * f);
  EXPECT_NEAR(model.stiffness(y, eta1), f * band.bending_modes[0].shape.slope(band.gimbal_station_m) + q * ai.E[0],
              1e-9 * f);
  EXPECT_NEAR(model.stiffness(y, bc), -0.8 * f, 1e-9 * f);
  EXPECT_NEAR(model.mass(y, y), band.mass_kg + q * ai.J[0] / (u * u), 1e-9 * band.mass_kg);
  EXPECT_NEAR(model.damping(y, phi), -2 * q / u * (ai.F[1] + ai.J[0]), 1e-9 * std::abs(model.damping(y, phi)));
  // (I-12): +2 Q F1 phi, -m_S1 g xi1, (4/5)(xE - xg) F beta_c.
  EXPECT_NEAR(model.stiffness(phi, phi), 2 * q * ai.F[1], 1e-9 * std::abs(2 * q * ai.F[1]));
  EXPECT_NEAR(model.stiffness(phi, xi1), -band.slosh_modes[0].mass_kg * band.gravity_mps2, 1e-6);
  EXPECT_NEAR(model.stiffness(phi, bc), 0.8 * (band.gimbal_station_m - band.cg_station_m) * f, 1e-9 * f * 30);
  // (I-13): [T1 w1^2 - Q A11] eta1, -(4/5) F Y1(xE) beta_c.
  const auto& m1 = band.bending_modes[0];
  const double w1 = 2 * std::numbers::pi * m1.frequency_hz;
  EXPECT_NEAR(model.stiffness(eta1, eta1), m1.generalized_mass_kg * w1 * w1 - q * ai.A(0, 0),
              1e-9 * m1.generalized_mass_kg * w1 * w1);
  EXPECT_NEAR(model.stiffness(eta1, bc), -0.8 * f, 1e-9 * f);  // Y1(xE) = 1
  // (I-17): abar6 P'' ... + abar0 beta_c - (a0 + b0) phi ... = b0 v/U.
  const int p = model.index_of("beta_c_4d");
  const double t4 = std::pow(model.control_time_scale_s, 4);
  EXPECT_NEAR(model.mass(p, p) * t4, band.control.abar[6], 1e-12 * band.control.abar[6]);
  EXPECT_DOUBLE_EQ(model.stiffness(p, bc), band.control.abar[0]);
  EXPECT_DOUBLE_EQ(model.stiffness(p, phi), -(band.control.a0 + band.control.b0));
  EXPECT_DOUBLE_EQ(model.input(p, model.input.cols() - 1), band.control.b0);
}

TEST(EquationsOfMotion, SingleBendingModeWithoutAerodynamicsIsAnOscillator) {
  const auto body = cone_on_cylinder();
  auto band = bare_band(body);
  band.bending_modes.push_back({1.3, 0.02, 5.0e4, half_cosine_mode(body)});
  const auto model = assemble_equations_of_motion(band, body);
  ASSERT_FALSE(model.has_control);
  const Eigen::EigenSolver<Eigen::MatrixXd> s(model.state_space().F);
  const double w = 2 * std::numbers::pi * 1.3, zeta = 0.02;
  const std::complex<double> expected(-zeta * w, w * std::sqrt(1 - zeta * zeta));
  double best = 1e300;
  for (auto l : s.eigenvalues()) best = std::min(best, std::abs(l - expected));
  EXPECT_LT(best, 1e-9 * w);
}

TEST(EquationsOfMotion, TranslationWithOneSloshMassHasTheTwoDegreeOfFreedomRoots) {
  // y0 with a spring-mass slosh mode (no rotation coupling at the c.g., no gravity, no aero):
  // [m ms; ms ms] z'' + [0 0; 0 ms w^2] z = 0 gives w_c^2 = w^2 m / (m - ms) and a zero root.
  const auto body = cone_on_cylinder();
  auto band = bare_band(body);
  band.slosh_modes.push_back({2.0e4, band.cg_station_m, 0.5, 0.0});
  const auto model = assemble_equations_of_motion(band, body);
  const Eigen::EigenSolver<Eigen::MatrixXd> s(model.state_space().F);
  const double w = 2 * std::numbers::pi * 0.5, expected = w * std::sqrt(1.0e5 / (1.0e5 - 2.0e4));
  double max_imag = 0;
  for (auto l : s.eigenvalues()) max_imag = std::max(max_imag, l.imag());
  EXPECT_NEAR(max_imag, expected, 1e-9 * expected);
}

TEST(EquationsOfMotion, EveryCatalogBandIsStableButTheDrift) {  // CR-326 §III.C; docs/catalog §9
  const auto& v = catalog();
  for (const auto& band : v.bands) {
    const auto model = assemble_equations_of_motion(band, v.body);
    int zero_roots = 0;
    for (const auto& r : system_roots(model)) {
      if (std::hypot(r.real, r.imag) < 1e-9) {
        ++zero_roots;
        continue;
      }
      EXPECT_LT(r.real, 0.0) << band.flight_time_s << " s: root " << r.real << " + " << r.imag << "i (" << r.coordinate
                             << ")";
    }
    EXPECT_EQ(zero_roots, 1) << "the translation y0 has no stiffness: one root at the origin";
  }
}

TEST(EquationsOfMotion, RootsAreLabelledByTheirCoordinates) {
  const auto& v = catalog();
  const auto& band = *v.band_at(70.0);
  const auto roots = system_roots(assemble_equations_of_motion(band, v.body));
  bool bending1 = false;
  for (const auto& r : roots) {
    if (r.coordinate == "eta1") {
      bending1 = true;
      EXPECT_NEAR(r.frequency_hz, band.bending_modes[0].frequency_hz, 0.3 * band.bending_modes[0].frequency_hz);
    }
  }
  EXPECT_TRUE(bending1);
}

TEST(EquationsOfMotion, RejectsIllPosedBands) {
  const auto body = cone_on_cylinder();
  auto band = bare_band(body);
  band.control.abar = {1, 0.1, 0.01, 0, 0, 0, 0};
  EXPECT_THROW(assemble_equations_of_motion(band, body), std::invalid_argument);
  EXPECT_THROW(model_outline(band), std::invalid_argument);
  band.control.abar = {};
  band.engine.compliance_stiffness_nm_per_rad = 1e6;
  EXPECT_THROW(assemble_equations_of_motion(band, body), std::invalid_argument);
  EXPECT_THROW(model_outline(band), std::invalid_argument);
}

// The outline is the assembled model less its matrices: coordinates, inputs and flags.
::testing::AssertionResult is_outline_of(const SecondOrderModel& outline, const SecondOrderModel& model) {
  if (outline.coordinates != model.coordinates) return ::testing::AssertionFailure() << "coordinates";
  if (outline.inputs != model.inputs) return ::testing::AssertionFailure() << "inputs";
  if (outline.has_control != model.has_control) return ::testing::AssertionFailure() << "has_control";
  if (outline.has_engine_compliance != model.has_engine_compliance) return ::testing::AssertionFailure() << "compliance";
  if (outline.mass.size() != 0 || outline.stiffness.size() != 0 || outline.input.size() != 0) {
    return ::testing::AssertionFailure() << "the outline has matrices";
  }
  return ::testing::AssertionSuccess();
}

TEST(EquationsOfMotion, ModelOutlineIsTheAssembledModelWithoutItsMatrices) {
  // Every catalog band (modes, slosh, control) and the bare band with and without each part.
  const auto& v = catalog();
  for (const auto& band : v.bands) {
    EXPECT_TRUE(is_outline_of(model_outline(band), assemble_equations_of_motion(band, v.body))) << band.flight_time_s;
  }
  const auto body = cone_on_cylinder();
  auto band = bare_band(body);
  EXPECT_EQ(model_outline(band).coordinates, (std::vector<std::string>{"y0", "phi"}));
  EXPECT_TRUE(is_outline_of(model_outline(band), assemble_equations_of_motion(band, body)));
  band.bending_modes.push_back({1.3, 0.02, 5.0e4, half_cosine_mode(body)});
  band.slosh_modes.push_back({2.0e4, band.cg_station_m, 0.5, 0.0});
  EXPECT_TRUE(is_outline_of(model_outline(band), assemble_equations_of_motion(band, body)));
  EXPECT_EQ(model_outline(band).coordinates, (std::vector<std::string>{"y0", "phi", "eta1", "xi1"}));
  EXPECT_EQ(model_outline(band).inputs, (std::vector<std::string>{"N", "M", "Q1", "alpha_w"}));
}

}  // namespace
}  // namespace aeroresp::dynamics

#include "core/dynamics/exact_integrator.hpp"

namespace aeroresp::dynamics {
namespace {

TEST(EquationsOfMotion, SingleBendingModeImpulseResponseIsTheDampedOscillator) {
  // A unit impulse of generalized force on an isolated mode: eta = exp(-z w t) sin(wd t)/(T wd).
  const auto body = cone_on_cylinder();
  auto band = bare_band(body);
  const double f = 1.3, zeta = 0.02, t_mass = 5.0e4;
  band.bending_modes.push_back({f, zeta, t_mass, half_cosine_mode(body)});
  const auto model = assemble_equations_of_motion(band, body);
  const auto sys = model.state_space();
  const int eta = model.index_of("eta1"), q1 = 2;
  const auto n = static_cast<Eigen::Index>(model.size());
  Eigen::VectorXd w = Eigen::VectorXd::Zero(sys.G.cols());
  w[q1] = 1.0;
  const Eigen::VectorXd x0 = sys.G * w;  // the delta's jump
  std::vector<double> t;
  for (int k = 0; k <= 400; ++k) t.push_back(0.025 * k);
  const auto tr = integrate_exact(sys, x0, t, Eigen::MatrixXd::Zero(sys.G.cols(), static_cast<Eigen::Index>(t.size())));
  const double om = 2 * std::numbers::pi * f, wd = om * std::sqrt(1 - zeta * zeta);
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double expected = std::exp(-zeta * om * t[k]) * std::sin(wd * t[k]) / (t_mass * wd);
    ASSERT_NEAR(tr.states(eta, static_cast<Eigen::Index>(k)), expected, 1e-12 / (t_mass * wd)) << t[k];
  }
  EXPECT_EQ(tr.states.rows(), 2 * n);
}

TEST(EquationsOfMotion, ResponsesAreLinearAndTimeInvariant) {
  // Superposition and time-shift invariance of the catalog model driven by the 70 s PWLG
  // impulsive gust forces: delaying the forcing by 0.5 s delays the response by 0.5 s, and
  // twice one forcing plus another gives twice one response plus the other.
  const auto& v = catalog();
  const auto& band = *v.band_at(70.0);
  const auto model = assemble_equations_of_motion(band, v.body);
  const auto sys = model.state_space();
  std::vector<geometry::ModeShape> shapes;
  for (const auto& m : band.bending_modes) shapes.push_back(m.shape);
  const aero::GrowthFunctions g(v.body, {band.mach, band.velocity_mps, band.dynamic_pressure_pa}, band.cg_station_m,
                                shapes);
  const double h = 0.001, shift = 0.5;
  std::vector<double> t;
  for (int k = 0; k <= 5000; ++k) t.push_back(h * k);
  const auto m = sys.G.cols();
  auto forcing = [&](double delay, aero::Representation rep) {
    Eigen::MatrixXd u = Eigen::MatrixXd::Zero(m, static_cast<Eigen::Index>(t.size()));
    std::vector<double> local;
    for (double s : t) if (s >= delay) local.push_back(s - delay);
    const auto f = g.series(rep, aero::WindInput::Impulse, local);
    const auto offset = static_cast<Eigen::Index>(t.size() - local.size());
    for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(local.size()); ++k) {
      u(0, offset + k) = f.normal_force[k];
      u(1, offset + k) = f.moment[k];
      u(2, offset + k) = f.modal[0][k];
      u(3, offset + k) = f.modal[1][k];
    }
    return u;
  };
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(sys.F.rows());
  const auto u_pwlg = forcing(0.0, aero::Representation::PenetrationWithLiftGrowth);
  const auto u_pp = forcing(0.0, aero::Representation::PurePenetration);
  const auto base = integrate_exact(sys, x0, t, u_pwlg);
  const auto pp = integrate_exact(sys, x0, t, u_pp);
  const auto mixed = integrate_exact(sys, x0, t, 2.0 * u_pwlg + u_pp);
  EXPECT_LT((mixed.states - 2.0 * base.states - pp.states).norm(), 1e-12 * mixed.states.norm());
  const auto delayed = integrate_exact(sys, x0, t, forcing(shift, aero::Representation::PenetrationWithLiftGrowth));
  const auto k0 = static_cast<Eigen::Index>(std::llround(shift / h));
  const auto len = static_cast<Eigen::Index>(t.size()) - k0;
  EXPECT_LT((delayed.states.rightCols(len) - base.states.leftCols(len)).norm(), 1e-9 * base.states.norm());
}

}  // namespace
}  // namespace aeroresp::dynamics

namespace aeroresp::dynamics {
namespace {

std::vector<SystemRoot> sorted_roots(const SecondOrderModel& m) { return system_roots(m); }

TEST(EquationsOfMotion, FourBendingModesAssembleAndKeepTheirFrequencies) {
  const auto& v = catalog();
  auto band = *v.band_at(70.0);
  std::vector<double> x, y3, y4;
  for (double s = 0.0; s <= v.body.length_m() + 1e-9; s += 1.0) x.push_back(std::min(s, v.body.length_m()));
  for (double s : x) {
    const double u = s / v.body.length_m();
    y3.push_back(std::cos(3.0 * std::numbers::pi * u));
    y4.push_back(std::cos(4.0 * std::numbers::pi * u));
  }
  // Generalized mass of a unit-amplitude cosine over the stack: about half the vehicle's mass
  // (it must exceed m_S Y(x_S)^2 of the slosh masses riding on the mode).
  const double t_mass = 0.5 * band.mass_kg;
  band.bending_modes.push_back({4.0, 0.01, t_mass, geometry::ModeShape(x, y3, band.gimbal_station_m)});
  band.bending_modes.push_back({6.0, 0.01, t_mass, geometry::ModeShape(x, y4, band.gimbal_station_m)});
  // Open loop: these synthetic shapes are not what the catalog's sensor placement was tuned
  // for (closed loop, the third and fourth modes couple into the control roots).
  band.control.a0 = band.control.a1 = band.control.b0 = 0.0;
  const auto model = assemble_equations_of_motion(band, v.body);
  EXPECT_EQ(model.state_space().F.rows(), 2 * (2 + 4 + 2 + 3));
  EXPECT_EQ(model.index_of("eta4"), 5);
  bool third = false, fourth = false;
  for (const auto& r : sorted_roots(model)) {
    // Coupled through the slosh masses and aerodynamics (these shapes are not orthogonal to
    // the rigid modes), so within 30 % of the uncoupled frequency.
    if (r.coordinate == "eta3" && r.imag > 0.0) third = third || std::abs(r.frequency_hz - 4.0) < 1.2;
    if (r.coordinate == "eta4" && r.imag > 0.0) fourth = fourth || std::abs(r.frequency_hz - 6.0) < 1.8;
  }
  EXPECT_TRUE(third);
  EXPECT_TRUE(fourth);
}

TEST(EquationsOfMotion, StiffCompliantLinkageTendsToTheRigidOne) {  // (I-6) -> beta_E = beta_C
  const auto& v = catalog();
  const auto& rigid_band = *v.band_at(70.0);
  auto band = rigid_band;
  band.engine.inertia_kgm2 = 1.0e3;  // small engine about its swivel point
  band.engine.compliance_damping_nms_per_rad = 0.0;
  const auto rigid = sorted_roots(assemble_equations_of_motion(rigid_band, v.body));
  double previous = 1e300;
  for (double k : {1e6, 1e8, 1e10}) {
    band.engine.compliance_stiffness_nm_per_rad = k;
    const auto roots = sorted_roots(assemble_equations_of_motion(band, v.body));
    ASSERT_EQ(roots.size(), rigid.size() + 1);  // the engine's own pair at sqrt(k/theta_E)
    double gap = 0.0;
    for (std::size_t i = 0; i < rigid.size(); ++i) {
      gap = std::max(gap, std::hypot(roots[i].real - rigid[i].real, roots[i].imag - rigid[i].imag) /
                              std::max(1.0, std::hypot(rigid[i].real, rigid[i].imag)));
    }
    if (k < 1e10) {  // at 1e10 the gap is at rounding (~1e-5)
      EXPECT_LT(gap, previous) << k;
    }
    previous = gap;
  }
  EXPECT_LT(previous, 1e-4);
}

}  // namespace
}  // namespace aeroresp::dynamics
