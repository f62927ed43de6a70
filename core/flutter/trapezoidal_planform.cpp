#include "core/flutter/trapezoidal_planform.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/parameter_error.hpp"

namespace aeroresp::flutter {

void TrapezoidalPlanform::validate() const {
  require_parameter(std::isfinite(root_chord_m) && root_chord_m > 0.0, "/root_chord_m",
                    "planform: root chord must be positive");
  require_parameter(std::isfinite(tip_chord_m) && tip_chord_m >= 0.0, "/tip_chord_m", "planform: tip chord must be >= 0");
  require_parameter(std::isfinite(semispan_m) && semispan_m > 0.0, "/semispan_m", "planform: semispan must be positive");
  require_parameter(std::isfinite(sweep_le_rad) && std::abs(sweep_le_rad) < 80.0 * std::numbers::pi / 180.0,
                    "/sweep_le_deg", "planform: leading-edge sweep must lie within +-80 deg");
}

double TrapezoidalPlanform::tan_sweep_le() const { return std::tan(sweep_le_rad); }

double TrapezoidalPlanform::tan_sweep_te() const {
  return (semispan_m * tan_sweep_le() + tip_chord_m - root_chord_m) / semispan_m;
}

double TrapezoidalPlanform::leading_edge_x(double y) const { return y * tan_sweep_le(); }

double TrapezoidalPlanform::trailing_edge_x(double y) const { return root_chord_m + y * tan_sweep_te(); }

double TrapezoidalPlanform::aspect_ratio() const { return 4.0 * semispan_m * semispan_m / (2.0 * half_area_m2()); }

double TrapezoidalPlanform::mean_aerodynamic_chord_m() const {
  const double l = tip_chord_m / root_chord_m;
  return 2.0 / 3.0 * root_chord_m * (1.0 + l + l * l) / (1.0 + l);
}

}  // namespace aeroresp::flutter
