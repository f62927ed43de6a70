#pragma once
// A swept, tapered cantilever lifting surface as a FlutterModel (MIT/WADC seed App. I;
// docs/design.md §1.11; docs/physics/flutter-surfaces.md): assumed modes (assumed_modes.hpp) and the
// generalized aerodynamic matrix integrated over the span from the 2-D oscillatory
// coefficients of oscillatory_coefficients.hpp, with strips
//   - normal to the elastic axis: the velocity-component method (seed's Ref. 8, used by the
//     seed), normal Mach number M cos(Lambda) and the swept-strip terms of eqs. 26-35, or
//   - parallel to the stream: strip theory (seed's Ref. 7), Mach number M.
//
// Velocity-component method, per metre of elastic axis, for mode j (H, A of eq. 1; b the
// semichord normal to the elastic axis, k = b omega / (U cos Lambda) = the streamwise k):
//   P_j = pi rho b^3 omega^2 [ L_hh H_j/b + L_hh' H_j' + L_halpha A_j + L_halpha' b A_j' ]
//   M_j = pi rho b^4 omega^2 [ M_alphah H_j/b + M_alphah' H_j' + M_alphaalpha A_j + M_alphaalpha' b A_j' ]
// and A_ij = int (P_j H_i + M_j A_i) / (pi rho omega^2) dy_Omega. The primed (spanwise-slope)
// coefficients come from the spanwise flow U sin(Lambda) over a slope dz/dy_Omega: it is an
// extra downwash, which is a plunge (from H') or a pitch less its plunge part (from A'):
//   L_hh'      = -i (tan Lambda / k) L_hh                                        (eq. 27)
//   L_halpha'  = -i (tan Lambda / k) [ L_halpha + i L_hh / k ]                   (eq. 29)
//   M_alphah'  = -i (tan Lambda / k) M_alphah                                    (eq. 31)
//   M_alphaalpha' = -i (tan Lambda / k) [ M_alphaalpha + i M_alphah / k ]        (eq. 33)
// For Theodorsen's coefficients eqs. 29 and 33 reduce to the seed's printed forms (tested);
// this general form holds for every linear 2-D theory. Eqs. 34-35 (the pitch mode's terms)
// follow from eq. 1's H and A of the pitch mode and need no separate code.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/flutter/assumed_modes.hpp"
#include "core/flutter/flutter_solution.hpp"
#include "core/unsteady_aero/oscillatory_coefficients.hpp"

namespace aeroresp::flutter {

// Planform (streamwise chords, span normal to the stream) and section properties per metre
// ALONG the elastic axis in sections NORMAL to it.
struct SweptSurface {
  double semispan_m = 1.0;               // s, root to tip normal to the stream
  double root_chord_m = 1.0;             // streamwise
  double tip_chord_m = 1.0;              // streamwise
  double sweep_rad = 0.0;                // Lambda of the elastic axis, positive back
  double elastic_axis_chord_fraction = 0.5;  // aft of the leading edge
  double cg_chord_fraction = 0.5;            // section centre of gravity, aft of the leading edge
  ChordPowerLaw mass_kg_per_m;           // m
  ChordPowerLaw inertia_kgm2_per_m;      // I_alpha about the elastic axis
  ChordPowerLaw bending_stiffness_nm2;   // EI
  ChordPowerLaw torsion_stiffness_nm2;   // GJ
  double reference_span_fraction = 0.75; // where b_ref is taken (the seed's b_0.75)

  // Throws ParameterError (core/parameter_error.hpp) for a non-physical surface (|Lambda| >=
  // 80 deg, chords or span <= 0, chord fractions outside [0, 1], and everything
  // CantileverBeam::validate checks). The paths are the surface's names in a job document
  // (/semispan_m, /sweep_deg, /ei_nm2, /gj_nm2, /mass_kg_per_m, /inertia_kgm2_per_m, ...).
  void validate() const;
  double taper_ratio() const { return tip_chord_m / root_chord_m; }
  double elastic_axis_length_m() const;        // l_Omega = s / cos(Lambda)
  double elastic_axis_a() const { return 2.0 * elastic_axis_chord_fraction - 1.0; }
  double cg_offset_semichords() const { return 2.0 * (cg_chord_fraction - elastic_axis_chord_fraction); }
  double streamwise_semichord_m(double eta) const;
  double reference_semichord_m() const { return streamwise_semichord_m(reference_span_fraction); }
  CantileverBeam beam() const;
};

enum class StripMethod { VelocityComponent, StripTheory };

// Which semichord the aerodynamic strips use: the seed's rectangular replacement at the
// reference station (coefficients constant along the span; the seed's choice), or the local
// chord (coefficients at the local reduced frequency at every quadrature station).
enum class AerodynamicChord { Reference, Local };

struct SurfaceAerodynamicsOptions {
  AerodynamicTheory theory = AerodynamicTheory::Theodorsen;
  AirfoilSection section;
  StripMethod strips = StripMethod::VelocityComponent;
  AerodynamicChord chord = AerodynamicChord::Reference;
  int quadrature_points = 16;
};

// The swept-strip coefficients of eqs. 26-33 of one strip (tan_sweep = 0 gives eqs. 26, 28,
// 30, 32 and zero primed terms).
struct SweptStripCoefficients {
  std::complex<double> L_hh, L_hh_slope, L_halpha, L_halpha_slope;
  std::complex<double> M_alphah, M_alphah_slope, M_alphaalpha, M_alphaalpha_slope;
};
SweptStripCoefficients swept_strip_coefficients(const OscillatoryCoefficients& c, double elastic_axis_a,
                                                double tan_sweep, double reduced_frequency_k);

// A(k, Mach) of FlutterModel for the surface, k = omega b_ref / U with the streamwise b_ref.
// Span integrals of the mode products are done once; each call evaluates the 2-D
// coefficients once (reference chord) or once per quadrature station (local chord).
class SurfaceAerodynamics {
 public:
  SurfaceAerodynamics(const SweptSurface& surface, const AssumedModes& modes, const SurfaceAerodynamicsOptions& options);

  Eigen::MatrixXcd operator()(double reduced_frequency_k, double mach) const;
  // The Mach number the 2-D coefficients are evaluated at: M cos(Lambda) or M.
  double section_mach(double mach) const { return mach * mach_factor_; }

 private:
  // One strip station: products of mode amplitudes weighted by dy and the powers of b.
  struct Station {
    double k_scale = 1.0;  // local k / reference k
    Eigen::MatrixXd hh, hh_slope, halpha, halpha_slope, alphah, alphah_slope, alphaalpha, alphaalpha_slope;
  };
  std::vector<Station> stations_;
  SurfaceAerodynamicsOptions options_;
  double elastic_axis_a_ = 0.0;
  double tan_sweep_ = 0.0;  // 0 for strip theory (no slope terms)
  double mach_factor_ = 1.0;
};

// The surface's FlutterModel: M from generalized_mass, the given K (Rayleigh-Ritz or from
// frequencies), g per mode, b_ref the streamwise semichord at the reference station, omega_ref
// as given (the seed normalizes by the first torsion frequency omega_alpha1).
FlutterModel swept_surface_model(const SweptSurface& surface, const AssumedModes& modes, const Eigen::MatrixXd& stiffness,
                                 const Eigen::VectorXd& structural_damping_g, double reference_frequency_rad_s,
                                 const SurfaceAerodynamicsOptions& options);

// The same model with the aerodynamic matrix of any theory of the surface (strip theory above,
// the Mach box lifting surface in core/unsteady_aero/lifting_surface_aerodynamics.hpp).
FlutterModel surface_flutter_model(const SweptSurface& surface, const AssumedModes& modes, const Eigen::MatrixXd& stiffness,
                                   const Eigen::VectorXd& structural_damping_g, double reference_frequency_rad_s,
                                   std::function<Eigen::MatrixXcd(double reduced_frequency, double mach)> aerodynamic_matrix);

}  // namespace aeroresp::flutter
