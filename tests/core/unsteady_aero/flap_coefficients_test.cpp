// The plunge-pitch-flap loads (Theodorsen's third degree of freedom, NACA Rep. 496) for the
// three theories, checked against limits and identities that do not use the code's own
// formulas: a flap hinged at the leading edge is a pitch about it; a flap of zero chord has
// no loads; the incompressible apparent mass is symmetric positive definite; the steady
// incompressible flap loads are Glauert's thin-airfoil values; in supersonic flow a flap
// carries the loads of an airfoil of its own chord (no upstream influence); piston theory is
// the high-Mach limit of the supersonic kernel.
#include "core/unsteady_aero/flap_coefficients.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/unsteady_aero/oscillatory_coefficients.hpp"
#include "core/numerics/gauss_legendre.hpp"

namespace aeroresp::flutter {
namespace {

using cd = std::complex<double>;

struct TheoryCase {
  AerodynamicTheory theory;
  double mach;
};
const std::vector<TheoryCase> kTheories = {{AerodynamicTheory::Theodorsen, 0.0},
                                           {AerodynamicTheory::Supersonic, 2.0},
                                           {AerodynamicTheory::Supersonic, 1.25},
                                           {AerodynamicTheory::PistonFirstOrder, 3.0},
                                           {AerodynamicTheory::PistonSecondOrder, 3.0}};

AirfoilSection thick_section() {
  AirfoilSection s;
  s.thickness_ratio = 0.06;
  return s;
}

Eigen::Matrix2cd plunge_pitch_block(const TheoryCase& t, double k, double a) {
  const OscillatoryCoefficients c = oscillatory_coefficients(t.theory, k, t.mach, thick_section());
  Eigen::Matrix2cd m;
  m << c.lift_due_to_plunge(), c.lift_due_to_pitch(a), c.moment_due_to_plunge(a), c.moment_due_to_pitch(a);
  return m;
}

TEST(FlapCoefficients, PlungePitchBlockIsTheSeedsTwoByTwoForEveryTheory) {
  for (const TheoryCase& t : kTheories) {
    for (double a : {-0.5, 0.0, 0.4}) {
      for (double k : {0.05, 0.4, 1.5}) {
        const Eigen::Matrix3cd m = plunge_pitch_flap_coefficients(t.theory, k, t.mach, a, 0.5, thick_section());
        const Eigen::Matrix2cd ref = plunge_pitch_block(t, k, a);
        EXPECT_LT((m.topLeftCorner<2, 2>() - ref).norm(), 1e-10 * ref.norm())
            << static_cast<int>(t.theory) << " M " << t.mach << " a " << a << " k " << k;
      }
    }
  }
}

TEST(FlapCoefficients, FlapHingedAtTheLeadingEdgeIsAPitchAboutIt) {
  // beta about c = -1 moves the chord as alpha' = beta about a = -1, i.e. h/b = (1 + a) beta
  // and alpha = beta about a: the beta column is A t, the beta row t^T A (moments about the
  // leading edge), the hinge moment t^T A t, with t = (1 + a, 1) and A the 2 x 2 block.
  const double c = -1.0 + 1e-12;
  for (const TheoryCase& t : kTheories) {
    for (double a : {-0.4, 0.0, 0.3}) {
      for (double k : {0.1, 0.7}) {
        const Eigen::Matrix3cd m = plunge_pitch_flap_coefficients(t.theory, k, t.mach, a, c, thick_section());
        const Eigen::Matrix2cd block = m.topLeftCorner<2, 2>();
        const Eigen::Vector2cd tv(1.0 + a, 1.0);
        const double scale = block.norm();
        EXPECT_LT((m.block<2, 1>(0, 2) - block * tv).norm(), 1e-8 * scale) << static_cast<int>(t.theory) << " a " << a;
        EXPECT_LT((m.block<1, 2>(2, 0) - tv.transpose() * block).norm(), 1e-8 * scale)
            << static_cast<int>(t.theory) << " a " << a;
        EXPECT_LT(std::abs(m(2, 2) - (tv.transpose() * block * tv)(0, 0)), 1e-8 * scale)
            << static_cast<int>(t.theory) << " a " << a;
      }
    }
  }
}

TEST(FlapCoefficients, AFlapOfVanishingChordCarriesNoLoad) {
  for (const TheoryCase& t : kTheories) {
    const Eigen::Matrix3cd m = plunge_pitch_flap_coefficients(t.theory, 0.3, t.mach, -0.2, 1.0 - 1e-10, thick_section());
    const double scale = m.topLeftCorner<2, 2>().norm();
    EXPECT_LT(m.col(2).norm(), 1e-4 * scale) << static_cast<int>(t.theory);
    EXPECT_LT(m.row(2).norm(), 1e-4 * scale) << static_cast<int>(t.theory);
  }
}

TEST(TheodorsenFlap, ApparentMassIsSymmetricPositiveDefinite) {
  // As k -> inf the circulatory (C/k, C/k^2) and damping (1/k) terms vanish and a tends to
  // the fluid's apparent mass per pi rho b^2 (b^3, b^4): the kinetic energy of the fluid is a
  // positive quadratic form of (h, alpha, beta).
  for (double a : {-0.6, -0.2, 0.3}) {
    for (double c : {-0.3, 0.4, 0.8}) {
      const Eigen::Matrix3d m = plunge_pitch_flap_coefficients(AerodynamicTheory::Theodorsen, 1e7, 0.0, a, c).real();
      EXPECT_LT((m - m.transpose()).norm(), 1e-6 * m.norm()) << a << " " << c;
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (m + m.transpose()));
      EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << a << " " << c;
    }
  }
}

// Glauert's thin-airfoil solution for a flap deflected by beta (trailing edge down), hinge at
// theta_h = arccos(-c) in x = b (1 - cos theta): A0 = beta (1 - theta_h/pi),
// A_n = 2 beta sin(n theta_h)/(n pi), whose series sums in closed form,
//   Dcp(theta) = 4 beta [A0 (1 + cos theta)/sin theta + (1/pi) ln|sin((theta + theta_h)/2) / sin((theta - theta_h)/2)|].
// Integrated on panels graded geometrically towards the logarithmic point theta_h.
struct GlauertFlapLoads {
  double lift;         // L / (rho U^2 b) per unit beta (= C_L)
  double moment;       // nose-up moment about x = (1 + a) b per (rho U^2 b^2)
  double hinge_moment; // in the beta sense about the hinge per (rho U^2 b^2)
};

GlauertFlapLoads glauert_flap_loads(double a, double c) {
  const double th = std::acos(-c), a0 = 1.0 - th / std::numbers::pi;
  auto dcp = [&](double t) {
    return 4.0 * (a0 * (1.0 + std::cos(t)) / std::sin(t) +
                  std::log(std::abs(std::sin(0.5 * (t + th)) / std::sin(0.5 * (t - th)))) / std::numbers::pi);
  };
  // Integral of f over [lo, hi], panels halving towards the singular end (lo or hi); the
  // part left out, 2^-50 of the interval next to a logarithm, is negligible.
  auto graded = [](auto&& f, double lo, double hi, bool singular_at_lo) {
    double sum = 0.0;
    const double len = hi - lo;
    for (int p = 0; p < 50; ++p) {
      const double far = std::ldexp(len, -p), near = std::ldexp(len, -p - 1);
      sum += singular_at_lo ? numerics::integrate_gauss_legendre(f, lo + near, lo + far, 12)
                            : numerics::integrate_gauss_legendre(f, hi - far, hi - near, 12);
    }
    return sum;
  };
  const double xa = 1.0 + a, xh = 1.0 + c;
  auto both_sides = [&](auto&& f) { return graded(f, 0.0, th, false) + graded(f, th, std::numbers::pi, true); };
  GlauertFlapLoads loads{};
  // dx = b sin theta dtheta; forces per q = rho U^2 / 2.
  loads.lift = 0.5 * both_sides([&](double t) { return dcp(t) * std::sin(t); });
  loads.moment = -0.5 * both_sides([&](double t) { return dcp(t) * ((1.0 - std::cos(t)) - xa) * std::sin(t); });
  loads.hinge_moment =
      -0.5 * graded([&](double t) { return dcp(t) * ((1.0 - std::cos(t)) - xh) * std::sin(t); }, th, std::numbers::pi, true);
  return loads;
}

TEST(TheodorsenFlap, SteadyLoadsAreGlauertsThinAirfoilValues) {
  // k^2 a -> the steady loads per pi rho b U^2 (b^2): lift = -pi k^2 a(0,2), moment =
  // pi k^2 a(1,2), hinge moment = pi k^2 a(2,2). C(k) - 1 = O(k ln k) at k = 1e-6.
  const double k = 1e-6;
  for (double a : {-0.4, 0.0, 0.2}) {
    for (double c : {-0.5, 0.2, 0.6}) {
      const Eigen::Matrix3cd m = plunge_pitch_flap_coefficients(AerodynamicTheory::Theodorsen, k, 0.0, a, c);
      const GlauertFlapLoads g = glauert_flap_loads(a, c);
      EXPECT_NEAR(-std::numbers::pi * k * k * m(0, 2).real(), g.lift, 2e-4 * std::abs(g.lift)) << a << " " << c;
      EXPECT_NEAR(std::numbers::pi * k * k * m(1, 2).real(), g.moment, 2e-4 * std::abs(g.lift)) << a << " " << c;
      EXPECT_NEAR(std::numbers::pi * k * k * m(2, 2).real(), g.hinge_moment, 2e-4 * std::abs(g.hinge_moment)) << a << " " << c;
    }
  }
}

TEST(SupersonicFlap, AFlapCarriesTheLoadsOfAnAirfoilOfItsOwnChord) {
  // No upstream influence: the flow ahead of the hinge is undisturbed, so the flap's own lift
  // and hinge moment are those of an airfoil of semichord b' = lambda b, lambda = (1 - c)/2,
  // pitching about its leading edge at k' = lambda k (computed by the polynomial-moment code
  // of supersonic_coefficients, an independent evaluation of the same kernel).
  for (double mach : {1.3, 2.0, 4.0}) {
    for (double c : {-0.2, 0.5}) {
      for (double k : {0.1, 0.6}) {
        const double lambda = 0.5 * (1.0 - c);
        const Eigen::Matrix3cd m = plunge_pitch_flap_coefficients(AerodynamicTheory::Supersonic, k, mach, 0.1, c);
        const OscillatoryCoefficients sub = oscillatory_coefficients(AerodynamicTheory::Supersonic, lambda * k, mach);
        const cd lift = std::pow(lambda, 3) * sub.lift_due_to_pitch(-1.0);
        const cd hinge = std::pow(lambda, 4) * sub.moment_due_to_pitch(-1.0);
        EXPECT_LT(std::abs(m(0, 2) - lift), 1e-9 * std::abs(lift)) << mach << " " << c << " " << k;
        EXPECT_LT(std::abs(m(2, 2) - hinge), 1e-9 * std::abs(hinge)) << mach << " " << c << " " << k;
      }
    }
  }
}

TEST(SupersonicFlap, ApproachesPistonTheoryAsMachGrows) {
  for (double k : {0.1, 0.5}) {
    double previous = 1e300;
    for (double mach : {2.0, 3.0, 5.0, 10.0}) {
      const Eigen::Matrix3cd exact = plunge_pitch_flap_coefficients(AerodynamicTheory::Supersonic, k, mach, -0.2, 0.5);
      const Eigen::Matrix3cd piston =
          plunge_pitch_flap_coefficients(AerodynamicTheory::PistonFirstOrder, k, mach, -0.2, 0.5);
      double d = 0.0;
      for (int j = 0; j < 3; ++j) d = std::max(d, std::abs(exact(j, 2) - piston(j, 2)) / std::abs(exact(j, 2)));
      for (int j = 0; j < 2; ++j) d = std::max(d, std::abs(exact(2, j) - piston(2, j)) / std::abs(exact(2, j)));
      EXPECT_LT(d, previous) << "k = " << k << " M = " << mach;
      previous = d;
    }
    EXPECT_LT(previous, 0.03) << "k = " << k;
  }
}

TEST(FlapCoefficients, RejectHingesOffTheChordAndBadFrequencies) {
  EXPECT_THROW(plunge_pitch_flap_coefficients(AerodynamicTheory::Theodorsen, 0.3, 0.0, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(plunge_pitch_flap_coefficients(AerodynamicTheory::Theodorsen, 0.3, 0.0, 0.0, -1.2), std::invalid_argument);
  EXPECT_THROW(plunge_pitch_flap_coefficients(AerodynamicTheory::Supersonic, 0.3, 0.9, 0.0, 0.5), std::invalid_argument);
  EXPECT_THROW(plunge_pitch_flap_coefficients(AerodynamicTheory::PistonFirstOrder, 0.0, 2.0, 0.0, 0.5),
               std::invalid_argument);
  EXPECT_THROW(plunge_pitch_flap_coefficients(AerodynamicTheory::Theodorsen, 0.3, 0.0, 1.5, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace aeroresp::flutter
