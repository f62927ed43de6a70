#pragma once
// Exact discretization of x' = F x + G u with a first-order hold on u: over a step of length h
// with u linear between u_k and u_{k+1},
//   x_{k+1} = Phi x_k + Gamma_a u_k + Gamma_b u_{k+1}
// holds to rounding for any h, so the step is chosen for the output, not for accuracy.

#include <Eigen/Core>
#include <cstddef>
#include <deque>
#include <memory>
#include <utility>
#include <vector>

#include "core/dynamics/linear_system.hpp"

namespace aeroresp::dynamics {

class ExactDiscretization {
 public:
  // h > 0 and finite; F square, G with F.rows() rows. Throws std::invalid_argument otherwise.
  ExactDiscretization(const LinearSystem& sys, double h);

  double step_length() const { return h_; }
  const Eigen::MatrixXd& phi() const { return phi_; }          // e^{F h}
  const Eigen::MatrixXd& gamma_a() const { return gamma_a_; }  // weight of u_k
  const Eigen::MatrixXd& gamma_b() const { return gamma_b_; }  // weight of u_{k+1}
  // [Gamma_a Gamma_b], n x 2m: multiplies the stacked [u_k; u_{k+1}] in one product.
  const Eigen::MatrixXd& gamma() const { return gamma_; }

  Eigen::VectorXd step(const Eigen::VectorXd& x, const Eigen::VectorXd& u0, const Eigen::VectorXd& u1) const;

 private:
  double h_;
  Eigen::MatrixXd phi_, gamma_, gamma_a_, gamma_b_;
};

// Integrates on arbitrary ascending grids, keeping one discretization per distinct step length
// (lengths within 1e-12 relative, or within the rounding of the grid times themselves, share
// one), so a fine-then-coarse grid costs two matrix exponentials, and repeated calls on the
// same system reuse them.
class ExactIntegrator {
 public:
  explicit ExactIntegrator(LinearSystem sys);

  // times strictly ascending (at least one); inputs m x times, u linear between the grid
  // times; x0 the state at times.front() (after any jump from a delta at t = 0).
  Trajectory integrate(const Eigen::VectorXd& x0, const std::vector<double>& times, const Eigen::MatrixXd& inputs);
  // Same, into out, reusing its storage when the sizes match: for many records of one size
  // (fresh multi-megabyte results otherwise cost a page fault per 4 KiB on first touch).
  void integrate(const Eigen::VectorXd& x0, const std::vector<double>& times, const Eigen::MatrixXd& inputs,
                 Trajectory& out);

  // The cached discretization for step h, built on first use.
  const ExactDiscretization& discretization(double h);
  std::size_t discretizations_built() const { return cache_.size(); }
  const LinearSystem& system() const { return sys_; }

 private:
  // t_max: largest |t| at the step's ends, whose rounding the step inherits.
  std::size_t cache_index(double h, double t_max);

  LinearSystem sys_;
  std::vector<ExactDiscretization> cache_;
};

// One-shot form of ExactIntegrator::integrate.
Trajectory integrate_exact(const LinearSystem& sys, const Eigen::VectorXd& x0, const std::vector<double>& times,
                           const Eigen::MatrixXd& inputs);

}  // namespace aeroresp::dynamics

namespace aeroresp::dynamics {

// Exact discretization with a second-order (quadratic) hold: over each step u is the parabola
// through u_k, u(t_k + h/2) and u_{k+1}, so
//   x_{k+1} = Phi x_k + Gamma_a u_k + Gamma_m u_mid + Gamma_b u_{k+1}
// is exact for quadratic inputs and third-order accurate for smooth ones: what the quickly
// growing gust forces of penetration with lift growth need at steps the output can afford.
class QuadraticHoldDiscretization {
 public:
  QuadraticHoldDiscretization(const LinearSystem& sys, double h);
  double step_length() const { return h_; }
  const Eigen::MatrixXd& phi() const { return phi_; }
  const Eigen::MatrixXd& gamma() const { return gamma_; }  // [Gamma_a Gamma_m Gamma_b], n x 3m

 private:
  double h_;
  Eigen::MatrixXd phi_, gamma_;
};

// Whether steps a and b between times of magnitude up to t_max are one step: within 1e-12
// relative or within the rounding of the grid times themselves (what ExactIntegrator shares).
bool same_step_length(double a, double b, double t_max);

// The quadratic-hold discretizations of one system, one per distinct step (the tolerance of
// ExactIntegrator), each built on first use: one matrix exponential per step length, shared by
// every forcing interval and every representation of a band's impulsive responses.
class QuadraticHoldCache {
 public:
  explicit QuadraticHoldCache(LinearSystem sys);
  const LinearSystem& system() const { return sys_; }
  // The discretization for a step h between times whose largest magnitude is t_max (whose
  // rounding the step inherits).
  const QuadraticHoldDiscretization& at(double h, double t_max);
  // [Phi; Phi^2; ...; Phi^block] of that step, (n block) x n: a free response x' = F x advances
  // `block` steps in one product, x_{k+i} = Phi^i x_k, the states' columns k+1..k+block being
  // contiguous. Made once per step and block.
  const Eigen::MatrixXd& stacked_powers(double h, double t_max, Eigen::Index block);
  std::size_t exponentials() const { return steps_.size(); }
  // The discretization of exactly the step h (bit for bit), built on first use, and the
  // stacked powers of a discretization of this cache: what QuadraticHoldSteps shares.
  const QuadraticHoldDiscretization& exactly(double h);
  const Eigen::MatrixXd& stacked_powers_of(const QuadraticHoldDiscretization& d, Eigen::Index block);

 private:
  LinearSystem sys_;
  std::vector<std::unique_ptr<QuadraticHoldDiscretization>> steps_;  // stable addresses
  std::deque<std::pair<const QuadraticHoldDiscretization*, Eigen::MatrixXd>> powers_;  // stable references
};

// One computation's steps over a cache shared with others (the representations of a band):
// steps are matched within the tolerance as a cache of this computation's own would match them
// (the first step it met stands for the later ones within the tolerance), and the stand-in's
// discretization is the shared cache's for exactly that step. So the discretization of every
// step, and hence the result, is bit for bit the one computed alone, whatever was computed
// beside it; steps shared are those exactly equal (a fine step from t = 0, a penetration event
// that two representations land on alike).
class QuadraticHoldSteps {
 public:
  explicit QuadraticHoldSteps(QuadraticHoldCache& store) : store_(&store) {}
  const QuadraticHoldDiscretization& at(double h, double t_max);
  const Eigen::MatrixXd& stacked_powers(double h, double t_max, Eigen::Index block) {
    return store_->stacked_powers_of(at(h, t_max), block);
  }
  std::size_t distinct_steps() const { return seen_.size(); }

 private:
  QuadraticHoldCache* store_;
  std::vector<const QuadraticHoldDiscretization*> seen_;
};

// times strictly ascending; inputs m x (2 times - 1): u(t_0), u(t_0 + h_0/2), u(t_1), ...,
// u(t_end) — the layout of integrate_rk4_sampled. One discretization per distinct step.
// Rates (F x + G u) only when asked: the states already hold the velocities of a second-order model.
Trajectory integrate_exact_quadratic_hold(const LinearSystem& sys, const Eigen::VectorXd& x0,
                                          const std::vector<double>& times, const Eigen::MatrixXd& half_step_inputs,
                                          bool with_rates = false);

}  // namespace aeroresp::dynamics
