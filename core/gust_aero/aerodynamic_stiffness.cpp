#include "core/gust_aero/aerodynamic_stiffness.hpp"

#include <algorithm>
#include <numbers>
#include <vector>

#include "core/gust_aero/lumped_gust_forces.hpp"
#include "core/gust_aero/separated_flow.hpp"
#include "core/numerics/gauss_legendre.hpp"

namespace aeroresp::gust {

StiffnessCoefficients stiffness_coefficients(const geometry::BodyOfRevolution& body, const geometry::ModeShape& shape,
                                             const GustAeroConfiguration& config) {
  validate(config, body.length_m());
  const double s_ref = config.reference_area_m2, c = config.reference_length_m;
  StiffnessCoefficients k;
  for (const auto& s : body_sections(body, config.max_lump_length_m)) {
    const double factor = effective_area_factor(config, 0.5 * (s.x_from_m + s.x_to_m));
    const double a = s.x_from_m, b = s.x_to_m;
    auto area = [&](double x) {
      const double r = body.radius_m(std::min(std::max(x, a), b));
      return std::numbers::pi * r * r;
    };
    const double ends = s.area_to_m2 * shape.value(b) * shape.slope(b) - s.area_from_m2 * shape.value(a) * shape.slope(a);
    // A phi'^2 is a polynomial of degree 6 between the shape's knots: 4 Gauss points are exact there.
    std::vector<double> cuts{a};
    for (double x : shape.stations_m()) {
      if (x > a && x < b) cuts.push_back(x);
    }
    cuts.push_back(b);
    double interior = 0.0;
    for (std::size_t p = 0; p + 1 < cuts.size(); ++p) {
      interior += numerics::integrate_gauss_legendre(
          [&](double x) { return area(x) * shape.slope(x) * shape.slope(x); }, cuts[p], cuts[p + 1], 4);
    }
    k.attached -= factor * 2.0 / s_ref * (ends - interior);
  }
  for (const auto& r : config.separated_regions) {
    const double xb = r.load_station_m, xn = r.separation_station_m;
    const double phi_b = shape.value(xb), phi_n = shape.value(xn), slope_b = shape.slope(xb), slope_n = shape.slope(xn);
    auto local = [&](double d_alpha_s, double d_alpha_n, double d_y) {
      return -d_alpha_s * slope_b - d_alpha_n * slope_n + d_y * (phi_n - phi_b);
    };
    k.separated += phi_b * local(r.dcn_dalpha_s, r.dcn_dalpha_n, r.dcn_dy_per_m) -
                   c * slope_b * local(r.dcma_dalpha_s, r.dcma_dalpha_n, r.dcma_dy_per_m);
  }
  if (config.fins) {
    const double x = config.fins->trailing_edge_station_m;
    k.fins = -config.fins->normal_force_slope_per_rad * shape.value(x) * shape.slope(x);
  }
  return k;
}

}  // namespace aeroresp::gust
