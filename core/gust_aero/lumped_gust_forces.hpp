#pragma once
// Lumped generalized gust forces of one bending mode (N-3C-70-2 eqs. 4.25-4.31, 4.35):
//   P(t) = sum_n C_n W_g(t - dt_n) / U,
// a sum of loads at discrete stations, each answering the gust a delay dt_n after the nose
// met it. Sources:
//  - attached flow, first-order momentum theory: an area-changing section [x_i, x_i+1] carries
//    dN = 2 q [A(x_i+1) - A(x_i)] W/U at its lump station (4.26-1, with phi and W_g taken
//    constant over the section); in a separated region with the effective-area rule the load
//    is scaled by (U_bar/U)^2 (4.29-4.30). Constant-area sections carry no gust load: the gust
//    is frozen in space, D W_g / Dt = 0 (4.12).
//  - separated flow: the local derivative at x_bar (delay x_bar/U) and the lagged derivative
//    Delta'C_N_alpha (delay kappa x_bar/U), plus the axial-force moments weighted by the
//    section rotation (eqs. 4.8, 4.27);
//  - fins: C_N_alpha,fins at the trailing edge.
// The load on a section, in the convention of the aerodynamic core (CR-326): +z for +z wind,
// dN/dx = q S'(x) W/U; the generalized force weights it with the mode shape phi(x).

#include <string_view>
#include <vector>

#include "core/geometry/body_of_revolution.hpp"
#include "core/geometry/mode_shape.hpp"
#include "core/gust_aero/gust_aero_configuration.hpp"

namespace aeroresp::gust {

struct FlowState {
  double velocity_mps = 0.0;         // U
  double dynamic_pressure_pa = 0.0;  // q = rho U^2 / 2
};

// A piece of the body between two stations with the radius linear in between; a conic
// segment longer than the lump length is cut into equal pieces.
struct BodySection {
  double x_from_m = 0.0, x_to_m = 0.0;
  double area_from_m2 = 0.0, area_to_m2 = 0.0;
  // Where the section's area change acts: the centroid of A'(x), int x A' dx / [A], so the
  // lump is exact for a load weight linear in x. The middle for constant-area sections.
  double lump_station_m = 0.0;
  bool area_changing() const { return area_to_m2 != area_from_m2; }
};
std::vector<BodySection> body_sections(const geometry::BodyOfRevolution& body, double max_lump_length_m);

enum class GustForceSource { AttachedFlow, SeparatedLocal, SeparatedLagged, Fins };
std::string_view source_name(GustForceSource s);  // "attached", "separated_local", "separated_lagged", "fins"

struct LumpedGustForce {
  GustForceSource source = GustForceSource::AttachedFlow;
  double station_m = 0.0;
  double delay_s = 0.0;        // after the nose meets the gust
  double coefficient_n = 0.0;  // generalized force per unit gust angle W/U (N per rad)
};

// Throws std::invalid_argument when the configuration is invalid (see validate()).
std::vector<LumpedGustForce> lumped_gust_forces(const geometry::BodyOfRevolution& body,
                                                const geometry::ModeShape& shape, const FlowState& flow,
                                                const GustAeroConfiguration& config);

// P(t) for a gust history W_g(s) (m/s) of penetration time s since the nose's entry; W_g(s) = 0
// for s < 0 is the caller's.
template <typename Gust>
double generalized_gust_force(const std::vector<LumpedGustForce>& forces, double velocity_mps, Gust&& gust,
                              double t_s) {
  double p = 0.0;
  for (const auto& f : forces) p += f.coefficient_n * gust(t_s - f.delay_s) / velocity_mps;
  return p;
}

}  // namespace aeroresp::gust
