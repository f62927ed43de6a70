#pragma once
// The Fourier transform of a time-domain impulsive response: the first of the two checks of
// frequency_response, independent of the transformed forcing.
//
//     H(f) = d + int_0^T y(t) exp(-i 2 pi f t) dt + exp(-i 2 pi f T) C (i 2 pi f I - F)^-1 x(T)
//
// y = C x from the integrated trajectory (dynamics::gust_entry_response, impulse input, x(0+)
// holding the deltas), interpolated on each step by cubic Hermite polynomials of x and
// x' = F x + G u (u the impulsive growth forces, one-sided at the step ends so the jumps at the
// penetration events are kept), and integrated with 4 Gauss points per step. The last term is
// the free response after the record (the forcing has ended before T), in closed form; the
// record should be long enough that it is small (it is reported).

#include <span>

#include <Eigen/Core>

#include "core/aero/growth_functions.hpp"
#include "core/dynamics/equations_of_motion.hpp"
#include "core/dynamics/gust_entry_response.hpp"
#include "core/response/output_coordinates.hpp"

namespace aeroresp::response {

struct ImpulseResponseTransform {
  Eigen::MatrixXcd response;  // p x frequencies
  Eigen::MatrixXcd tail;      // the closed-form part after the record, included in `response`
};

ImpulseResponseTransform impulsive_response_transform(const dynamics::SecondOrderModel& model,
                                                      const dynamics::LinearSystem& system,
                                                      const aero::GrowthFunctions& growth,
                                                      aero::Representation representation,
                                                      const dynamics::GustEntryResponse& impulse,
                                                      const OutputMap& outputs, std::span<const double> frequency_hz);

}  // namespace aeroresp::response
