#include "core/frequency_domain/impulse_response_transform.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/numerics/gauss_legendre.hpp"

namespace aeroresp::response {

using Complex = std::complex<double>;

namespace {

// The impulsive growth forces one-sided at both ends of every step inside the forcing (zero
// after it, and for II, whose impulse is all delta): two columns of `at_ends` per step of
// `steps`.
struct StepEndForcing {
  std::vector<Eigen::Index> steps;
  Eigen::MatrixXd at_ends;
};

StepEndForcing step_end_forcing(const aero::GrowthFunctions& growth, aero::Representation rep,
                                const dynamics::GustEntryResponse& impulse, Eigen::Index inputs) {
  const auto& tr = impulse.trajectory;
  const auto steps = static_cast<Eigen::Index>(tr.time_s.size()) - 1;
  const double end = impulse.forcing_end_s;
  std::vector<double> ends;
  StepEndForcing out;
  if (rep != aero::Representation::InstantaneousImmersion) {
    for (Eigen::Index k = 0; k < steps && tr.time_s[k] < end; ++k) {
      const double t0 = tr.time_s[k], t1 = std::min(tr.time_s[k + 1], end);
      const double eps = 1e-12 * std::max(1.0, t1);
      ends.push_back(t0 + eps);
      ends.push_back(t1 - eps);
      out.steps.push_back(k);
    }
  }
  out.at_ends = Eigen::MatrixXd::Zero(inputs, static_cast<Eigen::Index>(ends.size()));
  if (!ends.empty()) {
    const auto s = growth.series(rep, aero::WindInput::Impulse, ends);
    for (Eigen::Index c = 0; c < out.at_ends.cols(); ++c) {
      out.at_ends(0, c) = s.normal_force[c];
      out.at_ends(1, c) = s.moment[c];
      for (std::size_t q = 0; q < s.modal.size(); ++q) out.at_ends(2 + static_cast<Eigen::Index>(q), c) = s.modal[q][c];
    }
  }
  return out;
}

// int_0^T y(t) exp(-i omega t) dt over the record: on each step y is the cubic Hermite
// polynomial of y = C x and y' = C (F x + G u) at the step's ends, integrated with 4 Gauss points.
Eigen::MatrixXcd record_transform(const dynamics::LinearSystem& sys, const OutputMap& out,
                                  const dynamics::GustEntryResponse& impulse, const StepEndForcing& forcing,
                                  const std::vector<double>& omega) {
  const auto& tr = impulse.trajectory;
  const auto steps = static_cast<Eigen::Index>(tr.time_s.size()) - 1;
  const auto p = out.state_rows.rows();
  const auto nf = static_cast<Eigen::Index>(omega.size());
  const auto& forced = forcing.steps;
  const Eigen::MatrixXd& u_ends = forcing.at_ends;

  // Outputs and their rates at the step ends: y = C x, y' = C (F x + G u).
  const Eigen::MatrixXd y = out.state_rows * tr.states;
  const Eigen::MatrixXd cf = out.state_rows * sys.F, cg = out.state_rows * sys.G;
  const Eigen::MatrixXd free_rate = cf * tr.states;

  const auto& rule = numerics::gauss_legendre(4);
  Eigen::MatrixXcd h = Eigen::MatrixXcd::Zero(p, nf);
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
  return h;
}

// The free response after the record, exp(-i omega T) C (i omega I - F)^-1 x(T) (the forcing has
// ended before T), returned; added to `h` with the wind feedthrough d.
Eigen::MatrixXcd add_free_tail(const dynamics::LinearSystem& sys, const OutputMap& out,
                               const dynamics::GustEntryResponse& impulse, const std::vector<double>& omega,
                               Eigen::MatrixXcd& h) {
  const auto& tr = impulse.trajectory;
  const auto steps = static_cast<Eigen::Index>(tr.time_s.size()) - 1;
  const auto p = out.state_rows.rows();
  const auto nf = static_cast<Eigen::Index>(omega.size());
  Eigen::MatrixXcd tail = Eigen::MatrixXcd::Zero(p, nf);
  const double tend = tr.time_s.back();
  const Eigen::VectorXcd x_end = tr.states.col(steps).cast<Complex>();
  const Eigen::MatrixXcd fc = sys.F.cast<Complex>(), cc = out.state_rows.cast<Complex>();
  for (Eigen::Index j = 0; j < nf; ++j) {
    Eigen::MatrixXcd a = -fc;
    a.diagonal().array() += Complex(0.0, omega[j]);
    tail.col(j) = std::polar(1.0, -omega[j] * tend) * (cc * a.partialPivLu().solve(x_end));
    h.col(j) += tail.col(j) + out.wind_feedthrough.cast<Complex>();
  }
  return tail;
}

}  // namespace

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
  const auto steps = static_cast<Eigen::Index>(impulse.trajectory.time_s.size()) - 1;
  if (steps < 1) throw std::invalid_argument("impulsive response transform: the record has no steps");
  const StepEndForcing forcing = step_end_forcing(growth, rep, impulse, sys.inputs());
  std::vector<double> omega(f.size());
  for (std::size_t j = 0; j < f.size(); ++j) omega[j] = 2.0 * std::numbers::pi * f[j];
  ImpulseResponseTransform result;
  result.response = record_transform(sys, out, impulse, forcing, omega);
  result.tail = add_free_tail(sys, out, impulse, omega, result.response);
  return result;
}

}  // namespace aeroresp::response
