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

}  // namespace aeroresp::dynamics
