#include "core/response/output_kernel.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "core/dynamics/trajectory_sampling.hpp"

namespace aeroresp::response {
namespace {

void require_rates(const dynamics::Trajectory& tr, const OutputCoordinate& coordinate) {
  if (tr.rates.cols() != tr.states.cols()) {
    throw std::invalid_argument("output kernel: '" + coordinate.name + "' needs the impulsive responses' rates");
  }
}

// The coordinate's slope along the trajectory, d/dt (c_z z + c_v z') = c_z z' + c_v z'', its
// row checked against the model and the rates it needs against the trajectory.
Eigen::RowVectorXd output_slope(const dynamics::Trajectory& tr, const OutputCoordinate& coordinate) {
  const Eigen::Index states = tr.states.rows(), n = states / 2;
  if (coordinate.state_row.size() != states) throw std::invalid_argument("output kernel: the row does not match the model");
  const Eigen::RowVectorXd c_z = coordinate.state_row.head(n), c_v = coordinate.state_row.tail(n);
  const bool velocity_part = !c_v.isZero(0.0);
  if (velocity_part || coordinate.has_acceleration()) require_rates(tr, coordinate);
  Eigen::RowVectorXd slope = c_z * tr.states.bottomRows(n);
  if (velocity_part) slope += c_v * tr.rates.bottomRows(n);
  return slope;
}

}  // namespace

void sample_output_kernel(const dynamics::GustEntryResponse& impulse, const OutputCoordinate& coordinate, double dt,
                          SampledKernel& kernel) {
  const auto& tr = impulse.trajectory;
  const Eigen::Index n = tr.states.rows() / 2;
  const bool acceleration = coordinate.has_acceleration();
  const Eigen::RowVectorXd slope = output_slope(tr, coordinate);
  dynamics::hermite_resample_uniform(tr.time_s, coordinate.state_row * tr.states, slope, dt, kernel.samples);
  kernel.feedthrough = coordinate.wind_feedthrough;
  kernel.rate_samples.clear();
  if (acceleration) {
    kernel.rate_samples.resize(kernel.samples.size());
    const Eigen::RowVectorXd& a = coordinate.acceleration_row;
    dynamics::hermite_resample_uniform(tr.time_s, a * tr.states.bottomRows(n), a * tr.rates.bottomRows(n), dt, kernel.rate_samples);
  }
}

void sample_output_kernels(const dynamics::GustEntryResponse& impulse, const std::vector<OutputCoordinate>& coordinates,
                           double dt, std::vector<SampledKernel>& kernels) {
  const auto& tr = impulse.trajectory;
  const Eigen::Index states = tr.states.rows(), n = states / 2;
  const auto rows = static_cast<Eigen::Index>(coordinates.size());
  if (kernels.size() != coordinates.size()) throw std::invalid_argument("output kernels: one kernel for each coordinate");
  if (kernels.empty()) return;
  const std::size_t count = kernels.front().samples.size();
  // The products column-major (the trajectory's long side is the products' columns), then
  // stored by rows for the sampling.
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::MatrixXd c(rows, states);
  std::vector<Eigen::Index> accelerating;
  bool velocity_part = false;
  for (Eigen::Index i = 0; i < rows; ++i) {
    const OutputCoordinate& coordinate = coordinates[static_cast<std::size_t>(i)];
    if (coordinate.state_row.size() != states) throw std::invalid_argument("output kernel: the row does not match the model");
    if (kernels[static_cast<std::size_t>(i)].samples.size() != count) {
      throw std::invalid_argument("output kernels: the kernels' sizes differ");
    }
    c.row(i) = coordinate.state_row;
    const bool own_velocity = !coordinate.state_row.tail(n).isZero(0.0);
    if (own_velocity || coordinate.has_acceleration()) require_rates(tr, coordinate);
    velocity_part = velocity_part || own_velocity;
    if (coordinate.has_acceleration()) accelerating.push_back(i);
  }
  // h = c x and its slope c_z z' + c_v z'' (output_slope) for every coordinate at once.
  const RowMajor value = c * tr.states;
  RowMajor slope = c.leftCols(n) * tr.states.bottomRows(n);
  if (velocity_part) slope.noalias() += c.rightCols(n) * tr.rates.bottomRows(n);
  Eigen::MatrixXd a(static_cast<Eigen::Index>(accelerating.size()), n);
  for (std::size_t r = 0; r < accelerating.size(); ++r) {
    a.row(static_cast<Eigen::Index>(r)) = coordinates[static_cast<std::size_t>(accelerating[r])].acceleration_row;
  }
  RowMajor rate_value, rate_slope;
  if (!accelerating.empty()) {
    rate_value = a * tr.states.bottomRows(n);
    rate_slope = a * tr.rates.bottomRows(n);
  }
  const dynamics::UniformHermiteSampling grid(tr.time_s, dt, count);
  std::size_t next_acceleration = 0;
  for (Eigen::Index i = 0; i < rows; ++i) {
    SampledKernel& kernel = kernels[static_cast<std::size_t>(i)];
    grid.sample(value.row(i).data(), slope.row(i).data(), kernel.samples.data());
    kernel.feedthrough = coordinates[static_cast<std::size_t>(i)].wind_feedthrough;
    kernel.rate_samples.clear();
    if (next_acceleration < accelerating.size() && accelerating[next_acceleration] == i) {
      const auto r = static_cast<Eigen::Index>(next_acceleration++);
      kernel.rate_samples.resize(count);
      grid.sample(rate_value.row(r).data(), rate_slope.row(r).data(), kernel.rate_samples.data());
    }
  }
}

OutputKernelTable output_kernel_table(const dynamics::GustEntryResponse& impulse, const OutputCoordinate& coordinate) {
  const auto& tr = impulse.trajectory;
  const Eigen::Index n = tr.states.rows() / 2;
  const bool acceleration = coordinate.has_acceleration();
  Eigen::RowVectorXd slope = output_slope(tr, coordinate);
  OutputKernelTable table;
  table.time_s = tr.time_s;
  table.value = coordinate.state_row * tr.states;
  table.slope = std::move(slope);
  table.feedthrough = coordinate.wind_feedthrough;
  if (acceleration) {
    const Eigen::RowVectorXd& a = coordinate.acceleration_row;
    table.rate_value = a * tr.states.bottomRows(n);
    table.rate_slope = a * tr.rates.bottomRows(n);
  }
  return table;
}

void sample_output_kernel(const OutputKernelTable& table, double dt, std::size_t count, SampledKernel& kernel) {
  kernel.samples.resize(count);
  dynamics::hermite_resample_uniform(table.time_s, table.value, table.slope, dt, kernel.samples);
  kernel.feedthrough = table.feedthrough;
  kernel.rate_samples.clear();
  if (table.has_rate()) {
    kernel.rate_samples.resize(count);
    dynamics::hermite_resample_uniform(table.time_s, table.rate_value, table.rate_slope, dt, kernel.rate_samples);
  }
}

OutputHistory output_history(const dynamics::GustEntryResponse& response, const OutputCoordinate& coordinate, double dt,
                             std::size_t count, bool step_input) {
  SampledKernel kernel{std::vector<double>(count), {}, 0.0};
  OutputCoordinate without_acceleration = coordinate;
  without_acceleration.acceleration_row.resize(0);
  sample_output_kernel(response, without_acceleration, dt, kernel);
  OutputHistory out{std::move(kernel.samples), step_input ? 0.0 : coordinate.wind_feedthrough};
  if (step_input) {
    for (double& y : out.samples) y += coordinate.wind_feedthrough;
  }
  if (!coordinate.has_acceleration()) return out;
  const auto& tr = response.trajectory;
  require_rates(tr, coordinate);
  const Eigen::Index n = tr.states.rows() / 2;
  const Eigen::RowVectorXd accel = coordinate.acceleration_row * tr.rates.bottomRows(n);
  const auto& times = tr.time_s;
  std::size_t k = 0;
  for (std::size_t j = 0; j < count; ++j) {
    const double t = static_cast<double>(j) * dt;
    while (k + 2 < times.size() && times[k + 1] < t) ++k;
    const double u = std::clamp((t - times[k]) / (times[k + 1] - times[k]), 0.0, 1.0);
    out.samples[j] += (1 - u) * accel[static_cast<Eigen::Index>(k)] + u * accel[static_cast<Eigen::Index>(k) + 1];
  }
  out.delta += coordinate.acceleration_row.dot(response.initial_state.tail(n));
  return out;
}

std::vector<double> wind_rate(const std::vector<double>& wind, double dt) {
  std::vector<double> rate(wind.size(), 0.0);
  if (wind.size() < 2) return rate;
  rate.front() = (wind[1] - wind[0]) / dt;
  rate.back() = (wind[wind.size() - 1] - wind[wind.size() - 2]) / dt;
  for (std::size_t k = 1; k + 1 < wind.size(); ++k) rate[k] = (wind[k + 1] - wind[k - 1]) / (2.0 * dt);
  return rate;
}

}  // namespace aeroresp::response
