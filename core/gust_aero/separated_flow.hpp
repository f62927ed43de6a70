#pragma once
// Convective time lag and effective area of a separated flow region (N-3C-70-2 §4.1).

#include "core/gust_aero/gust_aero_configuration.hpp"

namespace aeroresp::gust {

// kappa of eq. (4.8): the lagged load at x_bar answers the gust that the generator x_N met
// (x_bar - x_N)/U_bar earlier, i.e. the gust at penetration depth U t - x_bar kappa, with
//   kappa = 1 + (U/U_bar - 1) (x_bar - x_N) / x_bar.
// (The OCR text drops the division by the station's distance from the nose, x_o - x_s; without
// it kappa would not be dimensionless.) kappa = 1 when U_bar = U.
double convective_lag_factor(const SeparatedFlowRegion& region);

// Delay after nose entry of the lagged load: x_N/U + (x_bar - x_N)/U_bar = kappa x_bar / U.
double lagged_load_delay_s(const SeparatedFlowRegion& region, double velocity_mps);

// Lagged gust derivative Delta'C_N_alpha = (x_bar - x_N) dCN/dy + dCN/dalpha_N (eq. 4.5):
// the wake shed at x_N is displaced (x_bar - x_N) alpha relative to the station (eq. 4.3).
double lagged_normal_force_derivative(const SeparatedFlowRegion& region);
double lagged_axial_moment_derivative(const SeparatedFlowRegion& region);

// Effective-area rule (4.29): A_bar/A = (U_bar/U)^2 when the density hardly changes.
double effective_area_ratio(const SeparatedFlowRegion& region);
// The same ratio from the axial-force deficit of a flare (4.28): (C_A/F)_separated / (C_A/F)_attached;
// the convection velocity ratio it implies is its square root.
double convection_velocity_ratio_from_axial_force(double separated_axial_force, double attached_axial_force);

// True when x lies in [x_N, reattachment] of a region that applies the effective-area rule.
bool in_effective_area_region(const SeparatedFlowRegion& region, double x_m);

// The (U_bar/U)^2 area factor at x: that of the first region of `config` whose effective-area
// rule covers x, else 1 (attached flow). Used by the lumped forces, the damping and the
// stiffness integrals alike so the three see the same separated regions.
double effective_area_factor(const GustAeroConfiguration& config, double x_m);

}  // namespace aeroresp::gust
