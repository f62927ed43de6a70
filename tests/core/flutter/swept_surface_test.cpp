#include "core/flutter/swept_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "core/flutter/pk_method.hpp"
#include "core/flutter/trapezoidal_planform.hpp"
#include "core/flutter/typical_section.hpp"
#include "core/flutter/vg_method.hpp"
#include "core/parameter_error.hpp"
#include "tests/core/flutter/flutter_test_models.hpp"

namespace aeroresp::flutter {
namespace {

using cd = std::complex<double>;

double relative(cd a, cd b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

// A tapered, swept surface with the seed's mass laws and two bending, one torsion modes.
SweptSurface tapered_surface(double sweep_deg) {
  SweptSurface s;
  s.semispan_m = 0.8;
  s.root_chord_m = 0.4;
  s.tip_chord_m = 0.2;
  s.sweep_rad = sweep_deg * std::numbers::pi / 180.0;
  s.elastic_axis_chord_fraction = 0.4;
  s.cg_chord_fraction = 0.45;
  s.mass_kg_per_m = {2.0, 2.0};
  s.inertia_kgm2_per_m = {0.02, 4.0};
  s.bending_stiffness_nm2 = {4000.0, 4.0};
  s.torsion_stiffness_nm2 = {900.0, 4.0};
  return s;
}

TEST(SweptSurface, SlopeTermsReduceToTheSeedsEqs29And33ForTheodorsen) {
  // Eqs. 29 and 33 as printed are the incompressible forms; the general forms used here,
  // -i tan/k [L_halpha + i L_h/k] and -i tan/k [M_alphaalpha + i M_alphah/k], must equal them.
  const double a = -0.2, tan_sweep = std::tan(0.7);
  const cd i(0.0, 1.0);
  for (const double k : {0.05, 0.3, 1.2, 4.0}) {
    const OscillatoryCoefficients c = oscillatory_coefficients(AerodynamicTheory::Theodorsen, k, 0.0);
    const SweptStripCoefficients s = swept_strip_coefficients(c, a, tan_sweep, k);
    const cd factor = -i * tan_sweep / k;
    EXPECT_LT(relative(s.L_halpha_slope, factor * (-0.5 + c.L_h * (0.5 - a))), 1e-12) << k;
    EXPECT_LT(relative(s.M_alphaalpha_slope, factor * (3.0 / 8.0 - i / (2.0 * k) - c.L_h * (0.25 - a * a))), 1e-12) << k;
    EXPECT_LT(relative(s.L_hh_slope, factor * c.L_h), 1e-15);                                   // eq. 27
    EXPECT_LT(relative(s.M_alphah_slope, factor * (c.M_h - c.L_h * (0.5 + a))), 1e-15);       // eq. 31
  }
}

TEST(SweptSurface, ZeroSweepVelocityComponentMethodIsStripTheory) {
  // Unswept, strips normal to the elastic axis are streamwise strips: the two code paths
  // (slope terms, cross-flow Mach, strip pitch dw/dx) must agree; swept, they must not.
  for (const AerodynamicChord chord : {AerodynamicChord::Reference, AerodynamicChord::Local}) {
    const SweptSurface unswept = tapered_surface(0.0);
    const AssumedModes modes(unswept.elastic_axis_length_m(), {2, 1, false});
    SurfaceAerodynamicsOptions normal, stream;
    normal.chord = stream.chord = chord;
    stream.strips = StripMethod::StripTheory;
    const Eigen::MatrixXcd a_normal = SurfaceAerodynamics(unswept, modes, normal)(0.35, 0.0);
    const Eigen::MatrixXcd a_stream = SurfaceAerodynamics(unswept, modes, stream)(0.35, 0.0);
    EXPECT_LT((a_normal - a_stream).norm(), 1e-13 * a_stream.norm());

    const SweptSurface swept = tapered_surface(35.0);
    const AssumedModes swept_modes(swept.elastic_axis_length_m(), {2, 1, false});
    const Eigen::MatrixXcd b_normal = SurfaceAerodynamics(swept, swept_modes, normal)(0.35, 0.0);
    const Eigen::MatrixXcd b_stream = SurfaceAerodynamics(swept, swept_modes, stream)(0.35, 0.0);
    EXPECT_GT((b_normal - b_stream).norm(), 1e-2 * b_stream.norm());
  }
}

TEST(SweptSurface, UniformUnsweptSurfaceIsTheTypicalSectionStripTimesShapeIntegrals) {
  // Rectangular, unswept: A_ij = (2-D strip matrix of typical_section.hpp) x int H_i H_j etc.
  SweptSurface s = tapered_surface(0.0);
  s.tip_chord_m = s.root_chord_m;
  const AssumedModes modes(s.semispan_m, {1, 1, false});
  SurfaceAerodynamicsOptions options;
  options.chord = AerodynamicChord::Local;
  const double k = 0.6;
  const Eigen::MatrixXcd a = SurfaceAerodynamics(s, modes, options)(k, 0.0);
  const Eigen::Matrix2cd strip = plunge_pitch_aerodynamic_matrix(
      oscillatory_coefficients(AerodynamicTheory::Theodorsen, k, 0.0), s.elastic_axis_a(), 0.5 * s.root_chord_m);
  // Tip-normalized clamped-free mode: int phi^2 = l/4; shaft mode: int sin^2 = l/2;
  // int phi_1 sin(pi eta/2) d eta by quadrature of the modes themselves.
  double hh = 0.0, ha = 0.0, aa = 0.0;
  const int n = 4000;
  for (int j = 0; j < n; ++j) {
    const double eta = (j + 0.5) / n;
    const ModeSample h = modes.sample(0, eta), t = modes.sample(1, eta);
    hh += h.plunge * h.plunge / n;
    ha += h.plunge * t.twist / n;
    aa += t.twist * t.twist / n;
  }
  EXPECT_NEAR(hh, 0.25, 1e-6);
  EXPECT_NEAR(aa, 0.5, 1e-6);
  const double l = s.semispan_m;
  EXPECT_LT(relative(a(0, 0), strip(0, 0) * hh * l), 1e-6);
  EXPECT_LT(relative(a(0, 1), strip(0, 1) * ha * l), 1e-6);
  EXPECT_LT(relative(a(1, 0), strip(1, 0) * ha * l), 1e-6);
  EXPECT_LT(relative(a(1, 1), strip(1, 1) * aa * l), 1e-6);
}

// The seed's App. I analysis model: b_Omega0 = 1, (l/b_0) sin = 3.22603, d/b_0 = 0.66798,
// a = -0.2, rectangular replacement at b_r = 0.625 b_0 (75 % span of b/b_0 = 1 - eta/2).
struct SeedModel {
  double sweep = (43.0 + 14.0 / 60.0) * std::numbers::pi / 180.0;
  SweptSurface surface;
  SeedModel() {
    surface.sweep_rad = sweep;
    surface.root_chord_m = 2.0 / std::cos(sweep);
    surface.tip_chord_m = 0.5 * surface.root_chord_m;
    surface.semispan_m = 3.22603 / std::sin(sweep) * std::cos(sweep);
    surface.elastic_axis_chord_fraction = 0.4;
    surface.cg_chord_fraction = 0.5;
    surface.mass_kg_per_m = {1.0, 2.0};
    surface.inertia_kgm2_per_m = {0.25, 4.0};
  }
  double length() const { return surface.elastic_axis_length_m(); }
};

TEST(SweptSurface, AerodynamicIntegralsReproduceSeedEqs43To58) {
  const SeedModel seed;
  const AssumedModes modes(seed.length(), {1, 1, true, ShapeFamily::SeedPolynomials},
                           RigidPitch{seed.sweep, 0.66798, 0.0, 0.0});
  const double k = 0.4;
  // Normalized as the seed's eqs. (rows h1/b0, alpha, phi): A_ij / (l b0^(2+p_i+p_j)), b0 = 1.
  const Eigen::MatrixXcd a = SurfaceAerodynamics(seed.surface, modes, {})(k, 0.0) / seed.length();
  const SweptStripCoefficients c = swept_strip_coefficients(
      oscillatory_coefficients(AerodynamicTheory::Theodorsen, k, 0.0), -0.2, std::tan(seed.sweep), k);
  const double tol = 3e-4;
  EXPECT_LT(relative(a(0, 0), 0.078125 * c.L_hh + 0.025919 * c.L_hh_slope), tol) << "eq. 43 (A)";
  EXPECT_LT(relative(a(0, 1), 0.061035 * c.L_halpha + 0.010799 * c.L_halpha_slope), tol) << "eq. 45 (C)";
  EXPECT_LT(relative(a(1, 0), 0.061035 * c.M_alphah + 0.021599 * c.M_alphah_slope), tol) << "eq. 51 (I)";
  EXPECT_LT(relative(a(1, 1), 0.050863 * c.M_alphaalpha + 0.010124 * c.M_alphaalpha_slope), tol) << "eq. 53 (K)";
  // Pitch row, eq. 55 (M) as printed.
  EXPECT_LT(relative(a(2, 0), 0.059291 * c.M_alphah + 0.023604 * c.M_alphah_slope + 0.228066 * c.L_hh +
                                  0.076860 * c.L_hh_slope),
            tol)
      << "eq. 55 (M)";
  // Eq. 46 (D) prints -0.228066 L_hh: the same integral as eq. 55's +0.228066 (int F_h1 H_phi);
  // virtual work gives +. Eq. 58 (P) prints -0.687648 L_hh, a coefficient of int H_phi^2 >= 0, and
  // -0.168098 M_alphah against +0.168098 L_halpha for the same int H_phi A_phi; magnitudes agree.
  EXPECT_LT(relative(a(0, 2), 0.228066 * c.L_hh + 0.059291 * c.L_halpha + 0.055743 * c.L_hh_slope), tol)
      << "eq. 46 (D), first sign corrected";
  EXPECT_LT(relative(a(2, 2), 0.168098 * c.M_alphah + 0.080996 * c.M_alphaalpha + 0.076149 * c.M_alphah_slope +
                                  0.687648 * c.L_hh + 0.168098 * c.L_halpha + 0.158038 * c.L_hh_slope),
            tol)
      << "eq. 58 (P), signs of the L_hh and M_alphah terms corrected";
}

TEST(SweptSurface, CrossFlowMachNumberIsMCosLambdaForNormalStrips) {
  const SweptSurface s = tapered_surface(40.0);
  const AssumedModes modes(s.elastic_axis_length_m(), {1, 1, false});
  SurfaceAerodynamicsOptions normal, stream;
  stream.strips = StripMethod::StripTheory;
  EXPECT_DOUBLE_EQ(SurfaceAerodynamics(s, modes, normal).section_mach(2.0), 2.0 * std::cos(40.0 * std::numbers::pi / 180.0));
  EXPECT_DOUBLE_EQ(SurfaceAerodynamics(s, modes, stream).section_mach(2.0), 2.0);
}

// The Goland wing (flutter_test_models.hpp): published flutter 137 m/s and 70.7 rad/s at sea
// level. Strip theory with Theodorsen's coefficients (Goland's own aerodynamics) gives
// 136.9 m/s, 70.0 rad/s with 2 + 2 modes.
using test_models::goland_wing;

FlutterModel goland_model(int bending, int torsion) {
  const SweptSurface s = goland_wing();
  const AssumedModes modes(s.semispan_m, {bending, torsion, false});
  const Eigen::MatrixXd k = rayleigh_ritz_stiffness(s.beam(), modes);
  return swept_surface_model(s, modes, k, Eigen::VectorXd::Zero(modes.size()), 1.0, {});
}

std::vector<double> swept_speeds(double from, double to, int n) {
  std::vector<double> u;
  for (int i = 0; i < n; ++i) u.push_back(from + (to - from) * i / (n - 1));
  return u;
}

TEST(SweptSurface, GolandWingFlutterByStripTheory) {
  const FlutterSolution pk = solve_pk(goland_model(2, 2), {1.225, 0.0}, swept_speeds(60.0, 200.0, 141));
  const FlutterCrossing* flutter = pk.first_flutter();
  ASSERT_NE(flutter, nullptr);
  EXPECT_NEAR(flutter->speed_mps, 137.0, 0.02 * 137.0);
  EXPECT_NEAR(flutter->frequency_rad_s, 70.7, 0.03 * 70.7);
}

TEST(SweptSurface, GolandWingKAndPkAgreeAtTheFlutterPoint) {
  const FlutterModel model = goland_model(1, 1);
  const FlutterSolution pk = solve_pk(model, {1.225, 0.0}, swept_speeds(60.0, 200.0, 281));
  std::vector<double> ks;
  for (int i = 0; i < 400; ++i) ks.push_back(1.5 * std::pow(0.05 / 1.5, i / 399.0));
  const FlutterSolution vg = solve_vg(model, {1.225, 0.0}, ks);
  ASSERT_NE(pk.first_flutter(), nullptr);
  ASSERT_NE(vg.first_flutter(), nullptr);
  EXPECT_NEAR(vg.first_flutter()->speed_mps, pk.first_flutter()->speed_mps, 0.005 * pk.first_flutter()->speed_mps);
  EXPECT_NEAR(vg.first_flutter()->frequency_rad_s, pk.first_flutter()->frequency_rad_s,
              0.005 * pk.first_flutter()->frequency_rad_s);
}

TEST(SweptSurface, GolandWingConvergesWithMoreModes) {
  // One bending and one torsion mode are already close; a second of each moves the flutter
  // speed by a few percent at most, a third by less.
  const auto flutter_speed = [](int n) {
    const FlutterSolution pk = solve_pk(goland_model(n, n), {1.225, 0.0}, swept_speeds(80.0, 200.0, 61));
    return pk.first_flutter() ? pk.first_flutter()->speed_mps : 0.0;
  };
  const double u1 = flutter_speed(1), u2 = flutter_speed(2), u3 = flutter_speed(3);
  ASSERT_GT(u1, 0.0);
  EXPECT_LT(std::abs(u2 - u1), 0.05 * u2);
  EXPECT_LT(std::abs(u3 - u2), std::max(std::abs(u2 - u1), 0.002 * u2));
}

// The two-mode SWS-1 surface of the flutter job that lost a p-k mode (velocity-component strips,
// exact supersonic coefficients at M cos(43.2 deg) = 1.17, rho = 0.925, 50..1500 m/s). At 340 m/s
// the torsion branch's roots veer as k changes, and its k iteration used to be drawn onto the
// bending branch's root: both branches then carried one root and the onset was missing. Each
// speed's roots are now assigned to branches one-to-one; the onset is the k method's (k vs p-k
// tolerance of the other agreement tests) and no two branches coincide.
TEST(SweptSurface, PkKeepsBothModesOfSws1AtCrossFlowMach117) {
  const FlutterModel model = test_models::sws1_two_mode_supersonic_model();
  const FlightCondition air{0.925, 1.6};

  const FlutterSolution pk = solve_pk(model, air, swept_speeds(50.0, 1500.0, 146));
  for (std::size_t i = 0; i < pk.branches[0].points.size(); ++i) {
    const FlutterPoint& a = pk.branches[0].points[i];
    const FlutterPoint& b = pk.branches[1].points[i];
    EXPECT_FALSE(std::abs(a.frequency_rad_s - b.frequency_rad_s) <= 1e-9 * a.frequency_rad_s &&
                 std::abs(a.damping_g - b.damping_g) <= 1e-9 * std::max(1.0, std::abs(a.damping_g)))
        << "branches coincide at " << a.speed_mps << " m/s";
  }
  std::vector<double> ks;
  for (int i = 0; i < 400; ++i) ks.push_back(3.0 * std::pow(0.02 / 3.0, i / 399.0));
  const FlutterSolution vg = solve_vg(model, air, ks);
  ASSERT_NE(vg.first_flutter(), nullptr);
  ASSERT_NE(pk.first_flutter(), nullptr);
  EXPECT_NEAR(vg.first_flutter()->speed_mps, 340.0, 2.0);  // the note's 340 m/s, 168.5 Hz
  EXPECT_NEAR(pk.first_flutter()->speed_mps, vg.first_flutter()->speed_mps, 0.005 * vg.first_flutter()->speed_mps);
  EXPECT_NEAR(pk.first_flutter()->frequency_rad_s, vg.first_flutter()->frequency_rad_s,
              0.005 * vg.first_flutter()->frequency_rad_s);
  EXPECT_EQ(pk.first_flutter()->mode, 1);  // the torsion branch
}

}  // namespace
}  // namespace aeroresp::flutter

namespace aeroresp::flutter {
namespace {

// The path of the ParameterError that `surface.validate()` throws, or "(none)".
std::string rejected_path(const SweptSurface& surface) {
  try {
    surface.validate();
  } catch (const ParameterError& e) {
    return e.path();
  }
  return "(none)";
}

TEST(SweptSurface, ValidateNamesTheJobDocumentsField) {
  const SweptSurface good = test_models::sws1_planform();
  EXPECT_EQ(rejected_path(good), "(none)");
  SweptSurface s = good;
  s.semispan_m = -1.0;
  EXPECT_EQ(rejected_path(s), "/semispan_m");
  s = good;
  s.sweep_rad = 85.0 * std::numbers::pi / 180.0;
  EXPECT_EQ(rejected_path(s), "/sweep_deg");  // the job gives the sweep in degrees
  s = good;
  s.cg_chord_fraction = 1.5;
  EXPECT_EQ(rejected_path(s), "/cg_chord_fraction");
  // The beam's rules, under the surface's names.
  s = good;
  s.mass_kg_per_m.root = 0.0;
  EXPECT_EQ(rejected_path(s), "/mass_kg_per_m");
  s = good;
  s.bending_stiffness_nm2.root = -1.0;
  EXPECT_EQ(rejected_path(s), "/ei_nm2");
  s = good;
  s.torsion_stiffness_nm2.root = -1.0;
  EXPECT_EQ(rejected_path(s), "/gj_nm2");
  s = good;
  s.inertia_kgm2_per_m.root = 1e-9;  // r_alpha^2 below x_alpha^2
  EXPECT_EQ(rejected_path(s), "/inertia_kgm2_per_m");
}

TEST(TrapezoidalPlanform, ValidateNamesTheJobDocumentsField) {
  const TrapezoidalPlanform good{0.254, 0.127, 0.3175, 0.7};
  EXPECT_NO_THROW(good.validate());
  const auto path_of = [](const TrapezoidalPlanform& p) {
    try {
      p.validate();
    } catch (const ParameterError& e) {
      return e.path();
    }
    return std::string("(none)");
  };
  TrapezoidalPlanform p = good;
  p.root_chord_m = 0.0;
  EXPECT_EQ(path_of(p), "/root_chord_m");
  p = good;
  p.tip_chord_m = -0.1;
  EXPECT_EQ(path_of(p), "/tip_chord_m");
  p = good;
  p.semispan_m = std::nan("");
  EXPECT_EQ(path_of(p), "/semispan_m");
  p = good;
  p.sweep_le_rad = 1.5;
  EXPECT_EQ(path_of(p), "/sweep_le_deg");
}

}  // namespace
}  // namespace aeroresp::flutter
