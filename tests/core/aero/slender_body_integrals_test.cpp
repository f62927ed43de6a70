// slender_body_integrals() against closed forms on a cone + cylinder with monomial mode shapes,
// against integration-by-parts identities on the C-5 body with free-free-beam-like shapes, and
// the link to the growth functions' steady forces (CR-326 eqs. II-66...II-68):
//   N = 2 Q F_0 / U,  M = -2 Q F_1 / U,  Q_m = 2 Q D_m / U,  Q = (pi/2) D0^2 q.

#include "core/aero/slender_body_integrals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/aero/growth_functions.hpp"
#include "tests/core/aero/c5_test_body.hpp"

namespace aeroresp::aero {
namespace {

// --- cone (0 <= x <= L1, R = beta x) + cylinder (L1 <= x <= L, R = Rc) ------------------------

constexpr double kL1 = 10.0;    // cone length
constexpr double kRc = 2.0;     // cylinder radius
constexpr double kL = 40.0;     // body length
constexpr double kBeta = kRc / kL1;
constexpr double kXg = 25.0;    // c.g.

geometry::BodyOfRevolution cone_cylinder() { return geometry::BodyOfRevolution({0.0, kL1, kL}, {0.0, kRc, kRc}); }

// With lambda = 2R/D0 and k = 4/D0^2: lambda lambda' = k beta^2 x on the cone and 0 on the
// cylinder; lambda^2 = k beta^2 x^2 on the cone and k Rc^2 on the cylinder. The nose moments
//   P(n) = int lambda lambda' x^n dx = k beta^2 L1^(n+2) / (n+2),
//   S(n) = int lambda^2 x^n dx = k [beta^2 L1^(n+3)/(n+3) + Rc^2 (L^(n+1) - L1^(n+1))/(n+1)]
// give every integral of a monomial mode shape Y = x^p in closed form.
double P(int n, double d0) {
  if (n < 0) return 0.0;
  return 4.0 / (d0 * d0) * kBeta * kBeta * std::pow(kL1, n + 2) / (n + 2);
}
double S(int n, double d0) {
  if (n < 0) return 0.0;
  return 4.0 / (d0 * d0) *
         (kBeta * kBeta * std::pow(kL1, n + 3) / (n + 3) + kRc * kRc * (std::pow(kL, n + 1) - std::pow(kL1, n + 1)) / (n + 1));
}

// Y = x^p tabulated every 2.5 m and normalized at x = 1 m (so that Y stays x^p exactly: the
// not-a-knot spline reproduces polynomials up to cubics).
geometry::ModeShape monomial_mode(int p) {
  std::vector<double> x, y;
  for (int i = 0; i <= 16; ++i) {
    x.push_back(2.5 * i);
    y.push_back(std::pow(2.5 * i, p));
  }
  return geometry::ModeShape(x, y, 1.0);
}

void expect_close(double actual, double expected, double scale, const std::string& what, double rel = 1e-10) {
  EXPECT_NEAR(actual, expected, rel * std::max(std::abs(expected), scale)) << what;
}

TEST(SlenderBodyIntegrals, BodyIntegralsOfConeCylinderMatchClosedForms) {
  const double d0 = 2.0 * kRc;  // default: base diameter
  const double k = 4.0 / (d0 * d0);
  const auto sbi = slender_body_integrals(cone_cylinder(), {}, kXg);
  EXPECT_DOUBLE_EQ(sbi.reference_diameter_m, d0);
  EXPECT_EQ(sbi.A.rows(), 0);
  EXPECT_EQ(sbi.D.size(), 0);

  // F_0 = int lambda lambda' dx = [lambda^2 / 2] = 2 Rc^2 / D0^2 (= 1/2 with D0 the base diameter).
  const double f0 = 2.0 * kRc * kRc / (d0 * d0);
  EXPECT_NEAR(f0, 0.5, 1e-15);
  // F_1 = k beta^2 int_0^L1 x (x - x_g) dx, F_2 = k beta^2 int_0^L1 x (x - x_g)^2 dx.
  const double f1 = k * kBeta * kBeta * (std::pow(kL1, 3) / 3.0 - kXg * kL1 * kL1 / 2.0);
  const double f2 = k * kBeta * kBeta *
                    (std::pow(kL1, 4) / 4.0 - 2.0 * kXg * std::pow(kL1, 3) / 3.0 + kXg * kXg * kL1 * kL1 / 2.0);
  // J_0 = k [beta^2 L1^3 / 3 + Rc^2 (L - L1)], J_1, J_2 likewise about x_g.
  const double j0 = k * (kBeta * kBeta * std::pow(kL1, 3) / 3.0 + kRc * kRc * (kL - kL1));
  const double j1 = k * (kBeta * kBeta * (std::pow(kL1, 4) / 4.0 - kXg * std::pow(kL1, 3) / 3.0) +
                         kRc * kRc * (std::pow(kL - kXg, 2) - std::pow(kL1 - kXg, 2)) / 2.0);
  const double j2 = k * (kBeta * kBeta *
                             (std::pow(kL1, 5) / 5.0 - kXg * std::pow(kL1, 4) / 2.0 + kXg * kXg * std::pow(kL1, 3) / 3.0) +
                         kRc * kRc * (std::pow(kL - kXg, 3) - std::pow(kL1 - kXg, 3)) / 3.0);
  expect_close(sbi.F[0], f0, 1.0, "F_0");
  expect_close(sbi.F[1], f1, 1.0, "F_1");
  expect_close(sbi.F[2], f2, 1.0, "F_2");
  expect_close(sbi.J[0], j0, 1.0, "J_0");
  expect_close(sbi.J[1], j1, 1.0, "J_1");
  expect_close(sbi.J[2], j2, 1.0, "J_2");
  // Hand values: F_1 = 0.01 (1000/3 - 1250) = -9.1667, J_0 = 0.01*1000/3 + 30 = 33.333.
  EXPECT_NEAR(sbi.F[1], -27.5 / 3.0, 1e-10);
  EXPECT_NEAR(sbi.J[0], 100.0 / 3.0, 1e-10);
}

TEST(SlenderBodyIntegrals, ReferenceDiameterScalesEveryIntegralByOneOverD0Squared) {
  const std::vector<geometry::ModeShape> modes = {monomial_mode(0), monomial_mode(1)};
  const auto base = slender_body_integrals(cone_cylinder(), modes, kXg);
  const auto scaled = slender_body_integrals(cone_cylinder(), modes, kXg, 3.0);
  EXPECT_DOUBLE_EQ(scaled.reference_diameter_m, 3.0);
  const double ratio = (2.0 * kRc) * (2.0 * kRc) / 9.0;
  EXPECT_NEAR(scaled.F[0], 2.0 * kRc * kRc / 9.0, 1e-12);
  for (int j = 0; j < 3; ++j) {
    expect_close(scaled.F[j], ratio * base.F[j], 1.0, "F_" + std::to_string(j));
    expect_close(scaled.J[j], ratio * base.J[j], 1.0, "J_" + std::to_string(j));
  }
  for (Eigen::Index m = 0; m < 2; ++m) {
    expect_close(scaled.D[m], ratio * base.D[m], 1.0, "D");
    expect_close(scaled.H[m], ratio * base.H[m], 1.0, "H");
    for (Eigen::Index i = 0; i < 2; ++i) expect_close(scaled.B(m, i), ratio * base.B(m, i), 1.0, "B");
  }
}

TEST(SlenderBodyIntegrals, ConstantModeShape) {
  const auto sbi = slender_body_integrals(cone_cylinder(), {monomial_mode(0)}, kXg);
  ASSERT_EQ(sbi.D.size(), 1);
  // Y = 1, Y' = Y'' = 0.
  expect_close(sbi.D[0], sbi.F[0], 1.0, "D = F_0");
  expect_close(sbi.D_bar[0], sbi.F[1], 1.0, "D_bar = F_1");
  expect_close(sbi.G[0], sbi.J[0], 1.0, "G = J_0");
  expect_close(sbi.G_bar[0], sbi.J[1], 1.0, "G_bar = J_1");
  EXPECT_NEAR(sbi.E[0], 0.0, 1e-12);
  EXPECT_NEAR(sbi.E_bar[0], 0.0, 1e-12);
  EXPECT_NEAR(sbi.H[0], 0.0, 1e-12);
  EXPECT_NEAR(sbi.H_bar[0], 0.0, 1e-12);
  EXPECT_NEAR(sbi.A(0, 0), 0.0, 1e-12);
  expect_close(sbi.B(0, 0), -2.0 * sbi.F[0], 1.0, "B = -2 F_0");
  expect_close(sbi.C(0, 0), sbi.J[0], 1.0, "C = J_0");
}

TEST(SlenderBodyIntegrals, LinearModeShape) {
  const auto sbi = slender_body_integrals(cone_cylinder(), {monomial_mode(1)}, kXg);
  const double d0 = 2.0 * kRc;
  // Y = x, Y' = 1, Y'' = 0: E = int 2 lambda lambda' dx = 2 F_0, H = int lambda^2 dx = J_0.
  expect_close(sbi.E[0], 2.0 * sbi.F[0], 1.0, "E = 2 F_0");
  expect_close(sbi.H[0], sbi.J[0], 1.0, "H = J_0");
  expect_close(sbi.E_bar[0], -2.0 * sbi.F[1], 1.0, "E_bar = -2 F_1");
  expect_close(sbi.H_bar[0], sbi.J[1], 1.0, "H_bar = J_1");
  // D = int lambda lambda' x dx = F_1 + x_g F_0 = k beta^2 L1^3 / 3.
  expect_close(sbi.D[0], sbi.F[1] + kXg * sbi.F[0], 1.0, "D = F_1 + x_g F_0");
  expect_close(sbi.D[0], P(1, d0), 1.0, "D closed form");
  expect_close(sbi.G[0], sbi.J[1] + kXg * sbi.J[0], 1.0, "G = J_1 + x_g J_0");
  expect_close(sbi.D_bar[0], sbi.F[2] + kXg * sbi.F[1], 1.0, "D_bar = F_2 + x_g F_1");
  expect_close(sbi.G_bar[0], sbi.J[2] + kXg * sbi.J[1], 1.0, "G_bar = J_2 + x_g J_1");
  // A = -int x (2 lambda lambda') dx = -2 D; B = -2 int x (lambda lambda' x + lambda^2) dx.
  expect_close(sbi.A(0, 0), -2.0 * sbi.D[0], 1.0, "A = -2 D");
  expect_close(sbi.B(0, 0), -2.0 * (P(2, d0) + S(1, d0)), 1.0, "B closed form");
  expect_close(sbi.C(0, 0), S(2, d0), 1.0, "C = int lambda^2 x^2");
}

// Every integral of the monomial modes Y_m = x^(p_m), p = 0, 1, 2, against the moment closed forms.
TEST(SlenderBodyIntegrals, MonomialModesMatchClosedFormsIncludingCouplingMatrices) {
  const int p[] = {0, 1, 2};
  const double d0 = 2.0 * kRc;
  std::vector<geometry::ModeShape> modes;
  for (int pm : p) modes.push_back(monomial_mode(pm));
  const auto sbi = slender_body_integrals(cone_cylinder(), modes, kXg);
  ASSERT_EQ(sbi.A.rows(), 3);
  ASSERT_EQ(sbi.A.cols(), 3);
  auto pp = [&](int n) { return P(n, d0); };
  auto ss = [&](int n) { return S(n, d0); };
  for (int m = 0; m < 3; ++m) {
    const int a = p[m];
    const std::string tag = " (Y = x^" + std::to_string(a) + ")";
    // Y' = a x^(a-1), Y'' = a (a-1) x^(a-2).
    const double e = 2.0 * a * pp(a - 1) + a * (a - 1) * ss(a - 2);
    const double e_bar = -(2.0 * a * (pp(a) - kXg * pp(a - 1)) + a * (a - 1) * (ss(a - 1) - kXg * ss(a - 2)));
    const double scale = std::abs(ss(a + 1)) + std::abs(kXg * ss(a)) + 1.0;
    expect_close(sbi.D[m], pp(a), scale, "D" + tag);
    expect_close(sbi.D_bar[m], pp(a + 1) - kXg * pp(a), scale, "D_bar" + tag);
    expect_close(sbi.E[m], e, scale, "E" + tag);
    expect_close(sbi.E_bar[m], e_bar, scale, "E_bar" + tag);
    expect_close(sbi.G[m], ss(a), scale, "G" + tag);
    expect_close(sbi.G_bar[m], ss(a + 1) - kXg * ss(a), scale, "G_bar" + tag);
    expect_close(sbi.H[m], a * ss(a - 1), scale, "H" + tag);
    expect_close(sbi.H_bar[m], a * (ss(a) - kXg * ss(a - 1)), scale, "H_bar" + tag);
    for (int i = 0; i < 3; ++i) {
      const int b = p[i];
      const std::string pair = " (m = x^" + std::to_string(a) + ", i = x^" + std::to_string(b) + ")";
      const double s2 = std::abs(ss(a + b)) + 1.0;
      // A_mi = -int Y_m (2 lambda lambda' Y_i' + lambda^2 Y_i'').
      expect_close(sbi.A(m, i), -(2.0 * b * pp(a + b - 1) + b * (b - 1) * ss(a + b - 2)), s2, "A" + pair);
      // B_mi = -2 int Y_m (lambda lambda' Y_i + lambda^2 Y_i').
      expect_close(sbi.B(m, i), -2.0 * (pp(a + b) + b * ss(a + b - 1)), s2, "B" + pair);
      // C_mi = int lambda^2 Y_m Y_i.
      expect_close(sbi.C(m, i), ss(a + b), s2, "C" + pair);
    }
  }
  // By hand: A is not symmetric (A_01 = -2 F_0 but A_10 = 0), C is.
  EXPECT_NEAR(sbi.A(1, 0), 0.0, 1e-12);
  expect_close(sbi.A(0, 1), -2.0 * sbi.F[0], 1.0, "A_01 = -2 F_0");
  EXPECT_GT(std::abs(sbi.A(0, 1) - sbi.A(1, 0)), 0.5);
  EXPECT_NEAR((sbi.C - sbi.C.transpose()).cwiseAbs().maxCoeff(), 0.0, 1e-9);
}

// --- C-5 body, free-free-beam-like shapes (not polynomials) ----------------------------------

std::vector<geometry::ModeShape> beam_like_test_modes(double length, double gimbal) {
  std::vector<double> x, y1, y2;
  for (int i = 0;; ++i) {
    const double s = std::min(length, 0.75 * i);
    x.push_back(s);
    const double u = s / length;
    y1.push_back(std::cos(4.7300 * u) + std::cosh(4.7300 * u) - 0.982502 * (std::sin(4.7300 * u) + std::sinh(4.7300 * u)));
    y2.push_back(std::cos(7.8532 * u) + std::cosh(7.8532 * u) - 1.000777 * (std::sin(7.8532 * u) + std::sinh(7.8532 * u)));
    if (s >= length) break;
  }
  return {geometry::ModeShape(x, y1, gimbal), geometry::ModeShape(x, y2, gimbal)};
}

// Integration by parts with lambda(0) = 0 (pointed nose), lambda_L = lambda(L):
//   F_0 = lambda_L^2 / 2;  2 F_1 + J_0 = lambda_L^2 (L - x_g);  E_m = lambda_L^2 Y_m'(L);
//   2 D_m + H_m = lambda_L^2 Y_m(L);  E_bar_m = H_m - lambda_L^2 Y_m'(L) (L - x_g);
//   2 D_bar_m + H_bar_m + G_m = lambda_L^2 Y_m(L) (L - x_g);  B + B^T = -2 lambda_L^2 y_L y_L^T;
//   A_mi - A_im = -lambda_L^2 (Y_m(L) Y_i'(L) - Y_i(L) Y_m'(L));  C symmetric positive definite.
TEST(SlenderBodyIntegrals, C5BodyWithBeamModesSatisfiesIntegrationByPartsIdentities) {
  const auto body = testing::c5_body();
  const double length = body.length_m(), xg = 75.8;
  const auto modes = beam_like_test_modes(length, 105.0);
  for (double d0 : {0.0, 8.0}) {
    const auto sbi = slender_body_integrals(body, modes, xg, d0);
    const double lam = body.base_diameter_m() / sbi.reference_diameter_m;  // lambda at the base
    const double l2 = lam * lam;
    const std::string tag = " (D0 = " + std::to_string(sbi.reference_diameter_m) + ")";
    const double sc = l2 * length * length;  // magnitude of the larger integrals
    expect_close(sbi.F[0], l2 / 2.0, 1.0, "F_0" + tag, 1e-12);
    expect_close(2.0 * sbi.F[1] + sbi.J[0], l2 * (length - xg), sc, "2F_1 + J_0" + tag);
    for (Eigen::Index m = 0; m < 2; ++m) {
      const auto& y = modes[m];
      const double yl = y.value(length), dyl = y.slope(length);
      const std::string mt = " mode " + std::to_string(m + 1) + tag;
      expect_close(sbi.E[m], l2 * dyl, sc, "E" + mt);
      expect_close(2.0 * sbi.D[m] + sbi.H[m], l2 * yl, sc, "2D + H" + mt);
      expect_close(sbi.E_bar[m], sbi.H[m] - l2 * dyl * (length - xg), sc, "E_bar" + mt);
      expect_close(2.0 * sbi.D_bar[m] + sbi.H_bar[m] + sbi.G[m], l2 * yl * (length - xg), sc * length,
                   "2D_bar + H_bar + G" + mt);
      for (Eigen::Index i = 0; i < 2; ++i) {
        const double yi = modes[i].value(length), dyi = modes[i].slope(length);
        expect_close(sbi.B(m, i) + sbi.B(i, m), -2.0 * l2 * yl * yi, sc, "B + B^T" + mt);
        expect_close(sbi.A(m, i) - sbi.A(i, m), -l2 * (yl * dyi - yi * dyl), sc, "A - A^T" + mt);
        EXPECT_NEAR(sbi.C(m, i), sbi.C(i, m), 1e-12 * sc) << "C symmetric" << mt;
      }
    }
    EXPECT_GT(sbi.C(0, 0), 0.0);
    EXPECT_GT(sbi.C(0, 0) * sbi.C(1, 1) - sbi.C(0, 1) * sbi.C(1, 0), 0.0);
    EXPECT_GT(sbi.J[0], 0.0);
    // The slender-body centre of pressure lies ahead of the c.g. on this body (F_1 < 0).
    EXPECT_LT(sbi.F[1], 0.0);
  }
}

// CR-326 (II-66)-(II-68): the immersion (steady) forces are 2Q/U times F_0, -F_1, D_m.
void expect_steady_forces_match_integrals(const geometry::BodyOfRevolution& body, const FlowCondition& flow,
                                          double xg, const std::vector<geometry::ModeShape>& modes,
                                          GrowthMethod method, const std::string& tag) {
  const auto sbi = slender_body_integrals(body, modes, xg);
  const double d0 = sbi.reference_diameter_m;
  const double big_q = std::numbers::pi / 2.0 * d0 * d0 * flow.dynamic_pressure_pa;
  const double k = 2.0 * big_q / flow.velocity_mps;
  const GrowthFunctions growth(body, flow, xg, modes, method);
  const auto steady = growth.steady_state();
  ASSERT_EQ(steady.modal.size(), modes.size());
  EXPECT_NEAR(steady.normal_force, k * sbi.F[0], 1e-9 * std::abs(k * sbi.F[0])) << "N" << tag;
  EXPECT_NEAR(steady.moment, -k * sbi.F[1], 1e-9 * std::abs(k * sbi.F[1])) << "M" << tag;
  for (std::size_t m = 0; m < modes.size(); ++m) {
    EXPECT_NEAR(steady.modal[m], k * sbi.D[m], 1e-9 * std::abs(k * sbi.D[m])) << "Q_" << m + 1 << tag;
  }
  // N itself in closed form: (2q/U) pi R_base^2 for a pointed body.
  const double rb = body.radii_m().back();
  EXPECT_NEAR(steady.normal_force, 2.0 * flow.dynamic_pressure_pa / flow.velocity_mps * std::numbers::pi * rb * rb,
              1e-9 * std::abs(steady.normal_force))
      << "N = 2 q S_base / U" << tag;
}

TEST(SlenderBodyIntegrals, SteadyGrowthForcesAreTwoQOverUTimesIntegralsOnC5) {
  const auto body = testing::c5_body();
  const auto modes = beam_like_test_modes(body.length_m(), 105.0);
  expect_steady_forces_match_integrals(body, testing::c5_flow_70s(), 75.8, modes, GrowthMethod::Quadrature,
                                       " (C-5, quadrature)");
}

TEST(SlenderBodyIntegrals, SteadyGrowthForcesAreTwoQOverUTimesIntegralsOnConeCylinder) {
  const std::vector<geometry::ModeShape> modes = {monomial_mode(1), monomial_mode(2)};
  const FlowCondition flow{1.2, 380.0, 25000.0};
  expect_steady_forces_match_integrals(cone_cylinder(), flow, kXg, modes, GrowthMethod::Quadrature,
                                       " (cone-cylinder, quadrature)");
  // Quadratic modes are fitted exactly per region, so the closed form holds to the same accuracy.
  expect_steady_forces_match_integrals(cone_cylinder(), flow, kXg, modes, GrowthMethod::ClosedForm,
                                       " (cone-cylinder, closed form)");
}

}  // namespace
}  // namespace aeroresp::aero
