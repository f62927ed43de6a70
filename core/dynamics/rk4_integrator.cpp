#include "core/dynamics/rk4_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aeroresp::dynamics {

namespace {

// Step counts within this fraction of a whole number are whole: keeps rounding in
// (end - start) / dt from adding a sliver step.
constexpr double kSliverFraction = 1e-9;

void append_segment(std::vector<double>& times, double start, double end, double dt) {
  if (!(end > start)) return;
  const double steps = (end - start) / dt;
  const long count = std::max(1L, static_cast<long>(std::ceil(steps - kSliverFraction)));
  for (long i = 1; i < count; ++i) times.push_back(start + static_cast<double>(i) * dt);
  times.push_back(end);  // exactly on the boundary
}

void require_rk4_grid(const LinearSystem& sys, const Eigen::VectorXd& x0, const std::vector<double>& times) {
  require_consistent(sys);
  if (x0.size() != sys.F.rows()) throw std::invalid_argument("integrate_rk4: x0 must have one entry per state");
  if (times.empty()) throw std::invalid_argument("integrate_rk4: at least one time is needed");
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]))
      throw std::invalid_argument("integrate_rk4: time " + std::to_string(k) + " is not finite");
    if (k > 0 && !(times[k] > times[k - 1])) {
      throw std::invalid_argument("integrate_rk4: times must increase strictly (index " + std::to_string(k) + ")");
    }
  }
}

// fetch(j, t, u) fills u with the input at half-step sample j (time t), j = 0 .. 2N ascending.
template <class Fetch>
Trajectory rk4(const LinearSystem& sys, const Eigen::VectorXd& x0, const std::vector<double>& times, Fetch&& fetch) {
  const Eigen::MatrixXd& F = sys.F;
  const Eigen::MatrixXd& G = sys.G;
  const Eigen::Index n = F.rows(), m = G.cols();
  const Eigen::Index count = static_cast<Eigen::Index>(times.size());

  Trajectory out;
  out.time_s = times;
  out.states.resize(n, count);
  out.rates.resize(n, count);
  out.states.col(0) = x0;

  // Work vectors allocated once; G u is formed once per sample (the midpoint one serves k2 and k3).
  Eigen::VectorXd u(m), gu0(n), guh(n), gu1(n), k2(n), k3(n), k4(n), xt(n);
  fetch(0, times[0], u);
  gu0.noalias() = G * u;
  for (Eigen::Index k = 0; k + 1 < count; ++k) {
    const double t = times[k], h = times[k + 1] - t;
    fetch(2 * k + 1, t + 0.5 * h, u);
    guh.noalias() = G * u;
    fetch(2 * k + 2, times[k + 1], u);
    gu1.noalias() = G * u;

    const auto x = out.states.col(k);
    auto k1 = out.rates.col(k);  // the stage-1 slope is the rate at t_k
    k1.noalias() = F * x;
    k1 += gu0;
    xt = x + (0.5 * h) * k1;
    k2.noalias() = F * xt;
    k2 += guh;
    xt = x + (0.5 * h) * k2;
    k3.noalias() = F * xt;
    k3 += guh;
    xt = x + h * k3;
    k4.noalias() = F * xt;
    k4 += gu1;
    out.states.col(k + 1) = x + (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4);
    gu0.swap(gu1);
  }
  auto last = out.rates.col(count - 1);
  last.noalias() = F * out.states.col(count - 1);
  last += gu0;
  return out;
}

}  // namespace

std::vector<double> schedule_times(const StepSchedule& s, double t_end, int refinement) {
  for (double v : {s.dt1, s.t1, s.dt2, s.t2, s.dt3, t_end}) {
    if (!std::isfinite(v)) throw std::invalid_argument("schedule_times: schedule entries must be finite");
  }
  if (!(s.dt1 > 0.0 && s.dt2 > 0.0 && s.dt3 > 0.0))
    throw std::invalid_argument("schedule_times: steps must be positive");
  if (!(s.t1 >= 0.0 && s.t2 >= s.t1)) throw std::invalid_argument("schedule_times: need 0 <= t1 <= t2");
  if (!(t_end > 0.0)) throw std::invalid_argument("schedule_times: t_end must be positive");
  if (refinement < 1) throw std::invalid_argument("schedule_times: refinement must be at least 1");

  const double r = static_cast<double>(refinement);
  const double b1 = std::min(s.t1, t_end), b2 = std::min(s.t2, t_end);
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(r * (b1 / s.dt1 + (b2 - b1) / s.dt2 + (t_end - b2) / s.dt3)) + 4);
  times.push_back(0.0);
  append_segment(times, 0.0, b1, s.dt1 / r);
  append_segment(times, b1, b2, s.dt2 / r);
  append_segment(times, b2, t_end, s.dt3 / r);
  return times;
}

Trajectory integrate_rk4(const LinearSystem& sys, const Eigen::VectorXd& x0, const std::vector<double>& times,
                         const InputFunction& input) {
  require_rk4_grid(sys, x0, times);
  if (sys.G.cols() > 0 && !input) throw std::invalid_argument("integrate_rk4: an input function is needed");
  const Eigen::Index m = sys.G.cols();
  return rk4(sys, x0, times, [&](Eigen::Index, double t, Eigen::VectorXd& u) {
    if (m == 0) return;
    input(t, u);
    if (u.size() != m) throw std::invalid_argument("integrate_rk4: the input function changed the size of u");
  });
}

Trajectory integrate_rk4_sampled(const LinearSystem& sys, const Eigen::VectorXd& x0, const std::vector<double>& times,
                                 const Eigen::MatrixXd& half_step_inputs) {
  require_rk4_grid(sys, x0, times);
  const Eigen::Index m = sys.G.cols();
  const Eigen::Index samples = 2 * static_cast<Eigen::Index>(times.size()) - 1;
  if (half_step_inputs.rows() != m || half_step_inputs.cols() != samples) {
    throw std::invalid_argument("integrate_rk4_sampled: inputs must be m x (2 steps + 1)");
  }
  return rk4(sys, x0, times, [&](Eigen::Index j, double, Eigen::VectorXd& u) { u = half_step_inputs.col(j); });
}

}  // namespace aeroresp::dynamics
