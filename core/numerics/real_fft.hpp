#pragma once
// A real discrete Fourier transform of one fixed length by FFTW: the forward transform of a real
// sequence to its half spectrum (size / 2 + 1 bins) and the inverse back, unnormalized (the
// inverse of the forward gives size times the sequence). The ensemble's kernel banks run
// thousands of these per band; FFTW's are about three times Eigen's built-in kissfft at the
// banks' lengths (docs/performance.md).
//
// The buffers belong to the transform and the plans are made for them once (FFTW_ESTIMATE, so
// making a plan measures nothing and the same length always gets the same plan on a machine).
// FFTW's planner is not thread-safe; making and destroying plans is serialized here, executing
// them is safe from any thread.

#include <complex>
#include <cstddef>

namespace aeroresp::response {

class RealFft {
 public:
  RealFft() = default;  // no transform: assign one
  explicit RealFft(std::size_t size);
  ~RealFft();
  RealFft(RealFft&& other) noexcept;
  RealFft& operator=(RealFft&& other) noexcept;
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;

  std::size_t size() const { return size_; }
  std::size_t bins() const { return size_ / 2 + 1; }
  // The sequence: the input of forward(), the output of inverse().
  double* sequence() { return sequence_; }
  // The half spectrum: the output of forward(), the input of inverse() (which overwrites it).
  std::complex<double>* spectrum() { return spectrum_; }

  void forward();
  void inverse();

 private:
  void release();

  std::size_t size_ = 0;
  double* sequence_ = nullptr;
  std::complex<double>* spectrum_ = nullptr;
  void* forward_plan_ = nullptr;
  void* inverse_plan_ = nullptr;
};

}  // namespace aeroresp::response
