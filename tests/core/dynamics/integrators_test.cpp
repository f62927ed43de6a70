#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "core/dynamics/exact_integrator.hpp"
#include "core/dynamics/linear_system.hpp"
#include "core/dynamics/response_events.hpp"
#include "core/dynamics/rk4_integrator.hpp"

namespace aeroresp::dynamics {
namespace {

// x'' + 2 zeta w x' + w^2 x = u as x = [x; x'].
LinearSystem oscillator(double w, double zeta) {
  LinearSystem sys;
  sys.F.resize(2, 2);
  sys.F << 0.0, 1.0, -w * w, -2.0 * zeta * w;
  sys.G.resize(2, 1);
  sys.G << 0.0, 1.0;
  return sys;
}

// Closed-form responses of the underdamped oscillator from rest (impulse: from x'(0) = 1).
// Each is the integral of the previous: x'_step = x_impulse, x'_ramp = x_step.
struct OscillatorClosedForm {
  double w, zeta;
  double wd() const { return w * std::sqrt(1.0 - zeta * zeta); }
  double impulse(double t) const { return std::exp(-zeta * w * t) * std::sin(wd() * t) / wd(); }
  double impulse_rate(double t) const {
    return std::exp(-zeta * w * t) * (std::cos(wd() * t) - zeta * w / wd() * std::sin(wd() * t));
  }
  double step(double t) const {
    return (1.0 - std::exp(-zeta * w * t) * (std::cos(wd() * t) + zeta * w / wd() * std::sin(wd() * t))) / (w * w);
  }
  double ramp(double t) const {
    const double a = 2.0 * zeta / (w * w * w), b = (zeta * w * a - 1.0 / (w * w)) / wd();
    return t / (w * w) - a + std::exp(-zeta * w * t) * (a * std::cos(wd() * t) + b * std::sin(wd() * t));
  }
};

std::vector<double> uniform_grid(double h, int steps, double start = 0.0) {
  std::vector<double> t;
  for (int i = 0; i <= steps; ++i) t.push_back(start + h * i);
  return t;
}

Eigen::MatrixXd sample(const std::vector<double>& t, double (*u)(double)) {
  Eigen::MatrixXd out(1, static_cast<Eigen::Index>(t.size()));
  for (std::size_t k = 0; k < t.size(); ++k) out(0, static_cast<Eigen::Index>(k)) = u(t[k]);
  return out;
}

double zero(double) { return 0.0; }
double one(double) { return 1.0; }
double ramp(double t) { return t; }

// ---------------------------------------------------------------------------------------------
// Exact (first-order-hold) discretization.

TEST(ExactDiscretization, BlocksMatchDirectFormulas) {
  const LinearSystem sys = oscillator(3.0, 0.2);
  const double h = 0.37;
  const ExactDiscretization d(sys, h);
  const Eigen::MatrixXd phi = (sys.F * h).exp();
  EXPECT_LT((d.phi() - phi).norm(), 1e-14);
  // Together the two weights are the zero-order-hold integral F^{-1} (Phi - I) G.
  const Eigen::MatrixXd zoh = sys.F.lu().solve((phi - Eigen::MatrixXd::Identity(2, 2)) * sys.G);
  EXPECT_LT((d.gamma_a() + d.gamma_b() - zoh).norm(), 1e-14);
  // The split between them: one step of a unit-slope ramp from rest against the closed form.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2), u0(1), u1(1);
  u0 << 0.0;
  u1 << h;
  const OscillatorClosedForm c{3.0, 0.2};
  const Eigen::VectorXd next = d.step(x, u0, u1);
  EXPECT_NEAR(next[0], c.ramp(h), 1e-15);
  EXPECT_NEAR(next[1], c.step(h), 1e-15);
  EXPECT_EQ(d.gamma().cols(), 2);
}

TEST(ExactIntegrator, OscillatorImpulseStepAndRampExactForAnyStep) {
  for (const double zeta : {0.0, 0.05, 0.7}) {
    const double w = 2.0 * std::numbers::pi;
    const LinearSystem sys = oscillator(w, zeta);
    const OscillatorClosedForm c{w, zeta};
    for (const double h : {1e-3, 0.01, 0.1, 0.7}) {
      const int steps = static_cast<int>(std::lround(10.0 / h));
      const auto t = uniform_grid(h, steps);
      ExactIntegrator integrator(sys);
      const Eigen::VectorXd rest = Eigen::VectorXd::Zero(2);
      Eigen::VectorXd kick(2);
      kick << 0.0, 1.0;
      const Trajectory impulse = integrator.integrate(kick, t, sample(t, zero));
      const Trajectory step = integrator.integrate(rest, t, sample(t, one));
      const Trajectory ramp_response = integrator.integrate(rest, t, sample(t, ramp));
      EXPECT_EQ(integrator.discretizations_built(), 1u);
      double e_impulse = 0.0, e_step = 0.0, e_ramp = 0.0;
      for (std::size_t k = 0; k < t.size(); ++k) {
        const auto i = static_cast<Eigen::Index>(k);
        e_impulse = std::max({e_impulse, std::abs(impulse.states(0, i) - c.impulse(t[k])),
                              std::abs(impulse.states(1, i) - c.impulse_rate(t[k]))});
        e_step = std::max(
            {e_step, std::abs(step.states(0, i) - c.step(t[k])), std::abs(step.states(1, i) - c.impulse(t[k]))});
        e_ramp = std::max({e_ramp, std::abs(ramp_response.states(0, i) - c.ramp(t[k])),
                           std::abs(ramp_response.states(1, i) - c.step(t[k]))});
      }
      EXPECT_LT(e_impulse, 1e-12) << "zeta " << zeta << " h " << h;
      EXPECT_LT(e_step, 1e-12) << "zeta " << zeta << " h " << h;
      EXPECT_LT(e_ramp, 1e-12) << "zeta " << zeta << " h " << h;
      // Rates are F x + G u: the acceleration of the step response is u - 2 zeta w x' - w^2 x.
      const Eigen::Index last = step.rates.cols() - 1;
      EXPECT_NEAR(step.rates(1, last), 1.0 - 2.0 * zeta * w * step.states(1, last) - w * w * step.states(0, last),
                  1e-12);
      EXPECT_DOUBLE_EQ(step.rates(0, last), step.states(1, last));
    }
  }
}

TEST(ExactIntegrator, NonUniformGridSharesDiscretizations) {
  const double w = 2.0 * std::numbers::pi, zeta = 0.05;
  const LinearSystem sys = oscillator(w, zeta);
  const OscillatorClosedForm c{w, zeta};
  // Fine part then coarse part, each built as start + i h (so steps differ by a few ulps).
  std::vector<double> t = uniform_grid(0.0005, 3000);
  for (int i = 1; i <= 3700; ++i) t.push_back(1.5 + 0.005 * i);
  ExactIntegrator integrator(sys);
  const Trajectory r = integrator.integrate(Eigen::VectorXd::Zero(2), t, sample(t, ramp));
  EXPECT_EQ(integrator.discretizations_built(), 2u);
  for (std::size_t k = 0; k < t.size(); k += 97) {
    EXPECT_NEAR(r.states(0, static_cast<Eigen::Index>(k)), c.ramp(t[k]), 1e-12) << t[k];
  }
  EXPECT_NEAR(r.states(0, r.states.cols() - 1), c.ramp(20.0), 1e-12);

  // The cache persists across calls; a new step length adds exactly one entry.
  integrator.integrate(Eigen::VectorXd::Zero(2), t, sample(t, one));
  EXPECT_EQ(integrator.discretizations_built(), 2u);
  t.push_back(20.0 + 0.0123);
  integrator.integrate(Eigen::VectorXd::Zero(2), t, sample(t, one));
  EXPECT_EQ(integrator.discretizations_built(), 3u);
  // Steps apart by more than 1e-12 relative get their own entry.
  integrator.discretization(0.005 * (1.0 + 1e-9));
  EXPECT_EQ(integrator.discretizations_built(), 4u);
  integrator.discretization(0.005 * (1.0 + 1e-13));
  EXPECT_EQ(integrator.discretizations_built(), 4u);
}

TEST(ExactIntegrator, HandlesSystemsWithoutInputsAndOneTime) {
  LinearSystem sys = oscillator(1.0, 0.0);
  sys.G.resize(2, 0);
  const auto t = uniform_grid(0.1, 100);
  Eigen::VectorXd x0(2);
  x0 << 1.0, 0.0;
  const Trajectory r = integrate_exact(sys, x0, t, Eigen::MatrixXd(0, 101));
  EXPECT_NEAR(r.states(0, 100), std::cos(10.0), 1e-13);
  const Trajectory single = integrate_exact(oscillator(1.0, 0.0), x0, {0.0}, Eigen::MatrixXd::Ones(1, 1));
  EXPECT_EQ(single.states.cols(), 1);
  EXPECT_DOUBLE_EQ(single.rates(1, 0), 0.0);  // -x + u = 0
}

TEST(ExactIntegrator, RejectsBadInput) {
  const LinearSystem sys = oscillator(1.0, 0.1);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(integrate_exact(sys, x0, {0.0, 0.1, 0.1}, Eigen::MatrixXd::Zero(1, 3)), std::invalid_argument);
  EXPECT_THROW(integrate_exact(sys, x0, {0.0, 0.1}, Eigen::MatrixXd::Zero(1, 3)), std::invalid_argument);
  EXPECT_THROW(integrate_exact(sys, Eigen::VectorXd::Zero(3), {0.0, 0.1}, Eigen::MatrixXd::Zero(1, 2)),
               std::invalid_argument);
  EXPECT_THROW(integrate_exact(sys, x0, {}, Eigen::MatrixXd::Zero(1, 0)), std::invalid_argument);
  EXPECT_THROW(ExactDiscretization(sys, 0.0), std::invalid_argument);
  LinearSystem bad = sys;
  bad.G.resize(3, 1);
  EXPECT_THROW(ExactIntegrator{bad}, std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Runge-Kutta.

double rk4_step_response_error(double w, double zeta, double h, double t_end) {
  const auto t = uniform_grid(h, static_cast<int>(std::lround(t_end / h)));
  const Trajectory r =
      integrate_rk4(oscillator(w, zeta), Eigen::VectorXd::Zero(2), t, [](double, Eigen::VectorXd& u) { u[0] = 1.0; });
  const OscillatorClosedForm c{w, zeta};
  double e = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    e = std::max(e, std::abs(r.states(0, static_cast<Eigen::Index>(k)) - c.step(t[k])));
  }
  return e;
}

TEST(Rk4Integrator, FourthOrderConvergence) {
  const double w = 2.0 * std::numbers::pi;
  for (const double zeta : {0.0, 0.05}) {
    const double e1 = rk4_step_response_error(w, zeta, 0.02, 5.0);
    const double e2 = rk4_step_response_error(w, zeta, 0.01, 5.0);
    const double e3 = rk4_step_response_error(w, zeta, 0.005, 5.0);
    EXPECT_GT(e1 / e2, 14.0) << zeta;
    EXPECT_LT(e1 / e2, 18.0) << zeta;
    EXPECT_GT(e2 / e3, 14.0) << zeta;
    EXPECT_LT(e2 / e3, 18.0) << zeta;
    // At h = 1e-3 (w h = 0.006) the step response (amplitude 2/w^2 = 0.05) is good to 1e-8.
    EXPECT_LT(rk4_step_response_error(w, zeta, 1e-3, 5.0), 1e-8) << zeta;
  }
}

TEST(Rk4Integrator, ImpulseResponseMatchesClosedForm) {
  const double w = 2.0 * std::numbers::pi, zeta = 0.05;
  const auto t = uniform_grid(1e-3, 5000);
  Eigen::VectorXd kick(2);
  kick << 0.0, 1.0;
  const Trajectory r = integrate_rk4(oscillator(w, zeta), kick, t, [](double, Eigen::VectorXd& u) { u[0] = 0.0; });
  const OscillatorClosedForm c{w, zeta};
  for (std::size_t k = 0; k < t.size(); k += 37) {
    EXPECT_NEAR(r.states(0, static_cast<Eigen::Index>(k)), c.impulse(t[k]), 1e-8);
    EXPECT_NEAR(r.states(1, static_cast<Eigen::Index>(k)), c.impulse_rate(t[k]), 1e-8);
    EXPECT_NEAR(r.rates(0, static_cast<Eigen::Index>(k)), c.impulse_rate(t[k]), 1e-8);
  }
}

TEST(Rk4Integrator, InputCalledOnceAscendingAndSampledFormAgrees) {
  const LinearSystem sys = oscillator(2.0 * std::numbers::pi, 0.1);
  std::vector<double> t = uniform_grid(0.01, 50);
  for (int i = 1; i <= 20; ++i) t.push_back(0.5 + 0.037 * i);  // non-uniform tail
  std::vector<double> calls;
  const auto u = [](double s) { return std::sin(3.0 * s) + s * s; };
  const Trajectory by_function = integrate_rk4(sys, Eigen::VectorXd::Zero(2), t, [&](double s, Eigen::VectorXd& v) {
    calls.push_back(s);
    v[0] = u(s);
  });
  ASSERT_EQ(calls.size(), 2 * t.size() - 1);
  for (std::size_t j = 1; j < calls.size(); ++j) EXPECT_GT(calls[j], calls[j - 1]);

  Eigen::MatrixXd half(1, static_cast<Eigen::Index>(calls.size()));
  for (std::size_t k = 0; k < t.size(); ++k) {
    half(0, static_cast<Eigen::Index>(2 * k)) = u(t[k]);
    if (k + 1 < t.size()) half(0, static_cast<Eigen::Index>(2 * k + 1)) = u(t[k] + 0.5 * (t[k + 1] - t[k]));
    EXPECT_DOUBLE_EQ(calls[2 * k], t[k]);
  }
  const Trajectory sampled = integrate_rk4_sampled(sys, Eigen::VectorXd::Zero(2), t, half);
  EXPECT_EQ((sampled.states - by_function.states).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((sampled.rates - by_function.rates).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_THROW(integrate_rk4_sampled(sys, Eigen::VectorXd::Zero(2), t, half.leftCols(3)), std::invalid_argument);
}

// Two masses on springs with proportional damping, both forced: 4 coupled states, 2 inputs.
LinearSystem two_mass_system() {
  Eigen::Matrix2d k, c;
  k << 30.0, -10.0, -10.0, 10.0;
  c = 0.02 * k + 0.1 * Eigen::Matrix2d::Identity();
  LinearSystem sys;
  sys.F = Eigen::MatrixXd::Zero(4, 4);
  sys.F.topRightCorner(2, 2).setIdentity();
  sys.F.bottomLeftCorner(2, 2) = -k;
  sys.F.bottomRightCorner(2, 2) = -c;
  sys.G = Eigen::MatrixXd::Zero(4, 2);
  sys.G(2, 0) = 1.0;
  sys.G(3, 1) = 0.5;
  return sys;
}

void smooth_forcing(double t, Eigen::VectorXd& u) {
  u[0] = 1.0 - std::exp(-t / 0.2);
  u[1] = std::sin(3.0 * t) * std::exp(-0.5 * t);
}

// Largest state and rate differences of the exact integration on a grid of step h against
// RK4 at h/2 over 5 s (the reference: RK4's error there is ~(w h)^4 ~ 1e-11), relative to the
// largest value of each.
double hold_error_on_coupled_system(double h) {
  const LinearSystem sys = two_mass_system();
  Eigen::VectorXd x0(4);
  x0 << 0.01, -0.02, 0.1, 0.0;
  const int steps = static_cast<int>(std::lround(5.0 / h));
  const auto t = uniform_grid(h, steps);
  Eigen::MatrixXd inputs(2, steps + 1);
  Eigen::VectorXd u(2);
  for (int k = 0; k <= steps; ++k) {
    smooth_forcing(t[static_cast<std::size_t>(k)], u);
    inputs.col(k) = u;
  }
  ExactIntegrator integrator(sys);
  const Trajectory exact = integrator.integrate(x0, t, inputs);
  EXPECT_EQ(integrator.discretizations_built(), 1u);
  const Trajectory rk = integrate_rk4(sys, x0, uniform_grid(0.5 * h, 2 * steps), smooth_forcing);
  const double state_scale = rk.states.cwiseAbs().maxCoeff(), rate_scale = rk.rates.cwiseAbs().maxCoeff();
  double e = 0.0;
  for (int k = 0; k <= steps; ++k) {
    e = std::max(e, (exact.states.col(k) - rk.states.col(2 * k)).cwiseAbs().maxCoeff() / state_scale);
    e = std::max(e, (exact.rates.col(k) - rk.rates.col(2 * k)).cwiseAbs().maxCoeff() / rate_scale);
  }
  return e;
}

TEST(Integrators, ExactAndRk4AgreeOnCoupledSystem) {
  // The hold is exact only for linear u; for smooth u its error is ~h^2 u''/12 through the
  // system's gain (u'' = 25 at t = 0 here, lightly damped modes), so it agrees with RK4 to
  // second order in the input grid: 1.4e-6 of the response at h = 1e-3.
  const double coarse = hold_error_on_coupled_system(2e-3), fine = hold_error_on_coupled_system(1e-3);
  EXPECT_LT(fine, 3e-6);
  EXPECT_GT(coarse / fine, 3.5);
  EXPECT_LT(coarse / fine, 4.5);
  // With forcing linear in t the two agree to RK4's own error.
  const LinearSystem sys = two_mass_system();
  const auto t = uniform_grid(1e-3, 3000);
  Eigen::MatrixXd inputs(2, 3001);
  for (int k = 0; k <= 3000; ++k) inputs.col(k) << 1.0 + 2.0 * t[k], -0.5 * t[k];
  const Trajectory exact = integrate_exact(sys, Eigen::VectorXd::Zero(4), t, inputs);
  const Trajectory rk = integrate_rk4(sys, Eigen::VectorXd::Zero(4), t,
                                      [](double s, Eigen::VectorXd& u) { u << 1.0 + 2.0 * s, -0.5 * s; });
  EXPECT_LT((exact.states - rk.states).cwiseAbs().maxCoeff(), 1e-10 * rk.states.cwiseAbs().maxCoeff());
}

// A sixth-order lag (s + 10)(s + 20)...(s + 200)... in companion form, as control/actuator
// polynomials enter the vehicle models: ||F|| ~ 1e10 while the eigenvalues are at most 200,
// so an unbalanced exponential of F h loses up to 1e-4 of Phi.
LinearSystem companion_lag() {
  const std::vector<double> poles{10.0, 25.0, 50.0, 90.0, 140.0, 200.0};
  Eigen::VectorXd c = Eigen::VectorXd::Zero(7);  // monic polynomial coefficients, c[k] of s^k
  c[0] = 1.0;
  for (const double p : poles) {
    Eigen::VectorXd next = Eigen::VectorXd::Zero(7);
    next.tail(6) = c.head(6);  // times s
    next += p * c;
    c = next;
  }
  LinearSystem sys;
  sys.F = Eigen::MatrixXd::Zero(6, 6);
  sys.F.topRightCorner(5, 5).setIdentity();
  sys.F.row(5) = -c.head(6).transpose();
  sys.G = Eigen::MatrixXd::Zero(6, 1);
  sys.G(5, 0) = c[0];  // unit static gain on the first state
  return sys;
}

TEST(ExactDiscretization, AccurateForBadlyScaledSystems) {
  // Diagonal similarity S F S^-1 of a well-scaled system must discretize to S Phi S^-1.
  LinearSystem base = two_mass_system();
  Eigen::VectorXd s(4);
  s << 1.0, 1e5, 1e-4, 1e9;
  LinearSystem scaled{s.asDiagonal() * base.F * s.cwiseInverse().asDiagonal(), s.asDiagonal() * base.G};
  for (const double h : {0.0005, 0.005, 0.1}) {
    const ExactDiscretization d(base, h), ds(scaled, h);
    const Eigen::MatrixXd phi = s.asDiagonal() * d.phi() * s.cwiseInverse().asDiagonal();
    const Eigen::MatrixXd ga = s.asDiagonal() * d.gamma_a(), gb = s.asDiagonal() * d.gamma_b();
    // Compare row by row relative to each row's size (rows carry the scale of their state).
    for (Eigen::Index i = 0; i < 4; ++i) {
      EXPECT_LT((ds.phi().row(i) - phi.row(i)).norm(), 1e-14 * phi.row(i).norm()) << h << " row " << i;
      EXPECT_LT((ds.gamma_a().row(i) - ga.row(i)).norm(), 1e-14 * ga.row(i).norm()) << h << " row " << i;
      EXPECT_LT((ds.gamma_b().row(i) - gb.row(i)).norm(), 1e-14 * gb.row(i).norm()) << h << " row " << i;
    }
  }
  // The companion-form lag against RK4 on a step input (RK4 at h = 1e-4: (200 h)^4 ~ 1e-10).
  const LinearSystem lag = companion_lag();
  const auto t = uniform_grid(0.005, 400);
  const Trajectory exact = integrate_exact(lag, Eigen::VectorXd::Zero(6), t, Eigen::MatrixXd::Ones(1, 401));
  const Trajectory rk = integrate_rk4(lag, Eigen::VectorXd::Zero(6), uniform_grid(1e-4, 20000),
                                      [](double, Eigen::VectorXd& u) { u[0] = 1.0; });
  for (Eigen::Index i = 0; i < 6; ++i) {
    const double scale = rk.states.row(i).cwiseAbs().maxCoeff();
    for (Eigen::Index k = 0; k <= 400; k += 10) {
      EXPECT_NEAR(exact.states(i, k), rk.states(i, 50 * k), 1e-9 * scale) << "state " << i << " t " << t[k];
    }
  }
  EXPECT_NEAR(exact.states(0, 400), 1.0, 1e-7);  // settling to the static gain (e^{-20} left)
}

// ---------------------------------------------------------------------------------------------
// Step schedules.

TEST(StepSchedule, ReproducesTableICounts) {
  // CR-326 Table I, 70-s row: 0.0005 s to 0.03 s, 0.001 s to 0.40 s, 0.003 s to the end.
  const StepSchedule s{0.0005, 0.03, 0.001, 0.40, 0.003};
  const auto t = schedule_times(s, 20.0);
  // 60 + 370 + ceil(19.6 / 0.003) = 60 + 370 + 6534 steps.
  ASSERT_EQ(t.size(), 6965u);
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_EQ(t[60], 0.03);
  EXPECT_EQ(t[430], 0.40);
  EXPECT_EQ(t.back(), 20.0);
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double h = t[k] - t[k - 1], dt = k <= 60 ? 0.0005 : (k <= 430 ? 0.001 : 0.003);
    if (k + 1 < t.size()) {
      EXPECT_NEAR(h, dt, 1e-13) << k;
    } else {
      EXPECT_NEAR(h, 0.001, 1e-12);  // shortened to land on 20 s
    }
  }
  const auto halved = schedule_times(s, 20.0, 2);
  EXPECT_EQ(halved.size(), 120u + 740u + 13067u + 1u);
  EXPECT_EQ(halved[120], 0.03);
  EXPECT_EQ(halved.back(), 20.0);
  // A record ending inside the first segment; boundaries that are whole step counts.
  EXPECT_EQ(schedule_times(s, 0.01).size(), 21u);
  EXPECT_EQ(schedule_times({0.01, 1.0, 0.02, 2.0, 0.05}, 3.0).size(), 100u + 50u + 20u + 1u);
}

TEST(StepSchedule, RejectsBadSchedules) {
  EXPECT_THROW(schedule_times({0.0, 0.03, 0.001, 0.4, 0.003}, 20.0), std::invalid_argument);
  EXPECT_THROW(schedule_times({0.0005, 0.5, 0.001, 0.4, 0.003}, 20.0), std::invalid_argument);
  EXPECT_THROW(schedule_times({0.0005, 0.03, 0.001, 0.4, 0.003}, 0.0), std::invalid_argument);
  EXPECT_THROW(schedule_times({0.0005, 0.03, 0.001, 0.4, 0.003}, 20.0, 0), std::invalid_argument);
}

TEST(StepSchedule, Rk4OnTableIScheduleMatchesExact) {
  const double w = 2.0 * std::numbers::pi, zeta = 0.05;
  const auto t = schedule_times({0.0005, 0.03, 0.001, 0.40, 0.003}, 20.0);
  const Trajectory r =
      integrate_rk4(oscillator(w, zeta), Eigen::VectorXd::Zero(2), t, [](double, Eigen::VectorXd& u) { u[0] = 1.0; });
  const OscillatorClosedForm c{w, zeta};
  // (w dt)^4 t w / 120 ~ 1e-6 relative at dt = 0.003 over 20 s.
  EXPECT_NEAR(r.states(0, r.states.cols() - 1), c.step(20.0), 1e-6 * 2.0 / (w * w));
}

// ---------------------------------------------------------------------------------------------
// Events.

// Events of sin(w t) e^{-a t} sampled every dt over 20 s against the analytic times:
// extrema at (atan(w/a) + j pi)/w (maxima for even j), crossings at j pi / w, j >= 1.
void check_damped_sine_events(double w, double a, double dt, double extremum_tol, double cross_tol, double value_tol) {
  const int n = static_cast<int>(std::lround(20.0 / dt));
  std::vector<double> t;
  Eigen::VectorXd v(n + 1), r(n + 1);
  for (int k = 0; k <= n; ++k) {
    const double s = dt * k;
    t.push_back(s);
    v[k] = std::sin(w * s) * std::exp(-a * s);
    r[k] = (w * std::cos(w * s) - a * std::sin(w * s)) * std::exp(-a * s);
  }
  std::vector<ResponseEvent> expected;
  const double phase = std::atan2(w, a);
  for (int j = 0; (phase + j * std::numbers::pi) / w < 20.0; ++j) {
    const double te = (phase + j * std::numbers::pi) / w, tc = (j + 1) * std::numbers::pi / w;
    expected.push_back({te, std::sin(w * te) * std::exp(-a * te), j % 2 == 0 ? EventType::Max : EventType::Min});
    if (tc < 20.0) expected.push_back({tc, 0.0, EventType::Cross});
  }
  const auto events = find_events(t, v, r, 1e-12);
  ASSERT_EQ(events.size(), expected.size()) << "w " << w;
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].type, expected[i].type) << i;
    const double tol = expected[i].type == EventType::Cross ? cross_tol : extremum_tol;
    EXPECT_NEAR(events[i].time_s, expected[i].time_s, tol) << "w " << w << " event " << i;
    EXPECT_NEAR(events[i].value, expected[i].value, value_tol) << "w " << w << " event " << i;
  }
}

TEST(ResponseEvents, DampedSineSampledCoarsely) {
  // The Hermite slope is off by up to dt^3 |x''''| / 125 inside an interval, which moves an
  // extremum by ~dt^3 w^2 / 125: 3e-7 s at w = 0.8 rad/s, dt = 0.05 s (measured 3.6e-7).
  check_damped_sine_events(0.8, 0.2, 0.05, 1e-6, 1e-6, 1e-8);
  // At 1 Hz the same sampling still finds every event; crossings stay within 1e-6 s (x'''' ~ x
  // vanishes there), extrema within the dt^3 w^2 / 125 bound (4e-5 s, measured 3.7e-5) and
  // their values within the interpolant's (w dt)^4 / 384 (2.5e-5, measured 6e-6).
  const double wdt = 2.0 * std::numbers::pi * 0.05;
  check_damped_sine_events(2.0 * std::numbers::pi, 0.3, 0.05, wdt * wdt * 0.05 / 110.0, 1e-6, wdt * wdt * wdt * wdt / 384.0);
}

TEST(ResponseEvents, CubicReproducedExactlyWithSeveralEventsInOneInterval) {
  // p = t^3 - t on [-2, 2]: one Hermite interval holds the whole cubic.
  const std::vector<double> t{-2.0, 2.0};
  Eigen::VectorXd v(2), r(2);
  v << -6.0, 6.0;
  r << 11.0, 11.0;
  const auto e = find_events(t, v, r, 0.0);
  ASSERT_EQ(e.size(), 5u);
  const double x = 1.0 / std::sqrt(3.0);
  EXPECT_EQ(e[0].type, EventType::Cross);
  EXPECT_NEAR(e[0].time_s, -1.0, 1e-11);
  EXPECT_EQ(e[1].type, EventType::Max);
  EXPECT_NEAR(e[1].time_s, -x, 1e-11);
  EXPECT_NEAR(e[1].value, x - x * x * x, 1e-12);
  EXPECT_EQ(e[2].type, EventType::Cross);
  EXPECT_NEAR(e[2].time_s, 0.0, 1e-11);
  EXPECT_EQ(e[3].type, EventType::Min);
  EXPECT_NEAR(e[3].time_s, x, 1e-11);
  EXPECT_EQ(e[4].type, EventType::Cross);
  EXPECT_NEAR(e[4].time_s, 1.0, 1e-11);
}

TEST(ResponseEvents, RestAndNoiseGiveNoSpuriousEvents) {
  // At rest for 1 s, a smooth rise to a maximum, back to rest, then rounding noise.
  std::vector<double> t;
  std::vector<double> vs, rs;
  for (int k = 0; k <= 400; ++k) {
    const double s = 0.01 * k;
    t.push_back(s);
    if (s <= 1.0 || s >= 2.0) {
      vs.push_back(s >= 2.0 ? ((k % 2) ? -1e-15 : 1e-15) : 0.0);  // +1e-15 at 2 s: no true crossing
      rs.push_back(s >= 2.0 ? ((k % 2) ? -1e-13 : 1e-13) : 0.0);
    } else {
      vs.push_back(std::pow(std::sin(std::numbers::pi * (s - 1.0)), 2));
      rs.push_back(std::numbers::pi * std::sin(2.0 * std::numbers::pi * (s - 1.0)));
    }
  }
  const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(vs.data(), static_cast<Eigen::Index>(vs.size()));
  const Eigen::VectorXd r = Eigen::Map<const Eigen::VectorXd>(rs.data(), static_cast<Eigen::Index>(rs.size()));
  const auto events = find_events(t, v, r, 1e-9);
  int crossings = 0, maxima = 0;
  for (const auto& e : events) {
    crossings += e.type == EventType::Cross;
    if (e.type == EventType::Max && e.value > 0.5) {
      ++maxima;
      EXPECT_NEAR(e.time_s, 1.5, 1e-6);
      EXPECT_NEAR(e.value, 1.0, 1e-6);
    }
    EXPECT_GT(e.time_s, 1.0);  // nothing while at rest
  }
  EXPECT_EQ(crossings, 0);
  EXPECT_EQ(maxima, 1);
  // Without a tolerance the noise crosses zero at every sample.
  int noisy = 0;
  for (const auto& e : find_events(t, v, r, 0.0)) noisy += e.type == EventType::Cross;
  EXPECT_GT(noisy, 100);
}

TEST(ResponseEvents, ChangeThroughExactZeroIsPlacedThere) {
  const std::vector<double> t{0.0, 1.0, 2.0};
  Eigen::VectorXd v(3), r(3);
  v << -1.0, 0.0, 1.0;
  r << 1.0, 1.0, 1.0;
  auto e = find_events(t, v, r, 0.0);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].type, EventType::Cross);
  EXPECT_DOUBLE_EQ(e[0].time_s, 1.0);
  v << 0.0, 1.0, 0.0;
  r << 2.0, 0.0, -2.0;
  e = find_events(t, v, r, 0.0);
  ASSERT_EQ(e.size(), 1u);  // no crossing at either end: the value only touches zero there
  EXPECT_EQ(e[0].type, EventType::Max);
  EXPECT_DOUBLE_EQ(e[0].time_s, 1.0);
  EXPECT_DOUBLE_EQ(e[0].value, 1.0);
  EXPECT_THROW(find_events({0.0, 0.0}, v.head(2), r.head(2), 0.0), std::invalid_argument);
  EXPECT_THROW(find_events(t, v.head(2), r, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace aeroresp::dynamics
