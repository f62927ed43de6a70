#pragma once
// Frequency responses of a band's outputs to a sinusoidal frozen gust:
//
//     H(f) = C (i 2 pi f I - F)^-1 G U(f) + d
//
// with U(f) the transformed impulsive forcing (forcing_transform.hpp) and y = C x + d v the
// outputs (output_coordinates.hpp). H is the Fourier transform of the output's impulsive
// response; as f -> 0 it tends to the indicial steady state (CR-326 Tables XI, XII) for every
// output that settles (not y0, whose drift has no stiffness: F has a root at 0).
//
// Two evaluations of the resolvent: by the eigen-decomposition F = V diag(lambda) V^-1 (done
// once; then a frequency costs O(n m + p n)), and by an LU solve of (i 2 pi f I - F) at each
// frequency. The first is the fast path; it is used when V is well conditioned (cond < 1e8),
// the second otherwise and as the check.

#include <span>

#include <Eigen/Core>

#include "core/dynamics/linear_system.hpp"
#include "core/response/output_coordinates.hpp"

namespace aeroresp::response {

// p x frequencies. `forcing` is m x frequencies (U(f) at each frequency).
Eigen::MatrixXcd frequency_response(const dynamics::LinearSystem& system, const OutputMap& outputs,
                                    const Eigen::MatrixXcd& forcing, std::span<const double> frequency_hz);

// The same by an LU solve of the resolvent at every frequency.
Eigen::MatrixXcd resolvent_frequency_response(const dynamics::LinearSystem& system, const OutputMap& outputs,
                                              const Eigen::MatrixXcd& forcing, std::span<const double> frequency_hz);

}  // namespace aeroresp::response
