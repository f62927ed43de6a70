#pragma once
// A trajectory row (values and their time derivatives at the integration times, which need not
// be uniform) resampled by cubic Hermite interpolation: the one sampler behind a job's output
// grid and a convolution's kernels. Times outside the trajectory take its end intervals' cubics
// clamped to the ends.

#include <vector>

#include <Eigen/Core>

namespace aeroresp::dynamics {

// The row at the ascending times `at`.
std::vector<double> hermite_resample(const std::vector<double>& times, const Eigen::RowVectorXd& value,
                                     const Eigen::RowVectorXd& rate, const std::vector<double>& at);

// The row at j dt for j < out.size().
void hermite_resample_uniform(const std::vector<double>& times, const Eigen::RowVectorXd& value,
                              const Eigen::RowVectorXd& rate, double dt, std::vector<double>& out);

// The same sampling for many rows on the same times: each sample's interval and Hermite weights
// found once, then applied to every row. Each row's samples are those of
// hermite_resample_uniform, bit for bit.
class UniformHermiteSampling {
 public:
  // Samples at j dt for j < count.
  UniformHermiteSampling(const std::vector<double>& times, double dt, std::size_t count);
  std::size_t count() const { return interval_.size(); }
  // out[j] for j < count() of the row whose values and rates at the times are `value`, `rate`.
  void sample(const double* value, const double* rate, double* out) const;

 private:
  std::vector<std::size_t> interval_;
  std::vector<double> h00_, h10_, h01_, h11_;  // h10_, h11_ times the interval's length
};

}  // namespace aeroresp::dynamics
