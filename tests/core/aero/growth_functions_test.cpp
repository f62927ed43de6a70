#include "core/aero/growth_functions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/numerics/adaptive_quadrature.hpp"
#include "tests/core/aero/c5_test_body.hpp"

namespace aeroresp::aero {
namespace {

using testing::c5_body;
using testing::c5_flow_70s;
constexpr auto kPWLG = Representation::PenetrationWithLiftGrowth;
constexpr auto kPP = Representation::PurePenetration;
constexpr auto kII = Representation::InstantaneousImmersion;

std::vector<double> grid(double end, double dt) {
  std::vector<double> t;
  for (int i = 0; i * dt <= end + 1e-12; ++i) t.push_back(i * dt);
  return t;
}

// Mode shapes that are exact quadratics, so the per-region fits of the closed form are exact
// and the two routes must agree to rounding.
std::vector<geometry::ModeShape> quadratic_modes(const geometry::BodyOfRevolution& body) {
  std::vector<double> x, y1, y2;
  const double l = body.length_m();
  for (int i = 0; i <= 40; ++i) {
    const double s = l * i / 40.0;
    x.push_back(s);
    y1.push_back(1.0 - 3.0 * (s / l) + 2.5 * (s / l) * (s / l));
    y2.push_back(-0.4 + 1.7 * (s / l) - 0.9 * (s / l) * (s / l));
  }
  return {geometry::ModeShape(x, y1, 105.0), geometry::ModeShape(x, y2, 105.0)};
}

// Free-free-beam-like shapes (not quadratics): the closed form then carries the fit error.
std::vector<geometry::ModeShape> beam_like_modes(const geometry::BodyOfRevolution& body) {
  std::vector<double> x, y1, y2;
  const double l = body.length_m();
  for (int i = 0; i <= 106; ++i) {
    const double s = std::min(l, 1.0 * i);
    x.push_back(s);
    const double u = s / l;
    y1.push_back(std::cos(4.73 * u) + std::cosh(4.73 * u) - 0.9825 * (std::sin(4.73 * u) + std::sinh(4.73 * u)));
    y2.push_back(std::cos(7.853 * u) + std::cosh(7.853 * u) - 1.0008 * (std::sin(7.853 * u) + std::sinh(7.853 * u)));
  }
  x.back() = l;
  return {geometry::ModeShape(x, y1, 105.0), geometry::ModeShape(x, y2, 105.0)};
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

TEST(GrowthFunctions, ClosedFormEqualsQuadrature) {  // CR-326 (II-18), (II-25), (II-36) vs (II-6)-(II-12)
  const auto body = c5_body();
  const auto modes = quadratic_modes(body);
  const GrowthFunctions closed(body, c5_flow_70s(), 75.3, modes, GrowthMethod::ClosedForm);
  const GrowthFunctions quad(body, c5_flow_70s(), 75.3, modes, GrowthMethod::Quadrature);
  const auto times = grid(0.5, 0.0025);
  for (auto rep : {kPWLG, kPP, kII}) {
    for (auto input : {WindInput::Step, WindInput::Impulse}) {
      const auto a = closed.series(rep, input, times);
      const auto b = quad.series(rep, input, times);
      const auto check = [&](const std::vector<double>& x, const std::vector<double>& y, const char* what) {
        const double scale = std::max(max_abs(x), 1e-300);
        for (std::size_t i = 0; i < x.size(); ++i) {
          ASSERT_NEAR(x[i], y[i], 1e-6 * scale)
              << what << " " << representation_code(rep) << " input " << int(input) << " t=" << times[i];
        }
      };
      check(a.normal_force, b.normal_force, "N");
      check(a.moment, b.moment, "M");
      check(a.modal[0], b.modal[0], "Q1");
      check(a.modal[1], b.modal[1], "Q2");
    }
  }
}

TEST(GrowthFunctions, ClosedFormWithFittedShapesIsWithinTheFitError) {
  const auto body = c5_body();
  const auto modes = beam_like_modes(body);
  const GrowthFunctions closed(body, c5_flow_70s(), 75.3, modes, GrowthMethod::ClosedForm);
  const GrowthFunctions quad(body, c5_flow_70s(), 75.3, modes, GrowthMethod::Quadrature);
  double worst_fit = 0.0;
  for (const auto& fit : closed.mode_fits()[1]) worst_fit = std::max(worst_fit, fit.max_abs_error);
  // Bounded by the fit error times the total |dN| of the step: (2q/U) sum |S_e - S_s|.
  const double bound = worst_fit * closed.steady_state().normal_force * 1.2;
  for (double t : {0.03, 0.08, 0.2, 0.6}) {
    EXPECT_NEAR(closed.at(kPWLG, WindInput::Step, t).modal[1], quad.at(kPWLG, WindInput::Step, t).modal[1], bound);
  }
  EXPECT_LT(worst_fit, 0.05);
}

TEST(GrowthFunctions, SteadyValuesOfTheThreeRepresentationsAgree) {  // CR-326 App. III, Tables XI-XII
  const auto body = c5_body();
  const GrowthFunctions g(body, c5_flow_70s(), 75.3, beam_like_modes(body));
  const auto late = g.at(kPWLG, WindInput::Step, 20.0);
  const auto pp = g.at(kPP, WindInput::Step, 20.0);
  const auto ii = g.at(kII, WindInput::Step, 20.0);
  EXPECT_NEAR(late.normal_force, ii.normal_force, 1e-9 * ii.normal_force);
  EXPECT_NEAR(pp.normal_force, ii.normal_force, 1e-12 * ii.normal_force);
  EXPECT_NEAR(late.moment, ii.moment, 1e-9 * std::abs(ii.moment));
  for (int m = 0; m < 2; ++m) {
    EXPECT_NEAR(late.modal[m], ii.modal[m], 1e-9 * std::abs(ii.normal_force));
    EXPECT_NEAR(pp.modal[m], ii.modal[m], 1e-12 * std::abs(ii.normal_force));
  }
  // Steady normal force is slender-body theory's C_N,alpha = 2 on the base area: 2 q S_base / U.
  const double s_base = std::numbers::pi * 5.029 * 5.029;
  EXPECT_NEAR(ii.normal_force, 2.0 * 30000.0 * s_base / 401.699, 1e-9 * ii.normal_force);
}

TEST(GrowthFunctions, ImpulsiveIsTheDerivativeOfIndicial) {  // (II-38)-(II-40)
  const auto body = c5_body();
  for (auto method : {GrowthMethod::ClosedForm, GrowthMethod::Quadrature}) {
    const GrowthFunctions g(body, c5_flow_70s(), 75.3, beam_like_modes(body), method);
    for (auto rep : {kPWLG, kPP}) {
      // Away from the region joints, where PP's impulse is discontinuous.
      for (double t : {0.01, 0.035, 0.07, 0.1, 0.13, 0.2, 0.35}) {
        const double h = 1e-6;
        const auto up = g.at(rep, WindInput::Step, t + h), down = g.at(rep, WindInput::Step, t - h);
        const auto d = g.at(rep, WindInput::Impulse, t);
        const double scale = g.steady_state().normal_force / 0.01;
        EXPECT_NEAR(d.normal_force, (up.normal_force - down.normal_force) / (2 * h), 1e-5 * scale)
            << representation_code(rep) << " t=" << t;
        EXPECT_NEAR(d.moment, (up.moment - down.moment) / (2 * h), 1e-5 * scale * 50.0);
        EXPECT_NEAR(d.modal[0], (up.modal[0] - down.modal[0]) / (2 * h), 1e-5 * scale);
        EXPECT_NEAR(d.modal[1], (up.modal[1] - down.modal[1]) / (2 * h), 1e-5 * scale);
      }
    }
  }
}

TEST(GrowthFunctions, ImpulseIntegratesToTheStep) {
  // Integrate the impulsive force between its discontinuities (region entries and exits) and
  // compare with the indicial force: int_0^t N_i = N_s(t).
  const auto body = c5_body();
  const GrowthFunctions g(body, c5_flow_70s(), 75.3, beam_like_modes(body));
  const auto e = g.events();
  std::vector<double> breaks{0.0};
  for (double t : e.region_entry_s) breaks.push_back(t);
  for (double t : e.region_exit_s) breaks.push_back(t);
  breaks.push_back(1.0);
  std::sort(breaks.begin(), breaks.end());
  for (auto rep : {kPWLG, kPP}) {
    double n = 0.0, q2 = 0.0;
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
      if (breaks[i + 1] <= breaks[i]) continue;
      n += numerics::integrate_adaptive([&](double t) { return g.at(rep, WindInput::Impulse, t).normal_force; },
                                        breaks[i], breaks[i + 1], 1e-4, 1e-10).value;
      q2 += numerics::integrate_adaptive([&](double t) { return g.at(rep, WindInput::Impulse, t).modal[1]; },
                                         breaks[i], breaks[i + 1], 1e-4, 1e-10).value;
    }
    const auto step = g.at(rep, WindInput::Step, 1.0);
    EXPECT_NEAR(n, step.normal_force, 1e-8 * step.normal_force) << representation_code(rep);
    EXPECT_NEAR(q2, step.modal[1], 1e-8 * step.normal_force) << representation_code(rep);
  }
}

TEST(GrowthFunctions, PenetrationWithLiftGrowthTendsToPurePenetrationAsMachRadiusVanishes) {
  const auto body = c5_body();
  auto flow = c5_flow_70s();
  double previous_gap = 1e300;
  for (double mach : {1.345, 0.1, 0.01, 0.001}) {
    flow.mach = mach;
    const GrowthFunctions g(body, flow, 75.3, beam_like_modes(body));
    double gap = 0.0;
    for (double t : {0.01, 0.03, 0.06, 0.09, 0.12, 0.2}) {
      gap = std::max(gap, std::abs(g.at(kPWLG, WindInput::Step, t).normal_force - g.at(kPP, WindInput::Step, t).normal_force));
    }
    EXPECT_LT(gap, previous_gap) << "M = " << mach;
    previous_gap = gap;
  }
  const GrowthFunctions ref(body, c5_flow_70s(), 75.3, {});
  EXPECT_LT(previous_gap, 2e-3 * ref.steady_state().normal_force);
}

TEST(GrowthFunctions, PurePenetrationTendsToImmersionAsSpeedGrows) {
  // With the forces scaled by their steady value, the PP step differs from the II step only
  // during the penetration time L/U, so the integrated gap falls like 1/U.
  const auto body = c5_body();
  double previous = 1e300;
  for (double u : {400.0, 4000.0, 40000.0}) {
    const GrowthFunctions g(body, {1.345, u, 30000.0}, 75.3, {});
    const double steady = g.steady_state().normal_force;
    const double dt = body.length_m() / u / 2000.0;
    double gap = 0.0;
    for (int i = 0; i < 4000; ++i) {
      gap += dt * (steady - g.at(kPP, WindInput::Step, i * dt).normal_force) / steady;
    }
    EXPECT_LT(gap, previous * 0.11);
    previous = gap;
    EXPECT_NEAR(g.at(kPP, WindInput::Step, 1.01 * body.length_m() / u).normal_force, steady, 1e-12 * steady);
  }
}

TEST(GrowthFunctions, C5TimingAt70Seconds) {  // CR-326 §III.B, the text beside Figs. 1-6
  const auto body = c5_body();
  const GrowthFunctions g(body, c5_flow_70s(), 75.3, {});
  const auto e = g.events();
  ASSERT_EQ(e.region_entry_s.size(), 4u);
  const double entries[] = {0.0, 0.0216, 0.0500, 0.0930};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(e.region_entry_s[i], entries[i], 0.01 * std::max(entries[i], 0.0216));
  EXPECT_NEAR(e.region_exit_s.back(), 0.1065, 0.01 * 0.1065);
  EXPECT_NEAR(g.steady_time_s(kPP), 0.1065, 0.01 * 0.1065);
  EXPECT_NEAR(e.total_immersion_s, 0.2629, 0.01 * 0.2629);
}

TEST(GrowthFunctions, ImpulsiveForcesJumpAtRegionEntries) {
  // PP's impulsive normal force is 2 q S'(U tau): zero on cylinders, a step up where a cone
  // begins (CR-326 Fig. 4). PWLG carries half of it at the front plus the growth tail.
  const auto body = c5_body();
  const GrowthFunctions g(body, c5_flow_70s(), 75.3, {});
  const double u = 401.699, q = 30000.0;
  const double t = 40.0 / u;  // inside the flare
  const double s_prime = 2.0 * std::numbers::pi * body.radius_m(40.0) * body.radius_slope(40.0);
  EXPECT_NEAR(g.at(kPP, WindInput::Impulse, t).normal_force, 2.0 * q * s_prime, 1e-9 * q * s_prime);
  EXPECT_NEAR(g.at(kPP, WindInput::Impulse, 15.0 / u).normal_force, 0.0, 1e-9);  // on the S-IVB cylinder
  EXPECT_GT(g.at(kPWLG, WindInput::Impulse, 15.0 / u).normal_force, 0.0);        // lift still growing
}

TEST(GrowthFunctions, KernelTablesAreTheSeriesAtTheirTimes) {
  // The tables a penetration kernel interpolates: the step at the nodes and interior times and
  // the impulse below each node are series() at those times, bit for bit, with f0 carried
  // along the passes as their increments repeat (IncrementPattern: node to node, and every 4
  // interior times); carried or not, they agree to 1e-10 of the peak (the running sums'
  // rounding, a few 1e-11 after 700 increments). The impulse above a
  // node, expanded from the node's pass (first order in eps = 1e-12 tau), agrees with series()
  // at tau + eps to 1e-10 of the peak (the closed form's moments cancel at long times, where
  // each path's rounding shows at ~1e-11). Nodes every 2 m and at the region ends (events).
  const auto body = c5_body();
  const GrowthFunctions g(body, c5_flow_70s(), 75.3, beam_like_modes(body));
  const double u = g.flow().velocity_mps;
  for (const auto rep : {kPWLG, kPP}) {
    std::vector<double> sigma;
    for (double x = 0.0; x < 600.0; x += 2.0) sigma.push_back(x);
    for (double t : g.events().region_entry_s) sigma.push_back(u * t);
    for (double t : g.events().region_exit_s) sigma.push_back(u * t);
    std::sort(sigma.begin(), sigma.end());
    sigma.erase(std::unique(sigma.begin(), sigma.end(), [](double a, double b) { return b - a < 1e-9; }), sigma.end());
    std::vector<double> nodes, interior, below, above;
    for (double x : sigma) {
      const double tau = x / u, eps = 1e-12 * std::max(1.0, tau);
      nodes.push_back(tau);
      below.push_back(std::max(0.0, tau - eps));
      above.push_back(tau + eps);
    }
    for (std::size_t j = 0; j + 1 < nodes.size(); ++j) {
      for (double f : {0.1, 0.4, 0.7, 0.95}) interior.push_back(nodes[j] + f * (nodes[j + 1] - nodes[j]));
    }
    const auto tables = g.kernel_tables(rep, nodes, interior, 4);
    const auto same = [](const GrowthSeries& a, const GrowthSeries& b) {
      return a.normal_force == b.normal_force && a.moment == b.moment && a.modal == b.modal;
    };
    const IncrementPattern along_nodes{1, true}, along_interior{4, true};
    EXPECT_TRUE(same(tables.step_at_nodes, g.series(rep, WindInput::Step, nodes, along_nodes))) << representation_code(rep);
    EXPECT_TRUE(same(tables.step_at_interior, g.series(rep, WindInput::Step, interior, along_interior)))
        << representation_code(rep);
    EXPECT_TRUE(same(tables.impulse_below, g.series(rep, WindInput::Impulse, below, along_nodes))) << representation_code(rep);
    const auto direct = g.series(rep, WindInput::Impulse, above);
    const auto close_to = [&](const std::vector<double>& a, const std::vector<double>& b, const char* what, double tolerance) {
      ASSERT_EQ(a.size(), b.size());
      const double peak = max_abs(b);
      ASSERT_GT(peak, 0.0) << what;
      for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_NEAR(a[i], b[i], tolerance * peak) << representation_code(rep) << " " << what << " at " << i;
      }
    };
    const auto close = [&](const std::vector<double>& a, const std::vector<double>& b, const char* what) {
      close_to(a, b, what, 1e-10);
    };
    const auto plain_interior = g.series(rep, WindInput::Step, interior);
    close_to(tables.step_at_interior.normal_force, plain_interior.normal_force, "interior N", 1e-10);
    close_to(tables.step_at_interior.modal[0], plain_interior.modal[0], "interior Q1", 1e-10);
    const auto plain_below = g.series(rep, WindInput::Impulse, below);
    close_to(tables.impulse_below.normal_force, plain_below.normal_force, "below N", 1e-10);
    close_to(tables.impulse_below.modal[0], plain_below.modal[0], "below Q1", 1e-10);
    close(tables.impulse_above.normal_force, direct.normal_force, "N");
    close(tables.impulse_above.moment, direct.moment, "M");
    for (std::size_t m = 0; m < direct.modal.size(); ++m) close(tables.impulse_above.modal[m], direct.modal[m], "Q");
    // The one-sided limits differ where a cone begins behind the nose (the forces jump there).
    int jumps = 0;
    for (double t : g.events().region_entry_s) {
      const auto at = std::find(nodes.begin(), nodes.end(), (u * t) / u);
      if (t <= 0.0 || at == nodes.end()) continue;
      const auto j = static_cast<std::size_t>(at - nodes.begin());
      const double jump = tables.impulse_above.normal_force[j] - tables.impulse_below.normal_force[j];
      if (std::abs(jump) > 1e-3 * max_abs(direct.normal_force)) ++jumps;
    }
    EXPECT_GT(jumps, 0) << representation_code(rep);
  }
}

TEST(GrowthFunctions, RejectsClosedFormOnABoatTail) {
  const geometry::BodyOfRevolution boat({0, 2, 10, 12}, {0, 1, 1, 0.8});
  EXPECT_FALSE(GrowthFunctions::closed_form_applies(boat));
  EXPECT_THROW(GrowthFunctions(boat, c5_flow_70s(), 6.0, {}, GrowthMethod::ClosedForm), std::invalid_argument);
  const GrowthFunctions quad(boat, c5_flow_70s(), 6.0, {}, GrowthMethod::Quadrature);
  // A contracting tail carries negative lift: the steady force is 2 q S(L)/U.
  EXPECT_NEAR(quad.steady_state().normal_force, 2.0 * 30000.0 * std::numbers::pi * 0.64 / 401.699, 1e-9);
}

}  // namespace
}  // namespace aeroresp::aero
