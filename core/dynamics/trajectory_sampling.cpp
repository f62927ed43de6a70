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
  UniformHermiteSampling(times, dt, out.size()).sample(value.data(), rate.data(), out.data());
}

UniformHermiteSampling::UniformHermiteSampling(const std::vector<double>& times, double dt, std::size_t count)
    : interval_(count), h00_(count), h10_(count), h01_(count), h11_(count) {
  std::size_t k = 0;
  for (std::size_t j = 0; j < count; ++j) {
    const double t = static_cast<double>(j) * dt;
    while (k + 2 < times.size() && times[k + 1] < t) ++k;
    const double h = times[k + 1] - times[k];
    const double u = std::clamp((t - times[k]) / h, 0.0, 1.0);
    interval_[j] = k;
    h00_[j] = (1 + 2 * u) * (1 - u) * (1 - u);
    h10_[j] = u * (1 - u) * (1 - u) * h;  // the product hermite_at forms, in its order
    h01_[j] = u * u * (3 - 2 * u);
    h11_[j] = u * u * (u - 1) * h;
  }
}

void UniformHermiteSampling::sample(const double* value, const double* rate, double* out) const {
  for (std::size_t j = 0; j < interval_.size(); ++j) {
    const std::size_t c0 = interval_[j], c1 = c0 + 1;
    out[j] = h00_[j] * value[c0] + h10_[j] * rate[c0] + h01_[j] * value[c1] + h11_[j] * rate[c1];
  }
}

}  // namespace aeroresp::dynamics
