#pragma once
// Response of the full coupled model of a band (rigid body, bending, slosh, control) to a
// finite sinusoidal gust: the impulsive responses R_i of each coordinate (CR-326 §III.D, what
// response::band_impulse_responses computes) convolved with W(t) = dW sin(omega_g t) for
// 0 <= t <= T_g = nu L_g/U, zero after. The 1970 single-mode analysis could not do this.
//
// For a sinusoid the Duhamel integral collapses to a running one:
//   R(t) = dW Im( e^{i omega_g t} [C(t) - C(t - T_g)] ),   C(t) = int_0^t R_i(u) e^{-i omega_g u} du,
// (C(t - T_g) = 0 while t < T_g), so each wavelength costs one pass over the kernel. C is
// accumulated by Filon's rule (R_i linear on each step, the exponential integrated exactly),
// accurate for any omega_g h. The step divides T_g so that t - T_g falls on the grid.

#include <Eigen/Core>
#include <vector>

#include "core/dynamics/linear_system.hpp"
#include "core/gust/sinusoidal_gust.hpp"
#include "core/response/output_kernel.hpp"

namespace aeroresp::gust {

struct CoupledSweepOptions {
  double tail_s = 5.0;        // record continues this long after the gust ends
  double max_step_s = 0.004;  // at most this, and at most a 40th of the gust period
};

// The record one wavelength needs from the impulsive responses: T_g + tail.
double coupled_record_s(const SinusoidalGust& gust, const CoupledSweepOptions& settings);

// max_t |R_c(t)| over the record for each coordinate index c of the impulsive response
// `impulse` (states [z; z'], z of size `coordinates`). Throws std::invalid_argument when the
// trajectory is shorter than the record or an index is out of range.
std::vector<Extremum> coupled_sinusoid_maxima(const dynamics::Trajectory& impulse, Eigen::Index coordinates,
                                              const std::vector<Eigen::Index>& indices, const SinusoidalGust& gust,
                                              const CoupledSweepOptions& settings);

// The same for output coordinates (load indicators included, response/output_coordinates.hpp)
// of the impulsive response `impulse` (which carries its rates).
std::vector<Extremum> coupled_sinusoid_maxima(const dynamics::GustEntryResponse& impulse,
                                              const std::vector<response::OutputCoordinate>& outputs,
                                              const SinusoidalGust& gust, const CoupledSweepOptions& settings);

// The same from the coordinates' kernels tabulated once (response::output_kernel_table of each
// output), which every wavelength samples at its own step: the sweep's prepared kernels, so that
// a wavelength costs its sampling and running sums and no projection of the trajectory. Gives the
// same numbers as the overload above. Throws std::invalid_argument when a table is shorter than
// the record.
std::vector<Extremum> coupled_sinusoid_maxima(const std::vector<response::OutputKernelTable>& kernels,
                                              const SinusoidalGust& gust, const CoupledSweepOptions& settings);

// R_c on the record's grid (t = 0, h, 2h, ...) with its step, for tests and histories.
struct CoupledHistory {
  double step_s = 0.0;
  std::vector<double> response;
};
CoupledHistory coupled_sinusoid_response(const dynamics::Trajectory& impulse, Eigen::Index coordinates,
                                         Eigen::Index index, const SinusoidalGust& gust,
                                         const CoupledSweepOptions& settings);

}  // namespace aeroresp::gust
