#pragma once
// What the Lockheed N-3C-70-2 gust analysis (§4.1) needs to know about the flow over a body
// beyond its geometry: the reference area and length of the load coefficients, the separated
// flow regions (static experimental load derivatives, eq. 4.1), and fins as an equivalent
// section (eq. 4.30, "Fins" terms).
//
// Coordinates: x from the nose, positive aft (docs/design.md §2); the report's x runs forward from
// the c.g., so its (x_o - x) is our x and its (x_N - x_s) is our (x_bar - x_N).
// Angles of attack are positive when they make a +z normal force; a section's own angle is
// alpha = W/U - Y' - Ydot/U (first-order momentum theory, eq. 4.19 in our coordinates).

#include <optional>
#include <vector>

namespace aeroresp::gust {

// A region of separated flow (Fig. 4): the flow separates at x_N (the generator: nose, escape
// tower, shoulder) and the lumped separated load acts at x_bar. The load derivatives are
// static wind-tunnel derivatives on the reference area S (moments on S c):
//   C_N = dCN/dalpha_s alpha_s + dCN/dalpha_N alpha_N(t - dt) + dCN/dy [Y_N(t - dt) - Y_s(t)]
// (eq. 4.2), with dt = (x_bar - x_N)/U_bar the convection time through the region.
struct SeparatedFlowRegion {
  double separation_station_m = 0.0;  // x_N
  double load_station_m = 0.0;        // x_bar_i, aft of x_N
  // End of the region for the effective-area rule (4.28-4.29): area-changing sections with
  // their lump in [x_N, x_reattachment] carry (U_bar/U)^2 of their attached-flow load. Absent:
  // the rule is not applied (the region's load is only its experimental derivatives).
  std::optional<double> reattachment_station_m;
  double convection_velocity_ratio = 1.0;  // U_bar / U, in (0, 1]
  double dcn_dalpha_s = 0.0;   // per rad, local angle at x_bar (no lag)
  double dcn_dalpha_n = 0.0;   // per rad, angle at the generator x_N (lagged)
  double dcn_dy_per_m = 0.0;   // per m, relative displacement generator - station (lagged)
  // Axial-force (couple) moment derivatives, the same three, on S c; the couple is positive in
  // the sense of a positive angle of attack of the section.
  double dcma_dalpha_s = 0.0;
  double dcma_dalpha_n = 0.0;
  double dcma_dy_per_m = 0.0;
};

// Cruciform fins as an equivalent section at their trailing edge (eq. 4.30 fin terms).
struct EquivalentFins {
  double normal_force_slope_per_rad = 0.0;  // C_N_alpha of the fins on S
  double trailing_edge_station_m = 0.0;     // x_TE
};

enum class GustPenetration {
  Penetration,            // station x meets the gust x/U after the nose ("PP")
  InstantaneousImmersion  // every station at once ("II"): all delays zero
};

struct GustAeroConfiguration {
  double reference_area_m2 = 0.0;    // S
  double reference_length_m = 0.0;   // c, for the axial-force moments
  // Area-changing sections longer than this are lumped in pieces (0: one lump per section,
  // the report's rule for short interstage frustums, eq. 4.26).
  double max_lump_length_m = 0.0;
  std::vector<SeparatedFlowRegion> separated_regions;
  std::optional<EquivalentFins> fins;
  GustPenetration penetration = GustPenetration::Penetration;
};

// Throws std::invalid_argument naming the offending field (e.g. "separated_flow[1].load_station_m").
void validate(const GustAeroConfiguration& config, double body_length_m);

}  // namespace aeroresp::gust
