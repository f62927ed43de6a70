#pragma once
// A trapezoidal half-wing planform for the lifting-surface method (docs/physics/lifting-surface.md):
// straight leading and trailing edges, a streamwise root chord on the plane of symmetry and a
// streamwise tip chord. x is streamwise (aft) from the root leading edge, y spanwise from the
// root; the other half is the mirror image in y = 0 (symmetric motions only).

namespace aeroresp::flutter {

struct TrapezoidalPlanform {
  double root_chord_m = 1.0;
  double tip_chord_m = 1.0;   // >= 0 (0 makes a pointed tip, e.g. a delta wing)
  double semispan_m = 1.0;
  double sweep_le_rad = 0.0;  // leading-edge sweep, positive back

  // Throws ParameterError (core/parameter_error.hpp) unless the chords and span are finite, root
  // chord and semispan > 0, tip chord >= 0 and |sweep| < 80 deg. The paths are the planform's
  // names in a job document: /root_chord_m, /tip_chord_m, /semispan_m, /sweep_le_deg (degrees
  // there, radians here).
  void validate() const;
  double leading_edge_x(double y) const;
  double trailing_edge_x(double y) const;
  double chord(double y) const { return trailing_edge_x(y) - leading_edge_x(y); }
  double half_area_m2() const { return 0.5 * (root_chord_m + tip_chord_m) * semispan_m; }
  // Of the whole (mirrored) wing: (2 s)^2 / (2 S_half).
  double aspect_ratio() const;
  // (2/3) c_r (1 + l + l^2)/(1 + l), l = c_t/c_r.
  double mean_aerodynamic_chord_m() const;
  double tan_sweep_le() const;
  double tan_sweep_te() const;
};

}  // namespace aeroresp::flutter
