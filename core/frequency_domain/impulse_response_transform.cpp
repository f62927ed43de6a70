#include "core/frequency_domain/impulse_response_transform.hpp"

#include <Eigen/LU>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/numerics/gauss_legendre.hpp"

namespace aeroresp::response {

using Complex = std::complex<double>;

ImpulseResponseTransform impulsive_response_transform(const dynamics::SecondOrderModel& model,
                                                      const dynamics::LinearSystem& sys,
                                                      const aero::GrowthFunctions& growth, aero::Representation rep,
                                                      const dynamics::GustEntryResponse& impulse,
                                                      const OutputMap& out, std::span<const double> f) {
  if (has_accelerations(out)) {
    auto stacked = impulsive_response_transform(model, sys, growth, rep, impulse, velocity_form(out), f);
    stacked.response = combine_velocity_form(stacked.response, f);
    stacked.tail = combine_velocity_form(stacked.tail, f);
    return stacked;
  }
  const auto& tr = impulse.trajectory;
  const auto steps = static_cast<Eigen::Index>(tr.time_s.size()) - 1;
  if (steps < 1) throw std::invalid_argument("impulsive response transform: the record has no steps");
  const auto m = sys.inputs();
  const auto p = out.state_rows.rows();
  const auto nf = static_cast<Eigen::Index>(f.size());

  // One-sided forcing at both ends of every step inside the forcing (zero after it, and for II,
  // whose impulse is all delta).
  const double end = impulse.forcing_end_s;
  std::vector<double> ends;
  std::vector<Eigen::Index> forced;
  if (rep != aero::Representation::InstantaneousImmersion) {
    for (Eigen::Index k = 0; k < steps && tr.time_s[k] < end; ++k) {
      const double t0 = tr.time_s[k], t1 = std::min(tr.time_s[k + 1], end);
      const double eps = 1e-12 * std::max(1.0, t1);
      ends.push_back(t0 + eps);
      ends.push_back(t1 - eps);
      forced.push_back(k);
    }
  }
  Eigen::MatrixXd u_ends = Eigen::MatrixXd::Zero(m, static_cast<Eigen::Index>(ends.size()));
  if (!ends.empty()) {
    const auto s = growth.series(rep, aero::WindInput::Impulse, ends);
    for (Eigen::Index c = 0; c < u_ends.cols(); ++c) {
      u_ends(0, c) = s.normal_force[c];
      u_ends(1, c) = s.moment[c];
      for (std::size_t q = 0; q < s.modal.size(); ++q) u_ends(2 + static_cast<Eigen::Index>(q), c) = s.modal[q][c];
    }
  }

  // Outputs and their rates at the step ends: y = C x, y' = C (F x + G u).
  const Eigen::MatrixXd y = out.state_rows * tr.states;
  const Eigen::MatrixXd cf = out.state_rows * sys.F, cg = out.state_rows * sys.G;
  const Eigen::MatrixXd free_rate = cf * tr.states;

  const auto& rule = numerics::gauss_legendre(4);
  Eigen::MatrixXcd h = Eigen::MatrixXcd::Zero(p, nf);
  std::vector<double> omega(static_cast<std::size_t>(nf));
  for (Eigen::Index j = 0; j < nf; ++j) omega[j] = 2.0 * std::numbers::pi * f[j];
  std::size_t next_forced = 0;
  for (Eigen::Index k = 0; k < steps; ++k) {
    const double t0 = tr.time_s[k], t1 = tr.time_s[k + 1], hstep = t1 - t0;
    Eigen::VectorXd r0 = free_rate.col(k), r1 = free_rate.col(k + 1);
    if (next_forced < forced.size() && forced[next_forced] == k) {
      r0 += cg * u_ends.col(static_cast<Eigen::Index>(2 * next_forced));
      r1 += cg * u_ends.col(static_cast<Eigen::Index>(2 * next_forced + 1));
      ++next_forced;
    }
    for (std::size_t g = 0; g < rule.nodes.size(); ++g) {
      const double s = 0.5 * (1.0 + rule.nodes[g]), t = t0 + s * hstep;
      const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s), h01 = s * s * (3 - 2 * s),
                   h11 = s * s * (s - 1);
      const Eigen::VectorXd value =
          h00 * y.col(k) + h10 * hstep * r0 + h01 * y.col(k + 1) + h11 * hstep * r1;
      const double w = 0.5 * hstep * rule.weights[g];
      for (Eigen::Index j = 0; j < nf; ++j) h.col(j) += (w * value).cast<Complex>() * std::polar(1.0, -omega[j] * t);
    }
  }

  ImpulseResponseTransform result;
  result.tail = Eigen::MatrixXcd::Zero(p, nf);
  const double tend = tr.time_s.back();
  const Eigen::VectorXcd x_end = tr.states.col(steps).cast<Complex>();
  const Eigen::MatrixXcd fc = sys.F.cast<Complex>(), cc = out.state_rows.cast<Complex>();
  for (Eigen::Index j = 0; j < nf; ++j) {
    Eigen::MatrixXcd a = -fc;
    a.diagonal().array() += Complex(0.0, omega[j]);
    result.tail.col(j) = std::polar(1.0, -omega[j] * tend) * (cc * a.partialPivLu().solve(x_end));
    h.col(j) += result.tail.col(j) + out.wind_feedthrough.cast<Complex>();
  }
  result.response = std::move(h);
  return result;
}

}  // namespace aeroresp::response
