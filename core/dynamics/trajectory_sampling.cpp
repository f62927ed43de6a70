#include "core/dynamics/trajectory_sampling.hpp"

#include <algorithm>

namespace aeroresp::dynamics {
namespace {

// The interval of `times` holding t, found by walking on from `k` (the samples ascend), and the
// Hermite cubic there; h00 ... h11 are the basis functions in the interval's unit coordinate.
double hermite_at(const std::vector<double>& times, const Eigen::RowVectorXd& value, const Eigen::RowVectorXd& rate,
                  double t, std::size_t& k) {
  while (k + 2 < times.size() && times[k + 1] < t) ++k;
  const double h = times[k + 1] - times[k];
  const double u = std::clamp((t - times[k]) / h, 0.0, 1.0);
  const auto c0 = static_cast<Eigen::Index>(k), c1 = c0 + 1;
  const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u);
  const double h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
  return h00 * value[c0] + h10 * h * rate[c0] + h01 * value[c1] + h11 * h * rate[c1];
}

}  // namespace

std::vector<double> hermite_resample(const std::vector<double>& times, const Eigen::RowVectorXd& value,
                                     const Eigen::RowVectorXd& rate, const std::vector<double>& at) {
  std::vector<double> out;
  out.reserve(at.size());
  std::size_t k = 0;
  for (const double t : at) out.push_back(hermite_at(times, value, rate, t, k));
  return out;
}

void hermite_resample_uniform(const std::vector<double>& times, const Eigen::RowVectorXd& value,
                              const Eigen::RowVectorXd& rate, double dt, std::vector<double>& out) {
  std::size_t k = 0;
  for (std::size_t j = 0; j < out.size(); ++j) out[j] = hermite_at(times, value, rate, static_cast<double>(j) * dt, k);
}

}  // namespace aeroresp::dynamics
