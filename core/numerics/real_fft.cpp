#include "core/numerics/real_fft.hpp"

#include <fftw3.h>

#include "core/numerics/fft_wisdom.hpp"

#include <mutex>
#include <new>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace aeroresp::response {
namespace {

std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

// Before a length is planned for the first time in the process: the build's record of the
// planner's search for it (core/numerics/fft_wisdom.hpp), so the same plan comes without the
// search. The record may come from another processor (the package and the image are built on
// one machine and run on others), and that is safe: FFTW 3.3.10 refuses the whole text (returns
// 0, its table unchanged) unless the running process registered exactly the same solvers, and
// the SIMD ones are registered only for the instruction sets this processor has; a refused
// length is planned by searching, as without wisdom; a solver that declines the problem makes
// the planner forget the wisdom and plan again; and any plan is an exact algorithm for its
// length (the sources and manual cited in cmake/fft_wisdom_generator.cpp). The return value is
// therefore not needed. Called with the planner's mutex held.
void import_wisdom_once(std::size_t size) {
  static auto* const imported = new std::set<std::size_t>;  // never destroyed, like FFTW's own wisdom
  if (!imported->insert(size).second) return;
  const std::string_view wisdom = embedded_fft_wisdom(size);
  if (!wisdom.empty()) fftw_import_wisdom_from_string(wisdom.data());  // a literal: zero-terminated
}

}  // namespace

RealFft::RealFft(std::size_t size) : size_(size) {
  if (size < 2) throw std::invalid_argument("a real FFT needs at least 2 points");
  sequence_ = static_cast<double*>(fftw_malloc(sizeof(double) * size));
  spectrum_ = static_cast<std::complex<double>*>(fftw_malloc(sizeof(fftw_complex) * bins()));
  if (!sequence_ || !spectrum_) {
    release();
    throw std::bad_alloc();
  }
  auto* spectrum = reinterpret_cast<fftw_complex*>(spectrum_);  // the same layout (FFTW's manual, 4.1.1)
  const int n = static_cast<int>(size);
  {
    const std::lock_guard<std::mutex> lock(planner_mutex());
    import_wisdom_once(size);
    forward_plan_ = fftw_plan_dft_r2c_1d(n, sequence_, spectrum, FFTW_ESTIMATE);
    inverse_plan_ = fftw_plan_dft_c2r_1d(n, spectrum, sequence_, FFTW_ESTIMATE);
  }
  if (!forward_plan_ || !inverse_plan_) {
    release();
    throw std::runtime_error("FFTW made no plan for a real transform of " + std::to_string(size) + " points");
  }
}

RealFft::~RealFft() { release(); }

RealFft::RealFft(RealFft&& other) noexcept
    : size_(std::exchange(other.size_, 0)),
      sequence_(std::exchange(other.sequence_, nullptr)),
      spectrum_(std::exchange(other.spectrum_, nullptr)),
      forward_plan_(std::exchange(other.forward_plan_, nullptr)),
      inverse_plan_(std::exchange(other.inverse_plan_, nullptr)) {}

RealFft& RealFft::operator=(RealFft&& other) noexcept {
  if (this != &other) {
    release();
    size_ = std::exchange(other.size_, 0);
    sequence_ = std::exchange(other.sequence_, nullptr);
    spectrum_ = std::exchange(other.spectrum_, nullptr);
    forward_plan_ = std::exchange(other.forward_plan_, nullptr);
    inverse_plan_ = std::exchange(other.inverse_plan_, nullptr);
  }
  return *this;
}

void RealFft::forward() { fftw_execute(static_cast<fftw_plan>(forward_plan_)); }
void RealFft::inverse() { fftw_execute(static_cast<fftw_plan>(inverse_plan_)); }

void RealFft::release() {
  if (forward_plan_ || inverse_plan_) {
    const std::lock_guard<std::mutex> lock(planner_mutex());
    if (forward_plan_) fftw_destroy_plan(static_cast<fftw_plan>(forward_plan_));
    if (inverse_plan_) fftw_destroy_plan(static_cast<fftw_plan>(inverse_plan_));
  }
  forward_plan_ = inverse_plan_ = nullptr;
  fftw_free(sequence_);
  fftw_free(spectrum_);
  sequence_ = nullptr;
  spectrum_ = nullptr;
}

}  // namespace aeroresp::response
