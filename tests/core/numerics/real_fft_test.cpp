// core/response/real_fft: FFTW's real transforms against the definition of the DFT.

#include "core/numerics/real_fft.hpp"

#include "core/numerics/fft_wisdom.hpp"
#include "core/response/duhamel_convolution.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string_view>
#include <utility>
#include <vector>

namespace aeroresp::response {
namespace {

TEST(RealFft, ForwardIsTheDefinitionOfTheDft) {
  const std::size_t n = 90;  // 2 * 3^2 * 5: not a power of two, as the banks' lengths
  RealFft fft(n);
  ASSERT_EQ(fft.bins(), 46u);
  std::vector<double> x(n);
  for (std::size_t j = 0; j < n; ++j) x[j] = std::sin(0.37 * j) + 0.2 * std::cos(1.9 * j * j / n) + (j % 7 == 0);
  std::copy(x.begin(), x.end(), fft.sequence());
  fft.forward();
  for (std::size_t k = 0; k < fft.bins(); ++k) {
    std::complex<double> direct = 0.0;
    for (std::size_t j = 0; j < n; ++j) direct += x[j] * std::polar(1.0, -2.0 * std::numbers::pi * k * j / n);
    EXPECT_NEAR(std::abs(fft.spectrum()[k] - direct), 0.0, 1e-12 * n) << "bin " << k;
  }
}

TEST(RealFft, InverseOfForwardIsSizeTimesTheSequenceAndMovesKeepThePlans) {
  const std::size_t n = 1440;
  RealFft first(n);
  RealFft fft = std::move(first);  // the banks live in vectors
  EXPECT_EQ(first.size(), 0u);
  std::vector<double> x(n);
  for (std::size_t j = 0; j < n; ++j) x[j] = std::exp(-0.01 * j) * std::cos(0.05 * j);
  std::copy(x.begin(), x.end(), fft.sequence());
  fft.forward();
  fft.inverse();
  for (std::size_t j = 0; j < n; ++j) EXPECT_NEAR(fft.sequence()[j] / n, x[j], 1e-14);
  std::fill(fft.spectrum(), fft.spectrum() + fft.bins(), std::complex<double>(0.0));
  fft.spectrum()[3] = 0.5;  // unnormalized: 1/2 at bins 3 and n - 3 (not stored) is a unit cosine
  fft.inverse();
  for (std::size_t j = 0; j < n; j += 37) EXPECT_NEAR(fft.sequence()[j], std::cos(2.0 * std::numbers::pi * 3 * j / n), 1e-12);
}

TEST(RealFft, TooShortIsAnError) { EXPECT_THROW(RealFft(1), std::invalid_argument); }

// The build's planning records (core/numerics/fft_wisdom.hpp) cover every length a kernel bank
// asks for (fast_fft_size) up to 2^20, and only such lengths; a length planned from its record
// still transforms as the DFT's definition says.
TEST(RealFft, EveryBankLengthHasItsPlanningRecord) {
  for (std::size_t n = 1; n <= kEmbeddedFftWisdomMaxSize; n += 1 + n / 97) {
    const std::size_t size = fast_fft_size(n);
    if (size > kEmbeddedFftWisdomMaxSize) continue;
    const std::string_view wisdom = embedded_fft_wisdom(size);
    ASSERT_FALSE(wisdom.empty()) << "no record for " << size << " (fast_fft_size(" << n << "))";
    EXPECT_EQ(wisdom.rfind("(fftw-", 0), 0u) << size;
  }
  EXPECT_TRUE(embedded_fft_wisdom(11520).size() > 0);  // the reference band's
  EXPECT_TRUE(embedded_fft_wisdom(90).empty());        // not 4 * 2^a 3^b 5^c
  EXPECT_TRUE(embedded_fft_wisdom(kEmbeddedFftWisdomMaxSize * 2).empty());
  EXPECT_TRUE(embedded_fft_wisdom(kEmbeddedFftWisdomMaxSize).size() > 0);

  const std::size_t n = 11520;
  RealFft fft(n);
  std::vector<double> x(n);
  for (std::size_t j = 0; j < n; ++j) x[j] = std::sin(0.37 * j) + (j % 11 == 0);
  std::copy(x.begin(), x.end(), fft.sequence());
  fft.forward();
  for (const std::size_t k : {std::size_t{0}, std::size_t{1}, std::size_t{777}, n / 2}) {
    std::complex<double> direct = 0.0;
    for (std::size_t j = 0; j < n; ++j) direct += x[j] * std::polar(1.0, -2.0 * std::numbers::pi * double(k * j % n) / n);
    EXPECT_NEAR(std::abs(fft.spectrum()[k] - direct), 0.0, 1e-10 * n) << "bin " << k;
  }
}

}  // namespace
}  // namespace aeroresp::response
