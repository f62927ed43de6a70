#pragma once
// Fourier transforms of the impulsive forcing of a band's equations of motion, per unit wind:
//
//     U(f) = w_0 + int_0^settle u_i(s) exp(-i 2 pi f s) ds,   u = [N, M, Q_1..Q_n, alpha_w]
//
// with u_i the impulsive growth functions of the representation (CR-326 (II-38)-(II-40) PWLG,
// (II-57)-(II-61) PP) and w_0 the weights of the deltas at s = 0 (the flow sensor's 1/U for
// every representation, Table VII; for II also the immersion forces (II-69)-(II-71), whose
// impulse is all delta). A sinusoidal frozen gust v = exp(i 2 pi f t) then forces the model with
// u(t) = U(f) exp(i 2 pi f t): penetration and lift growth enter exactly, II is the limit.
//
// The integral runs over [0, settle] (the growth forces have died to `tail_tolerance` of their
// steady values there) in 8-point Gauss-Legendre panels split at the penetration events (where
// the impulsive forces jump), graded towards each lift-growth onset (scale M R/U) and at most
// 1/(2 f_max) wide (8 nodes per half period of the oscillating factor at the highest frequency:
// the 8-point rule is exact to degree 15). For many frequencies the sums are evaluated on a
// uniform auxiliary grid by recurrence of the phase factors and interpolated (8-point Lagrange;
// the transform is smooth in f on the scale 1/settle, the auxiliary step is 1/(32 settle):
// interpolation error < 1e-6 of max |U|, tested against the direct sums).

#include <span>

#include <Eigen/Core>

#include "core/aero/growth_functions.hpp"
#include "core/dynamics/equations_of_motion.hpp"

namespace aeroresp::response {

struct ForcingTransformOptions {
  double tail_tolerance = 1e-7;
  double panels_per_period = 2.0;           // 8-point panels at the highest frequency (a quarter turn per node)
  double auxiliary_points_per_hz_s = 32.0;  // auxiliary step 1/(this * settle)
};

// m x frequencies (m = model.inputs.size()); frequencies >= 0 in Hz, any order.
Eigen::MatrixXcd impulsive_forcing_transform(const dynamics::SecondOrderModel& model,
                                             const aero::GrowthFunctions& growth, aero::Representation representation,
                                             std::span<const double> frequency_hz,
                                             const ForcingTransformOptions& settings = {});

// The same sums evaluated at each frequency directly (no auxiliary grid): the reference the
// interpolation is tested against, and cheaper for a few frequencies.
Eigen::MatrixXcd impulsive_forcing_transform_direct(const dynamics::SecondOrderModel& model,
                                                    const aero::GrowthFunctions& growth,
                                                    aero::Representation representation,
                                                    std::span<const double> frequency_hz,
                                                    const ForcingTransformOptions& settings = {});

}  // namespace aeroresp::response
