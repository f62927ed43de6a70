#pragma once
// A seeded sample of frozen lateral turbulence against altitude (or distance), with a given
// spatial spectrum: the record the spectral results are checked against in the time domain.
//
//   v(h_j) = sum_k sqrt(Phi(Omega_k) dOmega) (a_k cos(Omega_k h_j) + b_k sin(Omega_k h_j)),
//   Omega_k = k dOmega, dOmega = 2 pi / (count step), k = 1 .. count/2 - 1,
//
// a_k, b_k independent standard normals (splitmix64 + Box-Muller, as the synthetic winds), so
// the record is Gaussian with ensemble variance sum_k Phi dOmega ~ sigma^2 (less the parts below
// the fundamental and above the Nyquist wavenumber). Summed by one inverse FFT; the record is
// periodic over its length.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/wind/turbulence_spectrum.hpp"

namespace aeroresp::wind {

// count even and >= 4, step_m > 0. Throws std::invalid_argument.
std::vector<double> turbulence_record(const TurbulenceSpectrum& spectrum, double step_m, std::size_t count,
                                      std::uint64_t seed);

}  // namespace aeroresp::wind
