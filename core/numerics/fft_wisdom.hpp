#pragma once
// FFTW wisdom compiled into the programs (written at build time by cmake/fft_wisdom_generator.cpp):
// for each transform length of the kernel banks, the record of the FFTW_ESTIMATE planner's own
// search for that length's real forward and inverse plans. RealFft imports a length's record
// before it plans that length for the first time in a process, so the plan is the one the search
// would find (the same arithmetic) without the search: about 10 ms of CPU for an 11,520-point
// pair, otherwise paid by every process that runs one band.

#include <cstddef>
#include <string_view>

namespace aeroresp::response {

// The longest length with a record (the generator's limit; why there: its header comment).
inline constexpr std::size_t kEmbeddedFftWisdomMaxSize = std::size_t{1} << 16;

// The wisdom text of `size`, or empty when the build made none for it.
std::string_view embedded_fft_wisdom(std::size_t size);

}  // namespace aeroresp::response
