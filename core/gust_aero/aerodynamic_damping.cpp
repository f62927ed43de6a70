#include "core/gust_aero/aerodynamic_damping.hpp"

#include "core/gust_aero/separated_flow.hpp"

namespace aeroresp::gust {

DampingCoefficients damping_coefficients(const geometry::BodyOfRevolution& body, const geometry::ModeShape& shape,
                                         const GustAeroConfiguration& config) {
  validate(config, body.length_m());
  const double s_ref = config.reference_area_m2, c = config.reference_length_m;
  DampingCoefficients d;
  for (const auto& s : body_sections(body, config.max_lump_length_m)) {
    const double factor = effective_area_factor(config, 0.5 * (s.x_from_m + s.x_to_m));
    const double pa = shape.value(s.x_from_m), pb = shape.value(s.x_to_m);
    d.attached -= factor * 2.0 / s_ref * (s.area_to_m2 * pb * pb - s.area_from_m2 * pa * pa);
  }
  for (const auto& r : config.separated_regions) {
    const double xb = r.load_station_m, xn = r.separation_station_m;
    const double u_dt = (xb - xn) / r.convection_velocity_ratio;  // (4.32)
    const double phi_b = shape.value(xb), phi_n = shape.value(xn), slope_n = shape.slope(xn);
    auto lagged = [&](double d_alpha_s, double d_alpha_n, double d_y) {
      return -d_alpha_s * phi_b + d_alpha_n * (slope_n * u_dt - phi_n) - d_y * phi_n * u_dt;
    };
    d.separated += phi_b * lagged(r.dcn_dalpha_s, r.dcn_dalpha_n, r.dcn_dy_per_m) +
                   c * (-shape.slope(xb)) * lagged(r.dcma_dalpha_s, r.dcma_dalpha_n, r.dcma_dy_per_m);
  }
  if (config.fins) {
    const double phi = shape.value(config.fins->trailing_edge_station_m);
    d.fins = -config.fins->normal_force_slope_per_rad * phi * phi;
  }
  return d;
}

ModalDamping modal_damping(const DampingCoefficients& d, const FlowState& flow, double reference_area_m2,
                           double omega_rad_s, double generalized_mass_kg, double structural_damping_ratio) {
  const double b = flow.dynamic_pressure_pa * reference_area_m2 / generalized_mass_kg;  // B of (4.33)
  return {structural_damping_ratio, -b * d.total() / (2.0 * omega_rad_s * flow.velocity_mps)};
}

}  // namespace aeroresp::gust
