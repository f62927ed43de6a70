#pragma once
// Two-dimensional oscillatory aerodynamic coefficients L_h, L_alpha, M_h, M_alpha of a thin
// airfoil in simple harmonic plunge and pitch, in the notation the MIT/WADC seed takes from
// Smilg & Wasserman (seed App. I, eqs. 26-35, "as defined by Ref. 10").
//
// Motion (time factor e^{i omega t}, omega > 0, reduced frequency k = b omega / U):
//   h      plunge of the reference axis, positive DOWN [m];
//   alpha  pitch about the reference axis, positive nose UP [rad];
//   b      semichord [m]; the reference (elastic) axis lies a*b aft of midchord, so a = -1 is
//          the leading edge, a = -1/2 the quarter chord, a = +1 the trailing edge.
// Forces per unit span:
//   P = -L  the aerodynamic force positive DOWN (along h), L the lift positive up;
//   M_a     the moment about the reference axis, positive nose UP.
// Then (BAH "Aeroelasticity" sec. 5-6 form; seed eqs. 26, 28, 30, 32):
//   P   = pi rho b^3 omega^2 [ L_hh h/b + L_halpha alpha ],
//   M_a = pi rho b^4 omega^2 [ M_alphah h/b + M_alphaalpha alpha ],
//   L_hh         = L_h,
//   L_halpha     = L_alpha - L_h (1/2 + a),
//   M_alphah     = M_h - L_h (1/2 + a),
//   M_alphaalpha = M_alpha - (L_alpha + M_h)(1/2 + a) + L_h (1/2 + a)^2.
// So L_h, L_alpha, M_h, M_alpha are the coefficients for pitch about, and moment about, the
// QUARTER CHORD (a = -1/2); they do not depend on a. Incompressible (Theodorsen) values:
//   L_h = 1 - 2 i C(k)/k,  L_alpha = 1/2 - i (1 + 2 C(k))/k - 2 C(k)/k^2,
//   M_h = 1/2,             M_alpha = 3/8 - i/k.
// A positive imaginary part of L_h is NOT damping: with h down and P down, the plunge damping
// force -c h' appears as Im(L_h) < 0. See docs/physics/flutter-aerodynamics.md.

#include <complex>

namespace aeroresp::flutter {

// Which 2-D theory gives the coefficients.
enum class AerodynamicTheory {
  Theodorsen,           // incompressible, Theodorsen's function C(k); Mach is ignored
  Supersonic,           // linearized supersonic oscillating airfoil (Garrick & Rubinow, NACA
                        // Rep. 846), the exact solution evaluated numerically; needs Mach > 1
  PistonFirstOrder,   // Lighthill / Ashley-Zartarian piston theory, linear term; Mach > 1
  PistonSecondOrder,  // piston theory with the (gamma+1)/2 M dz_t/dx thickness term; Mach > 1
};

// Half-thickness distribution used by second-order piston theory.
enum class ThicknessShape {
  DoubleWedge,  // symmetric double wedge, maximum thickness at midchord (the seed's models)
  Biconvex,      // symmetric parabolic-arc (biconvex) section
};

struct AirfoilSection {
  double thickness_ratio = 0.0;  // t/c; used by piston_second_order only
  ThicknessShape thickness_shape = ThicknessShape::DoubleWedge;
  double ratio_of_specific_heats = 1.4;  // gamma; used by piston_second_order only
};

// The four complex coefficients, referred to the quarter chord (see the header comment).
struct OscillatoryCoefficients {
  std::complex<double> L_h;
  std::complex<double> L_alpha;
  std::complex<double> M_h;
  std::complex<double> M_alpha;

  // The same motion referred to a reference axis at a (semichords aft of midchord).
  std::complex<double> lift_due_to_plunge() const { return L_h; }  // L_hh, seed eq. 26
  std::complex<double> lift_due_to_pitch(double a) const {         // L_halpha, seed eq. 28
    return L_alpha - L_h * (0.5 + a);
  }
  std::complex<double> moment_due_to_plunge(double a) const {  // M_alphah, seed eq. 30
    return M_h - L_h * (0.5 + a);
  }
  std::complex<double> moment_due_to_pitch(double a) const {  // M_alphaalpha, seed eq. 32
    return M_alpha - (L_alpha + M_h) * (0.5 + a) + L_h * (0.5 + a) * (0.5 + a);
  }
};

// The coefficients of `theory` at reduced frequency k = b omega / U (k > 0; the quasi-steady
// limit k -> 0 is singular like 1/k^2 in this normalization) and Mach number `mach`.
// Throws std::invalid_argument for k <= 0, a non-finite input, or mach <= 1 with a supersonic
// or piston theory.
OscillatoryCoefficients oscillatory_coefficients(AerodynamicTheory theory, double reduced_frequency_k,
                                                 double mach, const AirfoilSection& section = {});

}  // namespace aeroresp::flutter
