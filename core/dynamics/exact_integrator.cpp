#include "core/dynamics/exact_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <utility>

namespace aeroresp::dynamics {

namespace {

// Steps this close (relative) are the same step.
constexpr double kSameStepRelative = 1e-12;
// A grid built as t0 + i h has differences t_{k+1} - t_k off by up to an ulp of t (2.2e-12
// of h at t / h = 1e4): steps within a few ulps of the grid times are the same step too, so
// a long fine grid does not split into many near-identical discretizations.
constexpr double kGridRoundingUlps = 8.0;

bool same_step(double a, double b, double t_max) {
  const double tolerance =
      kSameStepRelative * std::max(a, b) + kGridRoundingUlps * std::numeric_limits<double>::epsilon() * t_max;
  return std::abs(a - b) <= tolerance;
}

void require_grid(const Eigen::VectorXd& x0, const std::vector<double>& times, const Eigen::MatrixXd& inputs,
                  Eigen::Index n, Eigen::Index m) {
  if (x0.size() != n) throw std::invalid_argument("integrate_exact: x0 must have one entry per state");
  if (times.empty()) throw std::invalid_argument("integrate_exact: at least one time is needed");
  if (inputs.rows() != m || inputs.cols() != static_cast<Eigen::Index>(times.size())) {
    throw std::invalid_argument("integrate_exact: inputs must be m x times");
  }
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]))
      throw std::invalid_argument("integrate_exact: time " + std::to_string(k) + " is not finite");
    if (k > 0 && !(times[k] > times[k - 1])) {
      throw std::invalid_argument("integrate_exact: times must increase strictly (index " + std::to_string(k) + ")");
    }
  }
}

// Diagonal similarity A <- D^-1 A D by powers of two (exact in floating point) that evens out
// each state's row and column norms (Parlett & Reinsch 1969, the scaling of LAPACK's dgebal).
// Returns D. Scaling-and-squaring exponentials are accurate relative to ||A||; vehicle models
// mix units and carry control polynomials in companion form (||F|| ~ 1e10 with eigenvalues
// ~ 1e2), where unbalanced e^{F h} is off by 1e-5..1e-4 and the error grows step by step.
Eigen::VectorXd balance(Eigen::MatrixXd& a) {
  constexpr int kMaxSweeps = 64;
  constexpr double kWorthwhile = 0.95;  // rescale only when it cuts the norm by 5 %
  const Eigen::Index n = a.rows();
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    bool changed = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double diagonal = std::abs(a(i, i));
      double c = a.col(i).cwiseAbs().sum() - diagonal, r = a.row(i).cwiseAbs().sum() - diagonal;
      if (c == 0.0 || r == 0.0 || !std::isfinite(c + r)) continue;  // decoupled or unscalable
      const double before = c + r;
      double f = 1.0;
      while (c < 0.5 * r) {
        c *= 2.0;
        r *= 0.5;
        f *= 2.0;
      }
      while (c >= 2.0 * r) {
        c *= 0.5;
        r *= 2.0;
        f *= 0.5;
      }
      if (c + r < kWorthwhile * before) {
        changed = true;
        d[i] *= f;
        a.row(i) /= f;
        a.col(i) *= f;
      }
    }
    if (!changed) break;
  }
  return d;
}

}  // namespace

ExactDiscretization::ExactDiscretization(const LinearSystem& sys, double h) : h_(h) {
  require_consistent(sys);
  if (!(h > 0.0) || !std::isfinite(h))
    throw std::invalid_argument("ExactDiscretization: step must be positive and finite");
  const Eigen::Index n = sys.F.rows(), m = sys.G.cols();

  // Block algebra. With M = [[F h, G h, 0], [0, 0, I], [0, 0, 0]] ((n+2m) square) and
  // z' = M z on tau in [0, 1] from z(0) = [x_k; u_k; du], du = u_{k+1} - u_k: the third block
  // stays du, the second is u_k + tau du = u(t_k + tau h) (the first-order hold), and the first
  // obeys dx/dtau = h (F x + G u), the system itself in scaled time. So z(1) = e^M z(0) and
  //   e^M = [[Phi, E12, E13], [0, I, I], [0, 0, I]],   Phi = e^{F h},
  //   E12 = int_0^h e^{F s} ds G,   E13 = (1/h) int_0^h e^{F (h - s)} s ds G,
  //   x_{k+1} = Phi x_k + E12 u_k + E13 (u_{k+1} - u_k),
  // hence Gamma_a = E12 - E13 and Gamma_b = E13, all from one exponential. A diagonal
  // similarity keeps this block pattern, so M is balanced first: e^M = D e^{D^-1 M D} D^-1.
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + 2 * m, n + 2 * m);
  aug.topLeftCorner(n, n) = sys.F * h;
  aug.block(0, n, n, m) = sys.G * h;
  aug.block(n, n + m, m, m).setIdentity();
  const Eigen::VectorXd d = balance(aug);
  const Eigen::MatrixXd e = d.asDiagonal() * Eigen::MatrixXd(aug.exp()) * d.cwiseInverse().asDiagonal();

  phi_ = e.topLeftCorner(n, n);
  gamma_b_ = e.block(0, n + m, n, m);
  gamma_a_ = e.block(0, n, n, m) - gamma_b_;
  gamma_.resize(n, 2 * m);
  gamma_ << gamma_a_, gamma_b_;
}

Eigen::VectorXd ExactDiscretization::step(const Eigen::VectorXd& x, const Eigen::VectorXd& u0,
                                          const Eigen::VectorXd& u1) const {
  if (x.size() != phi_.rows() || u0.size() != gamma_a_.cols() || u1.size() != gamma_b_.cols()) {
    throw std::invalid_argument("ExactDiscretization::step: state or input size mismatch");
  }
  Eigen::VectorXd next = phi_ * x;
  next.noalias() += gamma_a_ * u0;
  next.noalias() += gamma_b_ * u1;
  return next;
}

ExactIntegrator::ExactIntegrator(LinearSystem sys) : sys_(std::move(sys)) { require_consistent(sys_); }

std::size_t ExactIntegrator::cache_index(double h, double t_max) {
  for (std::size_t i = 0; i < cache_.size(); ++i) {
    if (same_step(cache_[i].step_length(), h, t_max)) return i;
  }
  cache_.emplace_back(sys_, h);
  return cache_.size() - 1;
}

const ExactDiscretization& ExactIntegrator::discretization(double h) { return cache_[cache_index(h, 0.0)]; }

Trajectory ExactIntegrator::integrate(const Eigen::VectorXd& x0, const std::vector<double>& times,
                                      const Eigen::MatrixXd& inputs) {
  Trajectory out;
  integrate(x0, times, inputs, out);
  return out;
}

void ExactIntegrator::integrate(const Eigen::VectorXd& x0, const std::vector<double>& times,
                                const Eigen::MatrixXd& inputs, Trajectory& out) {
  const Eigen::Index n = sys_.F.rows(), m = sys_.G.cols();
  require_grid(x0, times, inputs, n, m);
  const Eigen::Index count = static_cast<Eigen::Index>(times.size());

  if (&out.time_s != &times) out.time_s.assign(times.begin(), times.end());
  out.states.resize(n, count);  // no reallocation when the size is unchanged
  out.rates.resize(n, count);
  out.states.col(0) = x0;

  // Grids are runs of equal steps: look the discretization up only when the step changes.
  const ExactDiscretization* d = nullptr;
  for (Eigen::Index k = 0; k + 1 < count; ++k) {
    const double h = times[k + 1] - times[k];
    const double t_max = std::max(std::abs(times[k]), std::abs(times[k + 1]));
    if (d == nullptr || !same_step(d->step_length(), h, t_max)) d = &cache_[cache_index(h, t_max)];
    auto next = out.states.col(k + 1);
    next.noalias() = d->phi() * out.states.col(k);
    if (m > 0) {
      // Columns k and k+1 of the column-major inputs are contiguous: [u_k; u_{k+1}] in place.
      const Eigen::Map<const Eigen::VectorXd> u01(inputs.data() + k * m, 2 * m);
      next.noalias() += d->gamma() * u01;
    }
  }

  // All rates in one matrix product rather than a product per step.
  out.rates.noalias() = sys_.F * out.states;
  if (m > 0) out.rates.noalias() += sys_.G * inputs;
}

Trajectory integrate_exact(const LinearSystem& sys, const Eigen::VectorXd& x0, const std::vector<double>& times,
                           const Eigen::MatrixXd& inputs) {
  return ExactIntegrator(sys).integrate(x0, times, inputs);
}

}  // namespace aeroresp::dynamics

namespace aeroresp::dynamics {

QuadraticHoldDiscretization::QuadraticHoldDiscretization(const LinearSystem& sys, double h) : h_(h) {
  require_consistent(sys);
  if (!(h > 0.0) || !std::isfinite(h)) throw std::invalid_argument("QuadraticHoldDiscretization: step must be positive");
  const Eigen::Index n = sys.F.rows(), m = sys.G.cols();
  // In scaled time tau in [0, 1] with u(tau) = c0 + c1 tau + c2 tau^2, carry w0 = u, w1 = du/dtau
  // and w2 = c2: w0' = w1, w1' = 2 w2, w2' = 0, x' = h (F x + G w0). Then
  //   e^M = [[Phi, E1, E2, E3], ...],  x(1) = Phi x + E1 c0 + E2 c1 + E3 c2,
  // and the parabola through u_a = u(0), u_m = u(1/2), u_b = u(1) has
  //   c0 = u_a, c1 = -3 u_a + 4 u_m - u_b, c2 = 2 u_a - 4 u_m + 2 u_b.
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + 3 * m, n + 3 * m);
  aug.topLeftCorner(n, n) = sys.F * h;
  aug.block(0, n, n, m) = sys.G * h;
  aug.block(n, n + m, m, m).setIdentity();
  aug.block(n + m, n + 2 * m, m, m) = 2.0 * Eigen::MatrixXd::Identity(m, m);
  const Eigen::VectorXd d = balance(aug);
  const Eigen::MatrixXd e = d.asDiagonal() * Eigen::MatrixXd(aug.exp()) * d.cwiseInverse().asDiagonal();
  phi_ = e.topLeftCorner(n, n);
  const Eigen::MatrixXd e1 = e.block(0, n, n, m), e2 = e.block(0, n + m, n, m), e3 = e.block(0, n + 2 * m, n, m);
  gamma_.resize(n, 3 * m);
  gamma_ << e1 - 3.0 * e2 + 2.0 * e3, 4.0 * e2 - 4.0 * e3, -e2 + 2.0 * e3;
}

bool same_step_length(double a, double b, double t_max) { return same_step(a, b, t_max); }

QuadraticHoldCache::QuadraticHoldCache(LinearSystem sys) : sys_(std::move(sys)) { require_consistent(sys_); }

const QuadraticHoldDiscretization& QuadraticHoldCache::at(double h, double t_max) {
  for (const auto& d : steps_) {
    if (same_step(d->step_length(), h, t_max)) return *d;
  }
  steps_.push_back(std::make_unique<QuadraticHoldDiscretization>(sys_, h));
  return *steps_.back();
}

const QuadraticHoldDiscretization& QuadraticHoldCache::exactly(double h) {
  for (const auto& d : steps_) {
    if (d->step_length() == h) return *d;
  }
  steps_.push_back(std::make_unique<QuadraticHoldDiscretization>(sys_, h));
  return *steps_.back();
}

const QuadraticHoldDiscretization& QuadraticHoldSteps::at(double h, double t_max) {
  for (const auto* d : seen_) {
    if (same_step(d->step_length(), h, t_max)) return *d;
  }
  seen_.push_back(&store_->exactly(h));
  return *seen_.back();
}

const Eigen::MatrixXd& QuadraticHoldCache::stacked_powers(double h, double t_max, Eigen::Index block) {
  return stacked_powers_of(at(h, t_max), block);
}

const Eigen::MatrixXd& QuadraticHoldCache::stacked_powers_of(const QuadraticHoldDiscretization& d, Eigen::Index block) {
  for (const auto& [of, p] : powers_) {
    if (of == &d && p.rows() == block * sys_.states()) return p;
  }
  const Eigen::Index n = sys_.states();
  Eigen::MatrixXd p(n * block, n);
  p.topRows(n) = d.phi();
  for (Eigen::Index i = 1; i < block; ++i) p.middleRows(i * n, n).noalias() = d.phi() * p.middleRows((i - 1) * n, n);
  powers_.emplace_back(&d, std::move(p));
  return powers_.back().second;
}

Trajectory integrate_exact_quadratic_hold(const LinearSystem& sys, const Eigen::VectorXd& x0,
                                          const std::vector<double>& times, const Eigen::MatrixXd& inputs,
                                          bool with_rates) {
  require_consistent(sys);
  const Eigen::Index n = sys.F.rows(), m = sys.G.cols();
  const auto count = static_cast<Eigen::Index>(times.size());
  if (x0.size() != n || count < 1 || inputs.rows() != m || inputs.cols() != 2 * count - 1) {
    throw std::invalid_argument("integrate_exact_quadratic_hold: sizes do not match (inputs m x (2 times - 1))");
  }
  for (Eigen::Index k = 1; k < count; ++k) {
    if (!(times[k] > times[k - 1])) throw std::invalid_argument("integrate_exact_quadratic_hold: times must increase");
  }
  Trajectory out;
  out.time_s = times;
  out.states.resize(n, count);
  out.states.col(0) = x0;
  std::vector<QuadraticHoldDiscretization> cache;
  const QuadraticHoldDiscretization* d = nullptr;
  for (Eigen::Index k = 0; k + 1 < count; ++k) {
    const double h = times[k + 1] - times[k];
    const double t_max = std::max(std::abs(times[k]), std::abs(times[k + 1]));
    if (d == nullptr || !same_step(d->step_length(), h, t_max)) {
      d = nullptr;
      for (const auto& c : cache) {
        if (same_step(c.step_length(), h, t_max)) d = &c;
      }
      if (d == nullptr) {
        cache.emplace_back(sys, h);
        d = &cache.back();
      }
    }
    auto next = out.states.col(k + 1);
    next.noalias() = d->phi() * out.states.col(k);
    if (m > 0) {
      const Eigen::Map<const Eigen::VectorXd> u(inputs.data() + 2 * k * m, 3 * m);  // u_k, u_mid, u_{k+1}
      next.noalias() += d->gamma() * u;
    }
  }
  if (with_rates) {
    Eigen::MatrixXd at_times(m, count);
    for (Eigen::Index k = 0; k < count; ++k) at_times.col(k) = inputs.col(2 * k);
    out.rates.noalias() = sys.F * out.states;
    if (m > 0) out.rates.noalias() += sys.G * at_times;
  }
  return out;
}

}  // namespace aeroresp::dynamics
