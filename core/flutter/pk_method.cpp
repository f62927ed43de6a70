#include "core/flutter/pk_method.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <numbers>

#include "core/flutter/structural_matrices.hpp"

namespace aeroresp::flutter {
namespace {

using Complex = std::complex<double>;

// Two roots closer than this (relative to |p|) are the same root: far above the rounding of a
// converged iterate (k to 1e-6 moves p by about that), far below the spacing of distinct roots.
constexpr double kSameRootTolerance = 1e-4;
// Reduced-frequency samples of the scan that re-finds every p-k solution of a speed after two
// branches collapsed onto one root (rare; see resolve_collapse).
constexpr int kScanPoints = 96;

// N is the number of generalized coordinates at compile time for the common small models (no
// heap traffic in the eigen solver or the n x n algebra, several times faster at n = 4) or
// Eigen::Dynamic.
template <int N>
struct Sizes {
  static constexpr int kState = N == Eigen::Dynamic ? Eigen::Dynamic : 2 * N;
  using Matrix = Eigen::Matrix<double, N, N>;
  using ComplexMatrix = Eigen::Matrix<Complex, N, N>;
  using ComplexVector = Eigen::Matrix<Complex, N, 1>;
  using StateMatrix = Eigen::Matrix<double, kState, kState>;
};

// One root p of the state matrix at a given k, with its displacement eigenvector.
template <int N>
struct Root {
  Complex p;
  typename Sizes<N>::ComplexVector shape;
};

template <int N>
double mac(const typename Sizes<N>::ComplexVector& a, const typename Sizes<N>::ComplexVector& b) {
  const double aa = a.squaredNorm(), bb = b.squaredNorm();
  if (!(aa > 0.0) || !(bb > 0.0)) return 0.0;
  return std::norm(a.dot(b)) / (aa * bb);
}

template <int N>
class PkSystem {
  using S = Sizes<N>;

 public:
  PkSystem(const FlutterModel& model, const FlightCondition& condition, PkStatistics& statistics)
      : model_(model),
        statistics_(statistics),
        condition_(condition),
        n_(model.size()),
        mass_(model.mass),
        mass_inverse_(model.mass.llt().solve(Eigen::MatrixXd::Identity(n_, n_))),
        damping_(structural_damping_matrix(model)),
        stiffness_(model.stiffness),
        state_(S::StateMatrix::Zero(2 * n_, 2 * n_)) {
    state_.topRightCorner(n_, n_).setIdentity();
  }

  int size() const { return n_; }
  PkStatistics& statistics() { return statistics_; }

  // Eigenvalues of the state matrix of [p^2 M + p C + K_eff] q = 0 at (U, k); only the
  // eigenvalues: the Schur vectors and back-substitution of Eigen's eigenvectors cost more than
  // the n x n solves of shape_of(), and most iterates need no shape at all.
  const typename Eigen::EigenSolver<typename S::StateMatrix>::EigenvalueType& roots_at(double speed, double k,
                                                                                     double k_floor) {
    assemble(speed, k, k_floor);
    state_.bottomLeftCorner(n_, n_).noalias() = -mass_inverse_ * k_eff_;
    state_.bottomRightCorner(n_, n_).noalias() = -mass_inverse_ * c_;
    eig_.compute(state_, /*computeEigenvectors=*/false);
    ++statistics_.eigen_solves;
    if (eig_.info() != Eigen::Success) throw std::runtime_error("solve_pk: eigenvalue solution failed");
    return eig_.eigenvalues();
  }

  // The root of [p^2 M + p C + K_eff] q = 0 at (U, k) that Newton's method reaches from p0
  // (Lancaster's form for a matrix polynomial: p <- p - 1 / tr(Lambda(p)^-1 Lambda'(p)), one
  // n x n complex LU per step instead of a 2n x 2n Schur decomposition). Used for the later
  // iterates of one branch and speed, whose k moves by a fraction of the tolerance's order, so
  // p0 is the root's value at a k very near; converges quadratically to the same eigenvalue the
  // full solve gives. Returns false (and the caller takes the full solve) when the steps do not
  // settle within a few iterations or wander more than 1 % of |p0| (or half the distance to the
  // conjugate root), where a neighbouring root might be drawn in.
  bool refine(double speed, double k, double k_floor, Complex& p) {
    // Near the real axis the root's own conjugate is the nearest neighbour (2 Im p0 away).
    return newton(speed, k, k_floor, p, std::min(1e-2 * std::abs(p), 0.5 * p.imag()));
  }

  // Newton's method for det(p^2 M + p C + K_eff) = 0 at (U, k) from p (see refine()); false
  // when a step is not finite, an iterate leaves the disc of radius `reach` about the start, or
  // the steps do not settle within 8 iterations. Settled: a step below 1e-13 |p|, or below
  // 1e-7 |p| after one at least 1000 times larger (quadratic convergence under way: the next
  // step would be ~1e-14 |p|, far below what k to 1e-6 can resolve).
  bool newton(double speed, double k, double k_floor, Complex& p, double reach) {
    assemble(speed, k, k_floor);
    const Complex p0 = p;
    double last_step = std::numeric_limits<double>::infinity();
    for (int it = 0; it < 8; ++it) {
      ++statistics_.newton_steps;
      const Eigen::PartialPivLU<typename S::ComplexMatrix> lu(lambda(p));
      const typename S::ComplexMatrix ratio = lu.solve(derivative(p));
      const Complex trace = ratio.trace();
      if (!(std::abs(trace) > 0.0) || !std::isfinite(trace.real()) || !std::isfinite(trace.imag())) return false;
      const Complex step = 1.0 / trace;
      p -= step;
      if (!(std::abs(p - p0) <= reach)) return false;
      const double size = std::abs(step), scale = std::abs(p);
      if (size <= 1e-13 * scale || (size <= 1e-7 * scale && size <= 1e-3 * last_step)) return true;
      last_step = size;
    }
    return false;
  }

  // The root at (U, k) that best continues `reference`: among the roots with Im p >= 0, the one
  // minimizing |p - p_ref| / |p_ref| plus 1 - MAC with the reference shape (eigenvalue
  // continuity separates roots of similar shape; the MAC term separates roots that cross in
  // frequency). With `with_shape` false the root nearest reference.p is taken and its shape
  // left empty (later iterates of one speed move little; shape_of() supplies it at the end).
  Root<N> root(double speed, double k, double k_floor, const Root<N>& reference, bool with_shape = true) {
    const auto& p_all = roots_at(speed, k, k_floor);
    Root<N> out;
    if (!with_shape) {
      double best = std::numeric_limits<double>::infinity();
      for (int j = 0; j < 2 * n_; ++j) {
        const Complex p = p_all(j);
        if (p.imag() >= 0.0 && std::abs(p - reference.p) < best) best = std::abs(p - reference.p), out.p = p;
      }
      return out;
    }
    const double scale = std::max(std::abs(reference.p), k_floor * speed / model_.reference_semichord_m);
    double best = std::numeric_limits<double>::infinity();
    for (int j = 0; j < 2 * n_; ++j) {
      const Complex p = p_all(j);
      if (p.imag() < 0.0) continue;
      const typename S::ComplexVector shape = shape_of(p);
      const double score = (1.0 - mac<N>(reference.shape, shape)) + std::abs(p - reference.p) / scale;
      if (score < best) best = score, out = {p, shape};
    }
    return out;
  }

  // The displacement eigenvector of root p of the last roots_at() call: one step of inverse
  // iteration, (p^2 M + p C + K_eff) q = r. At an eigenvalue the matrix is singular to
  // rounding, which is what makes the step converge; an exactly singular pivot is nudged.
  typename S::ComplexVector shape_of(Complex p) const {
    const typename S::ComplexVector rhs = S::ComplexVector::LinSpaced(n_, 1.0, 2.0);
    typename S::ComplexVector q = lambda(p).partialPivLu().solve(rhs);
    if (!q.allFinite()) q = lambda(p * (1.0 + 1e-12) + 1e-300).partialPivLu().solve(rhs);
    return q / q.norm();
  }

 private:
  // C and K_eff of [p^2 M + p C + K_eff] q = 0 at (U, k); kept when (U, k) is the last one
  // (a fallback or the shape at the end repeats it: the aerodynamic matrix is the dear part).
  void assemble(double speed, double k, double k_floor) {
    const double b = model_.reference_semichord_m, rho = condition_.density_kg_m3;
    const double kk = std::max(k, k_floor);
    if (speed == assembled_speed_ && kk == assembled_k_) return;
    const double omega = kk * speed / b;
    ++statistics_.aerodynamic_evaluations;
    const Eigen::MatrixXcd aero = model_.aerodynamic_matrix(kk, condition_.mach);
    if (aero.rows() != n_ || aero.cols() != n_) throw std::invalid_argument("solve_pk: aerodynamic matrix has the wrong size");
    c_.noalias() = damping_ / omega - (std::numbers::pi * rho * omega) * aero.imag();
    k_eff_.noalias() = stiffness_ - (std::numbers::pi * rho * omega * omega) * aero.real();
    assembled_speed_ = speed, assembled_k_ = kk;
  }
  typename S::ComplexMatrix lambda(Complex p) const {
    return (p * p) * mass_.template cast<Complex>() + p * c_.template cast<Complex>() + k_eff_.template cast<Complex>();
  }
  typename S::ComplexMatrix derivative(Complex p) const {
    return (2.0 * p) * mass_.template cast<Complex>() + c_.template cast<Complex>();
  }

  const FlutterModel& model_;
  PkStatistics& statistics_;
  FlightCondition condition_;
  int n_;
  typename S::Matrix mass_, mass_inverse_, damping_, stiffness_;
  typename S::Matrix c_, k_eff_;                         // of the last assemble() call,
  double assembled_speed_ = -1.0, assembled_k_ = -1.0;  // at this (U, max(k, k_floor))
  typename S::StateMatrix state_;
  Eigen::EigenSolver<typename S::StateMatrix> eig_;
};

// What a branch carries from one speed to the next.
template <int N>
struct BranchState {
  Root<N> previous;                                  // last converged root
  std::array<std::pair<double, Complex>, 3> history;  // (U, p) of the last three converged points, oldest first
  int history_size = 0;
  double slope = 0.0;  // df/dk of the last speed's secant (0: unknown)

  // p extrapolated linearly in U from the last two converged speeds (the last root with one).
  // Not quadratically: through the turn of a root onto the real axis (divergence) the
  // quadratic overshoots and the branch was seen to take the wrong one of the two real roots.
  Complex predicted(double speed) const {
    if (history_size < 2) return previous.p;
    const auto [u0, p0] = history[history_size - 2];
    const auto [u1, p1] = history[history_size - 1];
    if (u1 == u0) return p1;
    const Complex p = p1 + (p1 - p0) * ((speed - u1) / (u1 - u0));
    return {p.real(), std::max(0.0, p.imag())};
  }
  // The frequency Im p at which the speed's k iteration starts: the linear prediction plus the
  // quadratic term of the last three speeds when that term is below 1e-3 of it. On a smooth
  // branch the linear error (~ U'' dU^2 / 2, a few 1e-6 of omega at the benchmarks' steps) is
  // what makes the first k miss the 1e-6 tolerance and costs a second aerodynamic matrix; the
  // quadratic one is ~dU^3. A larger term means a turn (onto the real axis), where the
  // quadratic overshoots (see predicted()): the linear value is kept.
  double predicted_frequency(double speed) const {
    const double linear = predicted(speed).imag();
    if (history_size < 3) return linear;
    const auto [u0, p0] = history[0];
    const auto [u1, p1] = history[1];
    const auto [u2, p2] = history[2];
    if (u2 == u1 || u1 == u0 || u2 == u0) return linear;
    const double d01 = (p1.imag() - p0.imag()) / (u1 - u0), d12 = (p2.imag() - p1.imag()) / (u2 - u1);
    const double curvature = (d12 - d01) / (u2 - u0);
    const double quadratic_term = curvature * (speed - u2) * (speed - u1);
    if (!(std::abs(quadratic_term) <= 1e-3 * linear)) return linear;
    return std::max(0.0, linear + quadratic_term);
  }
  void push(double speed, const Root<N>& r) {
    previous = r;
    if (history_size == 3) history[0] = history[1], history[1] = history[2];
    history[std::min(history_size, 2)] = {speed, r.p};
    history_size = std::min(history_size + 1, 3);
  }
};

template <int N>
struct Converged {
  Root<N> root;
  double k = 0.0;
  bool converged = false;
  bool tracked = false;  // the first iterate's root came from Newton tracking (no eigen-solve)
};

// Solves f(k) = Im p(k) b/U - k = 0 for one branch at one speed. The first k is the frequency
// extrapolated from the branch's last speeds (predicted_frequency); the first step is Newton's
// with the slope df/dk of the branch's previous speed (it changes slowly with U), or a
// fixed-point step when no slope is known; then secant steps (the fixed point alone can orbit
// for heavily damped roots). Often the first k is already within the tolerance.
// The first root: with `track`, Newton's method on the matrix polynomial from the predicted
// root, allowed to move at most 5 % of |p|, half Im p (the conjugate) and half the distance to
// the nearest root held or predicted by another branch (`neighbours`); the caller checks the
// result and falls back. Otherwise (or when that Newton iteration fails) the full eigen-solve
// with the choice by shape (identity of the branch). Later iterates take the eigenvalue
// nearest the last one, and the converged root's shape comes by inverse iteration.
template <int N>
Converged<N> converge_branch(PkSystem<N>& system, BranchState<N>& branch, double speed, double b,
                             const PkOptions& options, bool track, const std::vector<Complex>& neighbours) {
  const double k_floor = options.minimum_reduced_frequency, tol = options.reduced_frequency_tolerance;
  double k_prev = std::max(branch.predicted_frequency(speed) * b / speed, k_floor);
  Root<N> r;
  bool has_shape = false, tracked = false;
  if (track && branch.history_size >= 1) {
    Complex p = branch.predicted(speed);
    double reach = std::min(0.05 * std::abs(p), 0.5 * p.imag());
    for (const Complex& other : neighbours) reach = std::min(reach, 0.5 * std::abs(other - p));
    if (reach > 0.0 && system.newton(speed, k_prev, k_floor, p, reach) && p.imag() >= 0.0)
      r.p = p, tracked = true;
    else
      ++system.statistics().fallback_not_converged;  // e.g. a root on the real axis (reach 0)
  }
  if (!tracked) r = system.root(speed, k_prev, k_floor, branch.previous), has_shape = true;
  double f_prev = std::max(r.p.imag() * b / speed, k_floor) - k_prev;
  bool converged = std::abs(f_prev) <= tol * k_prev;
  double k = k_prev;
  if (!converged) {
    k = k_prev + f_prev;  // fixed point
    // A slope near zero or positive would make the Newton step wild; such branches take the
    // fixed-point step as before.
    if (branch.slope < -0.05) {
      const double newton = k_prev - f_prev / branch.slope;
      if (newton > 0.0 && std::isfinite(newton)) k = newton;
    }
    k = std::max(k, k_floor);
  }
  double slope = branch.slope;
  // A root turning aperiodic (Im p -> 0, e.g. divergence) has its consistent k at the floor,
  // which the secant steps may never reach: try it directly, after the iteration has failed,
  // or early when every iterate so far had Im p b/U below k (no consistent k above the floor
  // is bracketed; past divergence the steps then wander until the iteration limit, and where
  // they happened to stop depended on rounding).
  const auto try_floor = [&] {
    const Root<N> at_floor = system.root(speed, k_floor, k_floor, branch.previous);
    if (!(at_floor.p.imag() * b / speed <= k_floor * (1.0 + tol))) return false;
    r = at_floor, converged = true, has_shape = true, k = k_floor;
    return true;
  };
  constexpr int kIterationsBeforeFloor = 8;
  bool all_below = f_prev < 0.0;
  for (int it = 1; it < options.max_iterations && !converged; ++it) {
    if (it == kIterationsBeforeFloor && all_below && try_floor()) break;
    Complex p = r.p;
    if (system.refine(speed, k, k_floor, p) && p.imag() >= 0.0) {
      r.p = p;
    } else {
      const Root<N> last = r;
      r = system.root(speed, k, k_floor, last, false);
    }
    has_shape = false;
    const double f = std::max(r.p.imag() * b / speed, k_floor) - k;
    if (f != f_prev && k != k_prev) slope = (f - f_prev) / (k - k_prev);
    converged = std::abs(f) <= tol * k;
    if (converged) break;
    all_below = all_below && f < 0.0;
    double k_next = k + f;  // fixed point
    if (f != f_prev) {
      const double secant = k - f * (k - k_prev) / (f - f_prev);
      if (secant > 0.0 && std::isfinite(secant)) k_next = secant;
    }
    k_prev = k, f_prev = f;
    k = std::max(k_next, k_floor);
  }
  if (!converged) try_floor();
  if (converged && std::isfinite(slope)) branch.slope = slope;
  if (!has_shape) r.shape = system.shape_of(r.p);
  return {r, std::max(k, k_floor), converged, tracked};
}

// Every p-k solution at one speed, found without following any branch: f_i(k) = Im p_i b/U - k
// for the i-th root by descending frequency (the n highest of those with Im p >= 0) is
// continuous in k even where roots veer or cross, so its sign changes on a k grid bracket the
// solutions, which regula falsi (Illinois) then refines to the tolerance.
template <int N>
std::vector<Converged<N>> all_solutions(PkSystem<N>& system, double speed, double b, double k_high,
                                        const PkOptions& options) {
  const int n = system.size();
  const double k_floor = options.minimum_reduced_frequency, tol = options.reduced_frequency_tolerance;
  const auto sorted_f = [&](double k, std::vector<Complex>& out) {
    const auto& p_all = system.roots_at(speed, k, k_floor);
    out.clear();
    for (int j = 0; j < p_all.size(); ++j)
      if (p_all(j).imag() >= 0.0) out.push_back(p_all(j));
    std::sort(out.begin(), out.end(), [](Complex a, Complex c) { return a.imag() > c.imag(); });
    out.resize(static_cast<std::size_t>(n));
  };
  const auto f_of = [&](Complex p, double k) { return std::max(p.imag() * b / speed, k_floor) - k; };

  std::vector<Converged<N>> solutions;
  // p is a root of the last roots_at() call, which shape_of() needs.
  const auto add = [&](Complex p, double k) {
    for (const auto& s : solutions)
      if (std::abs(s.root.p - p) <= kSameRootTolerance * std::abs(p)) return;
    solutions.push_back({{p, system.shape_of(p)}, k, true});
  };

  std::vector<std::vector<Complex>> grid(kScanPoints);
  std::vector<double> ks(kScanPoints);
  for (int g = 0; g < kScanPoints; ++g) {
    ks[g] = k_floor + (k_high - k_floor) * g / (kScanPoints - 1);
    sorted_f(ks[g], grid[g]);
  }
  std::vector<Complex> roots;
  for (int i = 0; i < n; ++i) {
    const std::size_t ii = static_cast<std::size_t>(i);
    if (std::abs(f_of(grid[0][ii], ks[0])) <= tol * ks[0]) {  // aperiodic, at the floor
      sorted_f(ks[0], roots);
      add(roots[ii], ks[0]);
    }
    for (int g = 0; g + 1 < kScanPoints; ++g) {
      double ka = ks[g], kb = ks[g + 1];
      double fa = f_of(grid[g][ii], ka), fb = f_of(grid[g + 1][ii], kb);
      if (!(fa > 0.0 && fb <= 0.0) && !(fa < 0.0 && fb >= 0.0)) continue;
      int side = 0;
      for (int it = 0; it < options.max_iterations; ++it) {
        const double k = fa == fb ? 0.5 * (ka + kb) : kb - fb * (kb - ka) / (fb - fa);
        sorted_f(k, roots);
        const double f = f_of(roots[ii], k);
        if (std::abs(f) <= tol * k) {
          add(roots[ii], k);
          break;
        }
        if ((f > 0.0) == (fa > 0.0)) {
          ka = k, fa = f;
          if (side == -1) fb *= 0.5;
          side = -1;
        } else {
          kb = k, fb = f;
          if (side == 1) fa *= 0.5;
          side = 1;
        }
      }
    }
  }
  return solutions;
}

// After every branch of a speed has converged, two branches holding the same root means one
// mode has been lost (its iteration was drawn onto a neighbour's root, typically where the two
// roots veer as k changes). The branches that hold a root alone keep it; the others are given,
// one-to-one, the remaining solutions of the speed (all_solutions), minimizing the total of
// |p - p_predicted| / |p_predicted| + (1 - MAC with the previous shape). When there are too few
// solutions left, the collapsed branches are left as they are (the flutter job warns).
template <int N>
void resolve_collapse(PkSystem<N>& system, std::vector<BranchState<N>>& branches, std::vector<Converged<N>>& current,
                      double speed, double b, const PkOptions& options) {
  const int n = static_cast<int>(current.size());
  const auto same = [](Complex a, Complex c) { return std::abs(a - c) <= kSameRootTolerance * std::abs(a); };
  std::vector<bool> shared(static_cast<std::size_t>(n), false);
  bool any = false;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (current[i].converged && current[j].converged && same(current[i].root.p, current[j].root.p))
        shared[i] = shared[j] = any = true;
  if (!any) return;
  ++system.statistics().collapse_scans;

  double omega_high = 0.0;
  for (int j = 0; j < n; ++j)
    omega_high = std::max({omega_high, std::abs(branches[j].previous.p), std::abs(branches[j].predicted(speed))});
  const double k_high = std::max(2.0 * omega_high * b / speed, 4.0 * options.minimum_reduced_frequency);
  std::vector<Converged<N>> free = all_solutions(system, speed, b, k_high, options);
  free.erase(std::remove_if(free.begin(), free.end(),
                            [&](const Converged<N>& s) {
                              for (int j = 0; j < n; ++j)
                                if (!shared[j] && current[j].converged && same(current[j].root.p, s.root.p)) return true;
                              return false;
                            }),
             free.end());
  std::vector<int> lost;
  for (int j = 0; j < n; ++j)
    if (shared[j]) lost.push_back(j);
  if (free.size() < lost.size()) return;

  const double floor_omega = options.minimum_reduced_frequency * speed / b;
  const auto cost = [&](int j, const Converged<N>& s) {
    const Complex predicted = branches[j].predicted(speed);
    return std::abs(s.root.p - predicted) / std::max(std::abs(predicted), floor_omega) +
           (1.0 - mac<N>(branches[j].previous.shape, s.root.shape));
  };
  // Exhaustive search for the best injective assignment: a handful of lost branches at most.
  std::vector<int> choice(lost.size(), -1), best_choice;
  std::vector<bool> used(free.size(), false);
  double best = std::numeric_limits<double>::infinity();
  const auto search = [&](const auto& self, std::size_t depth, double total) -> void {
    if (total >= best) return;
    if (depth == lost.size()) {
      best = total, best_choice = choice;
      return;
    }
    for (std::size_t s = 0; s < free.size(); ++s) {
      if (used[s]) continue;
      used[s] = true, choice[depth] = static_cast<int>(s);
      self(self, depth + 1, total + cost(lost[depth], free[s]));
      used[s] = false;
    }
  };
  search(search, 0, 0.0);
  for (std::size_t d = 0; d < lost.size(); ++d) {
    current[lost[d]] = free[static_cast<std::size_t>(best_choice[d])];
    branches[lost[d]].slope = 0.0;  // it came from the other root's iteration
  }
}

// solve_pk's arguments checked (the model's and the condition's own checks first).
void check_pk_arguments(const FlutterModel& model, const FlightCondition& condition, const std::vector<double>& speeds,
                        const PkOptions& options) {
  model.validate();
  condition.validate();
  if (speeds.empty()) throw std::invalid_argument("solve_pk: no speeds");
  for (double u : speeds)
    if (!(u > 0.0) || !std::isfinite(u)) throw std::invalid_argument("solve_pk: speeds must be > 0");
  if (!(options.reduced_frequency_tolerance > 0.0) || options.max_iterations < 1 || !(options.minimum_reduced_frequency > 0.0) ||
      !(options.tracking_minimum_mac >= 0.0 && options.tracking_minimum_mac <= 1.0))
    throw std::invalid_argument("solve_pk: invalid options");
}

// The branches' start: the undamped structural modes, lowest frequency first.
template <int N>
std::vector<BranchState<N>> structural_branches(const FlutterModel& model) {
  const int n = model.size();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> modes(0.5 * (model.stiffness + model.stiffness.transpose()),
                                                                   model.mass);
  if (modes.info() != Eigen::Success) throw std::runtime_error("solve_pk: structural modes failed");
  std::vector<BranchState<N>> branches(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    branches[j].previous.shape = modes.eigenvectors().col(j).cast<Complex>();
    branches[j].previous.p = {0.0, std::sqrt(std::max(modes.eigenvalues()(j), 0.0))};
  }
  return branches;
}

// The solution before the first speed: one branch per mode, with room for a point per speed.
FlutterSolution empty_pk_solution(const FlightCondition& condition, int modes, std::size_t speeds) {
  FlutterSolution solution;
  solution.condition = condition;
  solution.branches.resize(static_cast<std::size_t>(modes));
  for (int j = 0; j < modes; ++j) {
    solution.branches[j].mode = j;
    solution.branches[j].points.reserve(speeds);
  }
  return solution;
}

// The roots the other branches hold at this speed (or are predicted to): the tracked Newton
// iteration of branch j must stay nearer its own prediction than to any of them.
template <int N>
void neighbour_roots(const std::vector<Converged<N>>& current, const std::vector<BranchState<N>>& branches, int j,
                     double speed, std::vector<Complex>& neighbours) {
  const int n = static_cast<int>(branches.size());
  neighbours.clear();
  for (int i = 0; i < n; ++i) {
    if (i < j && current[i].converged) neighbours.push_back(current[i].root.p);
    if (i > j) neighbours.push_back(branches[i].predicted(speed));
  }
}

// The tracked root of branch j stands unless it failed, is another branch's root, or has
// changed shape more than a branch does from one speed to the next: the statistic of the
// reason it does not, or none.
template <int N>
int* tracking_fallback(const std::vector<Converged<N>>& current, const std::vector<BranchState<N>>& branches, int j,
                       const PkOptions& options, PkStatistics& statistics) {
  const auto same = [](Complex a, Complex c) { return std::abs(a - c) <= kSameRootTolerance * std::abs(a); };
  int* fallback = nullptr;
  if (!current[j].converged) {
    fallback = &statistics.fallback_not_converged;
  } else if (mac<N>(branches[j].previous.shape, current[j].root.shape) < options.tracking_minimum_mac) {
    fallback = &statistics.fallback_low_correlation;
  } else {
    for (int i = 0; i < j; ++i)
      if (current[i].converged && same(current[i].root.p, current[j].root.p)) fallback = &statistics.fallback_shared_root;
  }
  return fallback;
}

// Every branch converged at one speed, in order: tracked by Newton's method when the options
// ask for it; a tracked root that does not stand (tracking_fallback) is found again by the
// full eigen-solve path, from the same start (slope restored), as with tracking off.
template <int N>
void converge_speed(PkSystem<N>& system, std::vector<BranchState<N>>& branches, std::vector<Converged<N>>& current,
                    double speed, double b, const PkOptions& options, std::vector<Complex>& neighbours) {
  PkStatistics& statistics = system.statistics();
  const int n = static_cast<int>(branches.size());
  for (int j = 0; j < n; ++j) {
    neighbour_roots(current, branches, j, speed, neighbours);
    const double slope = branches[j].slope;
    ++statistics.solutions;
    current[j] = converge_branch(system, branches[j], speed, b, options, options.newton_tracking, neighbours);
    if (!current[j].tracked) continue;
    int* fallback = tracking_fallback(current, branches, j, options, statistics);
    if (fallback == nullptr) {
      ++statistics.tracked;
      continue;
    }
    ++*fallback;
    branches[j].slope = slope;
    current[j] = converge_branch(system, branches[j], speed, b, options, false, neighbours);
  }
}

// One point of a branch from its root p at `speed`.
FlutterPoint pk_point(double speed, Complex p, const Eigen::VectorXcd& shape, bool converged, double b, double w_ref,
                      double k_floor) {
  FlutterPoint pt;
  pt.speed_mps = speed;
  pt.frequency_rad_s = p.imag();
  pt.reduced_frequency = p.imag() * b / speed;
  // g = 2 gamma = 2 Re p / Im p; an aperiodic root is measured against the floor frequency.
  pt.damping_g = 2.0 * p.real() / std::max(p.imag(), k_floor * speed / b);
  pt.speed_ratio = speed / (b * w_ref);
  pt.frequency_ratio = pt.frequency_rad_s / w_ref;
  pt.mode_shape = normalized_mode_shape(shape);
  pt.converged = converged;
  return pt;
}

template <int N>
FlutterSolution solve_pk_sized(const FlutterModel& model, const FlightCondition& condition,
                               const std::vector<double>& speeds, const PkOptions& options, PkStatistics& statistics) {
  check_pk_arguments(model, condition, speeds, options);
  const int n = model.size();
  const double b = model.reference_semichord_m, w_ref = model.reference_frequency_rad_s;
  std::vector<BranchState<N>> branches = structural_branches<N>(model);
  FlutterSolution solution = empty_pk_solution(condition, n, speeds.size());
  PkSystem<N> system(model, condition, statistics);
  const double k_floor = options.minimum_reduced_frequency;
  std::vector<Converged<N>> current(static_cast<std::size_t>(n));
  std::vector<Complex> neighbours;
  for (double speed : speeds) {
    converge_speed(system, branches, current, speed, b, options, neighbours);
    resolve_collapse(system, branches, current, speed, b, options);
    for (int j = 0; j < n; ++j) {
      const Root<N>& r = current[j].root;
      solution.branches[j].points.push_back(
          pk_point(speed, r.p, Eigen::VectorXcd(r.shape), current[j].converged, b, w_ref, k_floor));
      if (current[j].converged) branches[j].push(speed, r);
    }
  }
  solution.crossings = find_crossings(solution.branches);
  return solution;
}

}  // namespace

FlutterSolution solve_pk(const FlutterModel& model, const FlightCondition& condition, const std::vector<double>& speeds,
                         const PkOptions& options, PkStatistics& statistics) {
  model.validate();
  statistics = {};
  switch (model.size()) {
    case 2:
      return solve_pk_sized<2>(model, condition, speeds, options, statistics);
    case 3:
      return solve_pk_sized<3>(model, condition, speeds, options, statistics);
    case 4:
      return solve_pk_sized<4>(model, condition, speeds, options, statistics);
    default:
      return solve_pk_sized<Eigen::Dynamic>(model, condition, speeds, options, statistics);
  }
}

FlutterSolution solve_pk(const FlutterModel& model, const FlightCondition& condition, const std::vector<double>& speeds,
                         const PkOptions& options) {
  PkStatistics statistics;
  return solve_pk(model, condition, speeds, options, statistics);
}

}  // namespace aeroresp::flutter
