#pragma once
// The impulsive response of one output coordinate y = c x + a z'' + d v (output_coordinates.hpp)
// on the uniform grid of a convolution, from a band's impulsive responses.
//
// An impulsive wind makes x jump to x(0+) = G w (gust_entry_response.hpp): displacements start
// from rest, velocities do not, and the forces of a penetrating gust jump at every penetration
// event, so an acceleration's impulsive response a z'' holds a delta (a z'(0+)) and jumps that
// Simpson's rule on a 4 ms grid cannot resolve. A convolution therefore takes an acceleration
// row by parts, as its velocity h_v = a z' against the wind's rate (exact for any kernel):
//   int_0^t h_v'(tau) v(t - tau) d tau + h_v(0+) v(t) = h_v(t) v(0) + int_0^t h_v(tau) v'(t - tau) d tau.
// h_v is continuous with kinks at the events, like the model's velocities. So
//   y(t) = int h(tau) v(t - tau) d tau + d v(t) + h_v(t) v(0) + int h_v(tau) v'(t - tau) d tau,
//   h = c x (t > 0, its right limit at 0), h_v = a z'.

#include <vector>

#include "core/dynamics/gust_entry_response.hpp"
#include "core/response/output_coordinates.hpp"

namespace aeroresp::response {

struct SampledKernel {
  std::vector<double> samples;       // h(k dt), k = 0 .. samples.size() - 1
  std::vector<double> rate_samples;  // h_v(k dt), as many; empty without an acceleration
  double feedthrough = 0.0;          // d: the weight of v(t) itself
};

// Both kernels sampled at k dt for k < samples.size() (size `samples` first) by cubic Hermite
// from the trajectory's values and rates. Throws std::invalid_argument when the row needs the
// trajectory's rates and it has none, or the sizes differ.
void sample_output_kernel(const dynamics::GustEntryResponse& impulse, const OutputCoordinate& coordinate, double dt,
                          SampledKernel& kernel);

// The kernels of several coordinates of one impulsive response (kernels[c] of coordinates[c],
// each kernel's samples sized first, all alike): the coordinates' rows projected together, one
// matrix product per kind of row, and every row sampled on one Hermite grid. A row's samples
// can differ from sample_output_kernel's in the last bits (the products order their sums
// otherwise). Throws as sample_output_kernel does.
void sample_output_kernels(const dynamics::GustEntryResponse& impulse, const std::vector<OutputCoordinate>& coordinates,
                           double dt, std::vector<SampledKernel>& kernels);

// The same kernels tabulated once at the trajectory's times: the values and slopes that
// sample_output_kernel interpolates, without the trajectory. A job that samples one coordinate's
// kernel at many steps (the coupled gust sweep: one step per wavelength) projects the band's
// impulsive responses onto the coordinate once; sampling the table gives the same numbers, bit
// for bit, as sampling the trajectory.
struct OutputKernelTable {
  std::vector<double> time_s;
  Eigen::RowVectorXd value, slope;            // of h
  Eigen::RowVectorXd rate_value, rate_slope;  // of h_v; empty without an acceleration
  double feedthrough = 0.0;
  bool has_rate() const { return rate_value.size() != 0; }
};
// Throws as sample_output_kernel does.
OutputKernelTable output_kernel_table(const dynamics::GustEntryResponse& impulse, const OutputCoordinate& coordinate);
// `kernel.samples` (and `rate_samples`, with an acceleration) resized to `count` and filled.
void sample_output_kernel(const OutputKernelTable& table, double dt, std::size_t count, SampledKernel& kernel);

// The indicial or impulsive response itself for t > 0 at k dt (the impulse_response job's
// history): c x + a z'' (z'' linear between the integration times, whose forces jump at the
// events) plus, for a step wind, d. `delta`: an impulse's weight at t = 0, d + a z'(0+).
struct OutputHistory {
  std::vector<double> samples;
  double delta = 0.0;
};
OutputHistory output_history(const dynamics::GustEntryResponse& response, const OutputCoordinate& coordinate, double dt,
                             std::size_t count, bool step_input);

// The weight of v(t_k) that the Simpson sum of `samples` misses for a kernel that does not
// vanish at 0 (its tau = t end carries 1/3, the pattern 2/3), plus the feedthrough.
inline double instantaneous_weight(const SampledKernel& kernel, double dt) {
  return kernel.feedthrough - kernel.samples.front() * dt / 3.0;
}

// The wind's rate on the same grid for the rate kernels: central differences, which at a
// tabulation kink on the grid give the mean of the two one-sided slopes (what Simpson's shared
// end node needs); one-sided at the record's ends.
std::vector<double> wind_rate(const std::vector<double>& wind, double dt);

}  // namespace aeroresp::response
