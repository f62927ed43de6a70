#include "core/unsteady_aero/oscillatory_coefficients.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/unsteady_aero/theodorsen_function.hpp"
#include "core/numerics/adaptive_quadrature.hpp"

namespace aeroresp::flutter {
namespace {

using cd = std::complex<double>;
const cd I(0.0, 1.0);

double beta(double mach) { return std::sqrt(mach * mach - 1.0); }

TEST(IncompressibleCoefficients, SeedTransferFormulasReproduceTheodorsenLoadsAboutAnyAxis) {
  // Theodorsen's lift and moment written directly about the axis a (h down, lift up,
  // moment nose up), for harmonic motion with b = U = 1, omega = k:
  //   L = pi (h'' + alpha' - a alpha'') + 2 pi C (h' + alpha + (1/2 - a) alpha'),
  //   M = pi (a h'' - (1/2 - a) alpha' - (1/8 + a^2) alpha'') + 2 pi (a + 1/2) C (h' + alpha + (1/2 - a) alpha'),
  // against seed eqs. 26-32: P = -L = pi k^2 (L_hh h + L_halpha alpha), M = pi k^2 (M_alphah h + M_alphaalpha alpha).
  for (double k : {0.05, 0.3, 1.0, 4.0}) {
    const auto c = oscillatory_coefficients(AerodynamicTheory::Theodorsen, k, 0.0);
    const cd C = theodorsen_function(k);
    const cd iw = I * k, w2 = -k * k;  // d/dt and d2/dt2 of e^{i k t}
    for (double a : {-0.5, -0.2, 0.0, 0.4}) {
      const cd lift_h = std::numbers::pi * w2 + 2.0 * std::numbers::pi * C * iw;
      const cd lift_a = std::numbers::pi * (iw - a * w2) + 2.0 * std::numbers::pi * C * (1.0 + (0.5 - a) * iw);
      const cd mom_h = std::numbers::pi * a * w2 + 2.0 * std::numbers::pi * (a + 0.5) * C * iw;
      const cd mom_a = std::numbers::pi * (-(0.5 - a) * iw - (0.125 + a * a) * w2) + 2.0 * std::numbers::pi * (a + 0.5) * C * (1.0 + (0.5 - a) * iw);
      const double q = std::numbers::pi * k * k;
      EXPECT_LT(std::abs(-lift_h / q - c.lift_due_to_plunge()), 1e-12 * std::abs(c.L_h));
      EXPECT_LT(std::abs(-lift_a / q - c.lift_due_to_pitch(a)), 1e-12 * std::abs(c.L_alpha));
      EXPECT_LT(std::abs(mom_h / q - c.moment_due_to_plunge(a)), 1e-12 * std::abs(c.L_h));
      EXPECT_LT(std::abs(mom_a / q - c.moment_due_to_pitch(a)), 1e-12 * std::abs(c.L_alpha));
    }
  }
}

TEST(IncompressibleCoefficients, QuasiSteadyLiftSlopeIsTwoPi) {
  const auto c = oscillatory_coefficients(AerodynamicTheory::Theodorsen, 1e-5, 0.0);
  EXPECT_NEAR(-std::numbers::pi * 1e-10 * c.L_alpha.real(), 2.0 * std::numbers::pi, 1e-3);
}

TEST(SupersonicCoefficients, QuasiSteadyLiftSlopeIsFourOverBeta) {
  // k -> 0: C_L,alpha = -pi k^2 L_alpha -> 4/sqrt(M^2 - 1) (Ackeret), centre of pressure at
  // midchord: k^2 M_alpha about the quarter chord -> -2/(pi beta).
  for (double mach : {1.2, 1.5, 2.0, 3.0, 6.0}) {
    const double k = 1e-4;
    const auto c = oscillatory_coefficients(AerodynamicTheory::Supersonic, k, mach);
    EXPECT_NEAR(-std::numbers::pi * k * k * c.L_alpha.real(), 4.0 / beta(mach), 1e-5 * 4.0 / beta(mach)) << mach;
    EXPECT_NEAR(k * k * c.M_alpha.real(), -2.0 / (std::numbers::pi * beta(mach)), 1e-5) << mach;
    // A plunge velocity h' is an angle of attack h'/U: k L_h -> -4i/(pi beta).
    EXPECT_NEAR((k * c.L_h).imag(), -4.0 / (std::numbers::pi * beta(mach)), 1e-5) << mach;
  }
}

TEST(SupersonicCoefficients, MatchLowFrequencyExpansionToFirstOrderInK) {
  // First-order expansion of the exact kernel, e^{-i wbar r} J0(wbar r/M) = 1 - i wbar r + O(k^2)
  // (docs/physics/flutter-aerodynamics.md): pitch about the quarter chord gives
  //   k^2 L_alpha = -(4/(pi beta)) [1 + i k ((M^2 - 2)/beta^2 - 1/2)] + O(k^2),
  // the classical (M^2 - 2)/(M^2 - 1) pitch-rate lift of thin-airfoil supersonic theory.
  for (double mach : {1.3, 2.0, 4.0}) {
    const double slope = -(4.0 / (std::numbers::pi * beta(mach))) * ((mach * mach - 2.0) / (beta(mach) * beta(mach)) - 0.5);
    double previous_error = 1e300;
    for (double k : {0.04, 0.02, 0.01}) {
      const auto c = oscillatory_coefficients(AerodynamicTheory::Supersonic, k, mach);
      const double error = std::abs((k * k * c.L_alpha).imag() / k - slope);
      // The remainder is O(k^2) in k^2 L_alpha, so O(k) here: it must halve with k.
      EXPECT_LT(error, previous_error * 0.6) << "M = " << mach << " k = " << k;
      previous_error = error;
    }
    EXPECT_LT(previous_error, 0.02 * std::abs(slope) + 1e-3) << mach;
  }
}

TEST(SupersonicCoefficients, ApproachPistonTheoryAsMachGrows) {
  // Piston theory is the M -> inf limit of the linear theory (Ashley & Zartarian 1956): the
  // relative difference of every coefficient must fall as M rises from 2 to 10.
  for (double k : {0.1, 0.5}) {
    double previous = 1e300;
    for (double mach : {2.0, 3.0, 5.0, 10.0}) {
      const auto exact = oscillatory_coefficients(AerodynamicTheory::Supersonic, k, mach);
      const auto piston = oscillatory_coefficients(AerodynamicTheory::PistonFirstOrder, k, mach);
      const double d = std::max({std::abs(exact.L_h - piston.L_h) / std::abs(exact.L_h),
                                 std::abs(exact.L_alpha - piston.L_alpha) / std::abs(exact.L_alpha),
                                 std::abs(exact.M_h - piston.M_h) / std::abs(exact.M_h),
                                 std::abs(exact.M_alpha - piston.M_alpha) / std::abs(exact.M_alpha)});
      EXPECT_LT(d, previous) << "k = " << k << " M = " << mach;
      previous = d;
    }
    EXPECT_LT(previous, 0.02) << "k = " << k;
  }
}

// The coefficients straight from the definitions, by nested adaptive quadrature in the
// original order (phi(xi) first, then its chord integrals), for upwash w/U = c0 + c1 xi:
// an independent check of the order swap and of the panel sizing of the implementation.
std::pair<cd, cd> supersonic_by_nested_quadrature(cd c0, cd c1, double k, double mach) {
  const double bt = beta(mach), wbar = k * mach * mach / (bt * bt);
  auto kernel = [&](double r) { return std::polar(std::cyl_bessel_j(0.0, wbar * r / mach), -wbar * r); };
  auto part = [](auto&& f, double a, double b, bool imag) {
    return numerics::integrate_adaptive([&](double x) { const cd v = f(x); return imag ? v.imag() : v.real(); }, a, b,
                                        1e-12, 1e-10)
        .value;
  };
  auto integrate = [&](auto&& f, double a, double b) { return cd(part(f, a, b, false), part(f, a, b, true)); };
  auto phi = [&](double xi) {
    return -integrate([&](double r) { return (c0 + c1 * (xi - r)) * kernel(r); }, 0.0, xi) / bt;
  };
  const cd te = phi(2.0);
  const cd i0 = integrate(phi, 0.0, 2.0);
  const cd i1 = integrate([&](double xi) { return phi(xi) * (xi - 0.5); }, 0.0, 2.0);
  const double q = std::numbers::pi * k * k;
  return {-2.0 * (I * k * i0 + te) / q, -2.0 * (I * k * i1 + 1.5 * te - i0) / q};
}

void expect_agreement_with_nested_quadrature(const std::vector<std::pair<double, double>>& cases) {
  for (auto [k, mach] : cases) {
    const auto c = oscillatory_coefficients(AerodynamicTheory::Supersonic, k, mach);
    const auto plunge = supersonic_by_nested_quadrature(-I * k, 0.0, k, mach);
    const auto pitch = supersonic_by_nested_quadrature(-(1.0 - 0.5 * I * k), -I * k, k, mach);
    EXPECT_LT(std::abs(c.L_h - plunge.first), 1e-8 * std::abs(c.L_h)) << k << " " << mach;
    EXPECT_LT(std::abs(c.M_h - plunge.second), 1e-8 * std::abs(c.L_h)) << k << " " << mach;
    EXPECT_LT(std::abs(c.L_alpha - pitch.first), 1e-8 * std::abs(c.L_alpha)) << k << " " << mach;
    EXPECT_LT(std::abs(c.M_alpha - pitch.second), 1e-8 * std::abs(c.L_alpha)) << k << " " << mach;
  }
}

TEST(SupersonicCoefficients, AgreeWithNestedQuadratureOfTheExactSolution) {
  expect_agreement_with_nested_quadrature({{1.0, 2.0}, {0.2, 1.4}});
}

TEST(SupersonicCoefficients, SlowAgreeWithNestedQuadratureNearMachOneAtHighK) {
  // The kernel's fastest oscillation (wbar (1 + 1/M) ~ 29 rad per semichord).
  expect_agreement_with_nested_quadrature({{2.5, 1.1}});
}

TEST(PistonTheory, SteadyLiftSlopeIsFourOverMachWithCentreOfPressureAtMidchord) {
  for (double mach : {2.0, 5.0}) {
    const double k = 1e-4;
    const auto c = oscillatory_coefficients(AerodynamicTheory::PistonFirstOrder, k, mach);
    EXPECT_NEAR(-std::numbers::pi * k * k * c.L_alpha.real(), 4.0 / mach, 1e-9);
    // Moment about the quarter chord = lift x (b/2): M_alpha / L_alpha = 1/2 (steady part).
    EXPECT_NEAR(c.M_alpha.real() / c.L_alpha.real(), 0.5, 1e-9);
  }
}

TEST(PistonTheory, SecondOrderWithoutThicknessIsFirstOrder) {
  AirfoilSection flat;
  flat.thickness_ratio = 0.0;
  const auto first = oscillatory_coefficients(AerodynamicTheory::PistonFirstOrder, 0.3, 3.0);
  const auto second = oscillatory_coefficients(AerodynamicTheory::PistonSecondOrder, 0.3, 3.0, flat);
  EXPECT_LT(std::abs(first.M_alpha - second.M_alpha), 1e-14);
  EXPECT_LT(std::abs(first.L_alpha - second.L_alpha), 1e-14);
}

TEST(PistonTheory, ThicknessMovesTheSteadyCentreOfPressureForward) {
  // With kappa = (gamma + 1) M / 2 the thickness term leaves the lift of a symmetric section
  // unchanged (Int dz_t/dx = 0) and moves the centre of pressure forward of midchord by
  // kappa tau / 2 semichords for a double wedge and 2 kappa tau / 3 for a biconvex section
  // (from J1 = Int (xi - 1/2)(1 + kappa dz_t/dx) dxi).
  const double mach = 3.0, k = 1e-4, tau = 0.06, gamma = 1.4, kappa = 0.5 * (gamma + 1.0) * mach;
  const auto flat = oscillatory_coefficients(AerodynamicTheory::PistonFirstOrder, k, mach);
  for (auto [shape, shift] : {std::pair{ThicknessShape::DoubleWedge, kappa * tau / 2.0},
                              std::pair{ThicknessShape::Biconvex, 2.0 * kappa * tau / 3.0}}) {
    AirfoilSection s;
    s.thickness_ratio = tau;
    s.thickness_shape = shape;
    s.ratio_of_specific_heats = gamma;
    const auto thick = oscillatory_coefficients(AerodynamicTheory::PistonSecondOrder, k, mach, s);
    EXPECT_NEAR(thick.L_alpha.real() / flat.L_alpha.real(), 1.0, 1e-12);
    const double cp_from_quarter_chord = thick.M_alpha.real() / thick.L_alpha.real();  // semichords
    EXPECT_NEAR(0.5 - cp_from_quarter_chord, shift, 1e-12);
  }
}

TEST(OscillatoryCoefficients, RejectInvalidInputs) {
  EXPECT_THROW(oscillatory_coefficients(AerodynamicTheory::Theodorsen, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(oscillatory_coefficients(AerodynamicTheory::Supersonic, 0.2, 0.9), std::invalid_argument);
  EXPECT_THROW(oscillatory_coefficients(AerodynamicTheory::PistonFirstOrder, 0.2, 1.0), std::invalid_argument);
  AirfoilSection bad;
  bad.thickness_ratio = -0.1;
  EXPECT_THROW(oscillatory_coefficients(AerodynamicTheory::PistonSecondOrder, 0.2, 2.0, bad), std::invalid_argument);
}

}  // namespace
}  // namespace aeroresp::flutter
