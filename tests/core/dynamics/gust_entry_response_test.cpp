#include "core/dynamics/gust_entry_response.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <map>
#include <vector>

#include "tests/support/catalog_fixtures.hpp"
#include "core/dynamics/exact_integrator.hpp"

namespace aeroresp::dynamics {
namespace {

using aero::Representation;
using aero::WindInput;
constexpr auto kEntryPWLG = Representation::PenetrationWithLiftGrowth;
constexpr auto kEntryPP = Representation::PurePenetration;
constexpr auto kEntryII = Representation::InstantaneousImmersion;

struct Band70 {
  const vehicle::Vehicle& v = *aeroresp::testing::catalog_vehicle("saturn-c5-like");
  const vehicle::VehicleBand& band = *v.band_at(70.0);
  SecondOrderModel model = assemble_equations_of_motion(band, v.body);
  LinearSystem sys = model.state_space();
  aero::GrowthFunctions growth = make_growth();

  aero::GrowthFunctions make_growth() const {
    std::vector<geometry::ModeShape> shapes;
    for (const auto& m : band.bending_modes) shapes.push_back(m.shape);
    return aero::GrowthFunctions(v.body, {band.mach, band.velocity_mps, band.dynamic_pressure_pa}, band.cg_station_m,
                                 shapes);
  }
  GustEntryResponse run(Representation rep, WindInput input, Integrator integrator = Integrator::Exact,
                        int refinement = 1) const {
    GustEntryOptions s;
    s.integrator = integrator;
    s.schedule = band.rk4_schedule;
    s.rk4_refinement = refinement;
    return gust_entry_response(model, sys, growth, rep, input, s);
  }
};

const Band70& band70() {
  static const Band70 b;
  return b;
}

// Displacement i at time t by cubic Hermite on the trajectory (values and velocities).
double at(const Trajectory& tr, Eigen::Index i, double t) {
  const auto n = tr.states.rows() / 2;
  std::size_t k = 0;
  while (k + 2 < tr.time_s.size() && tr.time_s[k + 1] < t) ++k;
  const double h = tr.time_s[k + 1] - tr.time_s[k], u = (t - tr.time_s[k]) / h;
  const double y0 = tr.states(i, k), y1 = tr.states(i, k + 1);
  const double d0 = tr.states(n + i, k), d1 = tr.states(n + i, k + 1);
  return (1 + 2 * u) * (1 - u) * (1 - u) * y0 + u * (1 - u) * (1 - u) * h * d0 + u * u * (3 - 2 * u) * y1 +
         u * u * (u - 1) * h * d1;
}

double peak(const Trajectory& tr, Eigen::Index i) { return tr.states.row(i).cwiseAbs().maxCoeff(); }

TEST(GustEntryResponse, InitialConditionsOfTablesIXAndX) {
  const auto& b = band70();
  const auto n = static_cast<Eigen::Index>(b.model.size());
  const int p = b.model.index_of("beta_c_4d");
  const double u = b.band.velocity_mps;
  // Table IX: a unit impulse with PWLG or PP moves nothing at 0+ but the control's P' = b0/U (per abar6).
  for (auto rep : {kEntryPWLG, kEntryPP}) {
    const auto r = b.run(rep, WindInput::Impulse);
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(2 * n);
    expected[n + p] = b.band.control.b0 / (u * b.model.mass(p, p));  // T^4 b0/(U abar6)
    EXPECT_LT((r.initial_state - expected).norm(), 1e-12 * expected.norm());
  }
  // (III-6)-(III-7): II's impulse sets the velocities {Z(0)} = [D]^-1 {J}, J = 2Q[F0, -F1, D1, D2]/U.
  const auto ii = b.run(kEntryII, WindInput::Impulse);
  EXPECT_LT(ii.initial_state.head(n).norm(), 1e-15);
  const auto w = b.growth.steady_state();
  Eigen::VectorXd j = Eigen::VectorXd::Zero(n);
  j[0] = w.normal_force;
  j[1] = w.moment;
  j[2] = w.modal[0];
  j[3] = w.modal[1];
  j[p] = b.band.control.b0 / u;
  const Eigen::VectorXd z0 = b.model.mass.partialPivLu().solve(j);
  EXPECT_LT((ii.initial_state.tail(n) - z0).norm(), 1e-10 * z0.norm());
  // Table X: a unit step imposes nothing at 0+.
  for (auto rep : {kEntryPWLG, kEntryPP, kEntryII}) EXPECT_EQ(b.run(rep, WindInput::Step).initial_state.norm(), 0.0);
}

TEST(GustEntryResponse, IndicialIsTheIntegralOfImpulsive) {
  // A unit step wind is the integral of unit impulses (Duhamel with a step input), so
  // R_s(t) = int_0^t R_i(s) ds, to 1e-4 of the indicial peak (CR-326 §III.D).
  const auto& b = band70();
  for (auto rep : {kEntryPWLG, kEntryII}) {
    const auto imp = b.run(rep, WindInput::Impulse).trajectory;
    const auto step = b.run(rep, WindInput::Step).trajectory;
    for (Eigen::Index i : {1, 2, 3, 4, 6}) {  // phi, eta1, eta2, xi1, beta_c
      // Hermite quadrature with exact rates: int = h (y0 + y1)/2 + h^2 (d0 - d1)/12.
      const auto n = imp.states.rows() / 2;
      double integral = 0.0, worst = 0.0;
      for (std::size_t k = 0; k + 1 < imp.time_s.size(); ++k) {
        const double h = imp.time_s[k + 1] - imp.time_s[k];
        integral += 0.5 * h * (imp.states(i, k) + imp.states(i, k + 1)) +
                    h * h / 12.0 * (imp.states(n + i, k) - imp.states(n + i, k + 1));
        if (k % 50 == 0) worst = std::max(worst, std::abs(integral - at(step, i, imp.time_s[k + 1])));
      }
      EXPECT_LT(worst, 1e-4 * peak(step, i)) << aero::representation_code(rep) << " coordinate " << i;
    }
  }
}

TEST(GustEntryResponse, RepresentationsMeetInTheSlowTail) {  // CR-326 §IV
  const auto& b = band70();
  const auto ii = b.run(kEntryII, WindInput::Step).trajectory;
  const auto pwlg = b.run(kEntryPWLG, WindInput::Step).trajectory;
  for (Eigen::Index i : {1, 2, 6}) {
    double early = 0.0, late = 0.0;
    for (double t = 0.05; t < 1.0; t += 0.01) early = std::max(early, std::abs(at(ii, i, t) - at(pwlg, i, t)));
    for (double t = 10.0; t < 20.0; t += 0.05) late = std::max(late, std::abs(at(ii, i, t) - at(pwlg, i, t)));
    EXPECT_LT(late, 0.05 * peak(ii, i)) << i;
    EXPECT_LT(late, early) << i;
  }
}

TEST(GustEntryResponse, ImpulsiveResponsesSettleByTwentySeconds) {  // CR-326 §III.C
  const auto& b = band70();
  for (auto rep : {kEntryPWLG, kEntryPP, kEntryII}) {
    const auto tr = b.run(rep, WindInput::Impulse).trajectory;
    for (Eigen::Index i = 1; i < 7; ++i) {  // all but the translation drift
      const double end = std::abs(tr.states(i, tr.states.cols() - 1));
      EXPECT_LT(end, 0.05 * peak(tr, i)) << aero::representation_code(rep) << " " << b.model.coordinates[i];
    }
  }
}

TEST(GustEntryResponse, SteadyStateMatchesTheEndOfTheIndicialResponse) {  // Tables XI, XII
  const auto& b = band70();
  const auto s = steady_state(b.model, b.growth, WindInput::Step);
  ASSERT_TRUE(s.has_value());
  GustEntryOptions long_run;
  long_run.duration_s = 600.0;
  long_run.coarse_dt_s = 0.02;
  const auto tr = gust_entry_response(b.model, b.sys, b.growth, kEntryPWLG, WindInput::Step, long_run).trajectory;
  const auto n = static_cast<Eigen::Index>(b.model.size());
  const auto last = tr.states.cols() - 1;
  EXPECT_NEAR(tr.states(n, last), (*s)[0], 1e-3 * std::abs((*s)[0]));  // y0' drift rate
  for (Eigen::Index i : {1, 2, 3, 6}) EXPECT_NEAR(tr.states(i, last), (*s)[i], 1e-3 * peak(tr, i)) << i;
  const auto imp = steady_state(b.model, b.growth, WindInput::Impulse);
  EXPECT_EQ(imp->norm(), 0.0);
}

TEST(GustEntryResponse, ExactAndPaperRungeKuttaAgree) {
  const auto& b = band70();
  for (auto input : {WindInput::Step, WindInput::Impulse}) {
    const auto exact = b.run(kEntryPWLG, input).trajectory;
    const auto paper = b.run(kEntryPWLG, input, Integrator::Rk4Paper).trajectory;
    const auto fine = b.run(kEntryPWLG, input, Integrator::Rk4Paper, 10).trajectory;
    for (Eigen::Index i = 1; i < 7; ++i) {
      double d_paper = 0.0, d_fine = 0.0, t_worst = 0.0;
      for (double t = 0.0; t < 20.0; t += 0.0137) {
        if (std::abs(at(exact, i, t) - at(paper, i, t)) > d_paper) t_worst = t;
        d_paper = std::max(d_paper, std::abs(at(exact, i, t) - at(paper, i, t)));
        d_fine = std::max(d_fine, std::abs(at(exact, i, t) - at(fine, i, t)));
      }
      EXPECT_LT(d_paper, 1e-4 * peak(exact, i)) << b.model.coordinates[i] << " input " << int(input) << " exact ends " << exact.time_s.back() << " n=" << exact.time_s.size() << " paper ends " << paper.time_s.back();
      EXPECT_LT(d_fine, 1e-6 * peak(exact, i)) << b.model.coordinates[i] << " input " << int(input);
      std::printf("%s input %d: exact-paper %.2e (worst at %.4f s: %.9e %.9e) exact-fine %.2e of peak %.3e\n",
                  b.model.coordinates[i].c_str(), int(input), d_paper / peak(exact, i), t_worst, at(exact, i, t_worst),
                  at(paper, i, t_worst), d_fine / peak(exact, i), peak(exact, i));
    }
  }
}

TEST(GustEntryResponse, SharedDiscretizationsLeaveEachResponseAsComputedAlone) {
  // The representations of a band share one exponential per exactly equal step; a response
  // computed beside others (in either order) must be bit for bit the one computed alone, as a
  // cached kernel is compared with a fresh one.
  const auto& b = band70();
  GustEntryOptions s;
  s.duration_s = 20.0;
  std::map<Representation, GustEntryResponse> alone;
  for (auto rep : {kEntryII, kEntryPP, kEntryPWLG}) alone.emplace(rep, gust_entry_response(b.model, b.sys, b.growth, rep, WindInput::Impulse, s));
  for (const auto& order : {std::vector{kEntryII, kEntryPP, kEntryPWLG}, std::vector{kEntryPWLG, kEntryPP, kEntryII}}) {
    QuadraticHoldCache shared(b.sys);
    for (auto rep : order) {
      const auto beside = gust_entry_response(b.model, b.sys, b.growth, rep, WindInput::Impulse, s, &shared);
      const auto& own = alone.at(rep).trajectory;
      ASSERT_EQ(beside.trajectory.time_s, own.time_s) << aero::representation_code(rep);
      EXPECT_TRUE(beside.trajectory.states == own.states) << aero::representation_code(rep);
      EXPECT_TRUE(beside.trajectory.rates == own.rates) << aero::representation_code(rep);
    }
    // PP and PWLG take some steps exactly alike (the fine step from t = 0 and the steps around
    // penetration events they both land on): fewer exponentials than the responses' own.
    std::size_t own_steps = 0;
    for (auto rep : order) {
      QuadraticHoldCache single(b.sys);
      (void)gust_entry_response(b.model, b.sys, b.growth, rep, WindInput::Impulse, s, &single);
      own_steps += single.exponentials();
    }
    EXPECT_LT(shared.exponentials(), own_steps);
  }
}

}  // namespace
}  // namespace aeroresp::dynamics

namespace aeroresp::dynamics {
namespace {

TEST(GustEntryResponse, FirstOrderHoldAgreesWithThePaperRungeKutta) {
  const auto& b = band70();
  GustEntryOptions foh;
  foh.set_hold(ForcingHold::FirstOrder);  // with the steps a straight-line hold needs
  EXPECT_EQ(foh.fine_dt_s, 0.0005);
  const auto exact = gust_entry_response(b.model, b.sys, b.growth, kEntryPWLG, WindInput::Impulse, foh).trajectory;
  const auto paper = b.run(kEntryPWLG, WindInput::Impulse, Integrator::Rk4Paper).trajectory;
  for (Eigen::Index i = 1; i < 7; ++i) {
    double d = 0.0;
    for (double t = 0.0; t < 20.0; t += 0.0137) d = std::max(d, std::abs(at(exact, i, t) - at(paper, i, t)));
    EXPECT_LT(d, 1e-4 * peak(exact, i)) << b.model.coordinates[i];
  }
  // Back to the quadratic hold: its defaults again.
  foh.set_hold(ForcingHold::Quadratic);
  const GustEntryOptions defaults;
  EXPECT_EQ(foh.fine_dt_s, defaults.fine_dt_s);
  EXPECT_EQ(foh.onset_step_fraction, defaults.onset_step_fraction);
  EXPECT_EQ(foh.onset_window, defaults.onset_window);
}

}  // namespace
}  // namespace aeroresp::dynamics

#include "core/response/duhamel_convolution.hpp"

namespace aeroresp::dynamics {
namespace {

TEST(GustEntryResponse, DuhamelOfTheImpulsiveResponseWithAUnitStepIsTheIndicialResponse) {
  // CR-326 §III.D with v = 1: R_s(t) = int_0^t R_i(t - tau) d tau, to 1e-4 of the peak.
  const auto& b = band70();
  const double dt = 0.004;
  for (auto rep : {kEntryPWLG, kEntryPP, kEntryII}) {
    const auto imp = b.run(rep, WindInput::Impulse).trajectory;
    const auto step = b.run(rep, WindInput::Step).trajectory;
    for (Eigen::Index i : {1, 2, 3, 4, 5, 6}) {
      std::vector<double> kernel;
      for (int k = 0; k * dt <= 20.0 + 1e-9; ++k) kernel.push_back(k == 0 ? 0.0 : at(imp, i, k * dt));
      const std::vector<double> unit(kernel.size(), 1.0);
      const auto r = response::duhamel(kernel, unit, dt);
      double worst = 0.0;
      for (std::size_t k = 0; k < r.size(); ++k) worst = std::max(worst, std::abs(r[k] - at(step, i, 2.0 * k * dt)));
      EXPECT_LT(worst, 1e-4 * peak(step, i)) << aero::representation_code(rep) << " " << b.model.coordinates[i];
    }
  }
}

}  // namespace
}  // namespace aeroresp::dynamics
