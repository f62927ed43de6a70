#include "core/gust_aero/lumped_gust_forces.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/gust_aero/separated_flow.hpp"

namespace aeroresp::gust {
namespace {


// int_a^b x R(x) R'(x) dx for R linear: Simpson is exact on the quadratic x R.
double first_moment_of_area_change(double a, double b, double ra, double rb) {
  const double slope = (rb - ra) / (b - a);
  const double m = 0.5 * (a + b), rm = 0.5 * (ra + rb);
  return 2.0 * std::numbers::pi * slope * (b - a) / 6.0 * (a * ra + 4.0 * m * rm + b * rb);
}

}  // namespace

std::string_view source_name(GustForceSource s) {
  switch (s) {
    case GustForceSource::AttachedFlow: return "attached";
    case GustForceSource::SeparatedLocal: return "separated_local";
    case GustForceSource::SeparatedLagged: return "separated_lagged";
    case GustForceSource::Fins: return "fins";
  }
  return "?";
}

std::vector<BodySection> body_sections(const geometry::BodyOfRevolution& body, double max_lump_length_m) {
  std::vector<BodySection> out;
  for (const auto& seg : body.segments()) {
    const int pieces = (seg.carries_wind_force() && max_lump_length_m > 0.0)
                           ? std::max(1, static_cast<int>(std::ceil(seg.length_m() / max_lump_length_m - 1e-9)))
                           : 1;
    for (int p = 0; p < pieces; ++p) {
      BodySection s;
      s.x_from_m = seg.x_start_m + seg.length_m() * p / pieces;
      s.x_to_m = p + 1 == pieces ? seg.x_end_m : seg.x_start_m + seg.length_m() * (p + 1) / pieces;
      const double ra = seg.radius_m(s.x_from_m), rb = seg.radius_m(s.x_to_m);
      s.area_from_m2 = std::numbers::pi * ra * ra;
      s.area_to_m2 = std::numbers::pi * rb * rb;
      s.lump_station_m = s.area_changing()
                             ? first_moment_of_area_change(s.x_from_m, s.x_to_m, ra, rb) / (s.area_to_m2 - s.area_from_m2)
                             : 0.5 * (s.x_from_m + s.x_to_m);
      out.push_back(s);
    }
  }
  return out;
}

std::vector<LumpedGustForce> lumped_gust_forces(const geometry::BodyOfRevolution& body,
                                                const geometry::ModeShape& shape, const FlowState& flow,
                                                const GustAeroConfiguration& config) {
  validate(config, body.length_m());
  const double u = flow.velocity_mps, q = flow.dynamic_pressure_pa;
  const double qs = q * config.reference_area_m2, c = config.reference_length_m;
  const bool immersion = config.penetration == GustPenetration::InstantaneousImmersion;
  auto delay = [&](double d) { return immersion ? 0.0 : d; };

  std::vector<LumpedGustForce> out;
  for (const auto& s : body_sections(body, config.max_lump_length_m)) {
    if (!s.area_changing()) continue;
    const double x = s.lump_station_m;
    // (4.26-1) with (4.29): 2 q [A] (U_bar/U)^2 phi(x_bar) W(t - x_bar/U)/U.
    out.push_back({GustForceSource::AttachedFlow, x, delay(x / u),
                   2.0 * q * (s.area_to_m2 - s.area_from_m2) * effective_area_factor(config, x) * shape.value(x)});
  }
  for (const auto& r : config.separated_regions) {
    const double x = r.load_station_m;
    // The axial-force couple does work on the section's rotation in the alpha sense, -phi'.
    const double phi = shape.value(x), rotation = -shape.slope(x);
    out.push_back({GustForceSource::SeparatedLocal, x, delay(x / u),
                   qs * (r.dcn_dalpha_s * phi + c * r.dcma_dalpha_s * rotation)});
    out.push_back({GustForceSource::SeparatedLagged, x, delay(lagged_load_delay_s(r, u)),
                   qs * (lagged_normal_force_derivative(r) * phi + c * lagged_axial_moment_derivative(r) * rotation)});
  }
  if (config.fins) {
    const double x = config.fins->trailing_edge_station_m;
    out.push_back({GustForceSource::Fins, x, delay(x / u),
                   qs * config.fins->normal_force_slope_per_rad * shape.value(x)});
  }
  return out;
}

}  // namespace aeroresp::gust
