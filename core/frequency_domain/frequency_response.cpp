#include "core/frequency_domain/frequency_response.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace aeroresp::response {
namespace {

using Complex = std::complex<double>;

void require_shapes(const dynamics::LinearSystem& sys, const OutputMap& out, const Eigen::MatrixXcd& forcing,
                    std::span<const double> f) {
  dynamics::require_consistent(sys);
  if (out.state_rows.cols() != sys.states()) throw std::invalid_argument("frequency response: outputs do not match the states");
  if (forcing.rows() != sys.inputs() || forcing.cols() != static_cast<Eigen::Index>(f.size())) {
    throw std::invalid_argument("frequency response: the forcing needs one column of inputs per frequency");
  }
}

}  // namespace

Eigen::MatrixXcd resolvent_frequency_response(const dynamics::LinearSystem& sys, const OutputMap& out,
                                              const Eigen::MatrixXcd& forcing, std::span<const double> f) {
  require_shapes(sys, out, forcing, f);
  if (has_accelerations(out)) return combine_velocity_form(resolvent_frequency_response(sys, velocity_form(out), forcing, f), f);
  const auto n = sys.states();
  const Eigen::MatrixXcd fc = sys.F.cast<Complex>();
  const Eigen::MatrixXcd gc = sys.G.cast<Complex>();
  const Eigen::MatrixXcd cc = out.state_rows.cast<Complex>();
  Eigen::MatrixXcd h(out.state_rows.rows(), static_cast<Eigen::Index>(f.size()));
  for (Eigen::Index k = 0; k < h.cols(); ++k) {
    Eigen::MatrixXcd a = -fc;
    a.diagonal().array() += Complex(0.0, 2.0 * std::numbers::pi * f[k]);
    const Eigen::VectorXcd x = a.partialPivLu().solve(gc * forcing.col(k));
    h.col(k) = cc * x + out.wind_feedthrough.cast<Complex>();
  }
  (void)n;
  return h;
}

Eigen::MatrixXcd frequency_response(const dynamics::LinearSystem& sys, const OutputMap& out,
                                    const Eigen::MatrixXcd& forcing, std::span<const double> f) {
  require_shapes(sys, out, forcing, f);
  if (has_accelerations(out)) return combine_velocity_form(frequency_response(sys, velocity_form(out), forcing, f), f);
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(sys.F);
  if (eig.info() != Eigen::Success) return resolvent_frequency_response(sys, out, forcing, f);
  const Eigen::MatrixXcd v = eig.eigenvectors();
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(v);
  // cond_1(V) estimated from the LU factors; a defective or nearly defective F goes the LU way.
  const double cond = 1.0 / std::max(lu.rcond(), 1e-300);
  if (!(cond < 1e8)) return resolvent_frequency_response(sys, out, forcing, f);
  const Eigen::VectorXcd lambda = eig.eigenvalues();
  const Eigen::MatrixXcd modal_input = lu.solve(sys.G.cast<Complex>());      // V^-1 G
  const Eigen::MatrixXcd modal_output = out.state_rows.cast<Complex>() * v;  // C V
  const Eigen::VectorXcd d = out.wind_feedthrough.cast<Complex>();
  // All frequencies at once: B = V^-1 G U, scaled by 1/(s - lambda), then H = C V B + d.
  Eigen::MatrixXcd b = modal_input * forcing;
  for (Eigen::Index k = 0; k < b.cols(); ++k) {
    const Complex s(0.0, 2.0 * std::numbers::pi * f[k]);
    b.col(k).array() /= (s - lambda.array());
  }
  Eigen::MatrixXcd h = modal_output * b;
  h.colwise() += d;
  return h;
}

}  // namespace aeroresp::response
