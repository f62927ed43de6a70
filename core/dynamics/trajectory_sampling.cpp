#include "core/dynamics/trajectory_sampling.hpp"

#include <algorithm>

namespace aeroresp::dynamics {
namespace {

// The interval of `times` holding t, found by walking on from `k` (the samples ascend), and the
// Hermite cubic's weights there; h00 ... h11 are the basis functions in the interval's unit
// coordinate, h10 and h11 carrying the interval's length (the products formed in this order).
struct HermiteWeights {
  std::size_t interval;
  double h00, h10, h01, h11;
};

HermiteWeights hermite_weights(const std::vector<double>& times, double t, std::size_t& k) {
  while (k + 2 < times.size() && times[k + 1] < t) ++k;
  const double h = times[k + 1] - times[k];
  const double u = std::clamp((t - times[k]) / h, 0.0, 1.0);
  return {k, (1 + 2 * u) * (1 - u) * (1 - u), u * (1 - u) * (1 - u) * h, u * u * (3 - 2 * u), u * u * (u - 1) * h};
}

double hermite_at(const std::vector<double>& times, const Eigen::RowVectorXd& value, const Eigen::RowVectorXd& rate,
                  double t, std::size_t& k) {
  const HermiteWeights w = hermite_weights(times, t, k);
  const auto c0 = static_cast<Eigen::Index>(w.interval), c1 = c0 + 1;
  return w.h00 * value[c0] + w.h10 * rate[c0] + w.h01 * value[c1] + w.h11 * rate[c1];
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
    const HermiteWeights w = hermite_weights(times, static_cast<double>(j) * dt, k);
    interval_[j] = w.interval;
    h00_[j] = w.h00;
    h10_[j] = w.h10;
    h01_[j] = w.h01;
    h11_[j] = w.h11;
  }
}

void UniformHermiteSampling::sample(const double* value, const double* rate, double* out) const {
  for (std::size_t j = 0; j < interval_.size(); ++j) {
    const std::size_t c0 = interval_[j], c1 = c0 + 1;
    out[j] = h00_[j] * value[c0] + h10_[j] * rate[c0] + h01_[j] * value[c1] + h11_[j] * rate[c1];
  }
}

}  // namespace aeroresp::dynamics
