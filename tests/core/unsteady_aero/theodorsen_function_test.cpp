#include "core/unsteady_aero/theodorsen_function.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace aeroresp::flutter {
namespace {

TEST(TheodorsenFunction, QuasiSteadyLimitIsOne) {
  EXPECT_EQ(theodorsen_function(0.0), std::complex<double>(1.0, 0.0));
  const auto c = theodorsen_function(1e-6);
  EXPECT_NEAR(c.real(), 1.0, 1e-4);
  EXPECT_NEAR(c.imag(), 0.0, 1e-4);
}

TEST(TheodorsenFunction, MatchesTabulatedValues) {
  // F and G as tabulated by Theodorsen (NACA Rep. 496, 1935) and reprinted in Bisplinghoff,
  // Ashley & Halfman, "Aeroelasticity" (1955), Table 5-1, to four decimals.
  struct Row {
    double k, f, g;
  };
  for (const Row r : {Row{0.05, 0.9090, -0.1306}, Row{0.1, 0.8319, -0.1723}, Row{0.2, 0.7276, -0.1886},
                      Row{0.5, 0.5979, -0.1507}, Row{1.0, 0.5394, -0.1003}}) {
    const auto c = theodorsen_function(r.k);
    EXPECT_NEAR(c.real(), r.f, 1.5e-4) << "k = " << r.k;
    EXPECT_NEAR(c.imag(), r.g, 1.5e-4) << "k = " << r.k;
  }
}

TEST(TheodorsenFunction, HighFrequencyLimitIsOneHalfWithGLikeMinusOneOver8k) {
  // For large k, C = 1/2 - i/(8k) + O(1/k^2): the wake's lag vanishes with the wavelength.
  for (double k : {50.0, 200.0}) {
    const auto c = theodorsen_function(k);
    EXPECT_NEAR(c.real(), 0.5, 2.0 / (k * k));
    EXPECT_NEAR(c.imag() * 8.0 * k, -1.0, 0.05);
  }
}

TEST(TheodorsenFunction, FDecreasesMonotonicallyAndGIsNeverPositive) {
  double previous = 1.0;
  for (double k = 0.01; k < 20.0; k *= 1.1) {
    const auto c = theodorsen_function(k);
    EXPECT_LT(c.real(), previous) << k;
    EXPECT_LE(c.imag(), 0.0) << k;
    previous = c.real();
  }
}

TEST(TheodorsenFunction, RejectsNegativeOrNonFiniteK) {
  EXPECT_THROW(theodorsen_function(-0.1), std::invalid_argument);
  EXPECT_THROW(theodorsen_function(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace aeroresp::flutter
