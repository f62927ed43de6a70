#include "core/gust_aero/separated_flow.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace aeroresp::gust {

double convective_lag_factor(const SeparatedFlowRegion& r) {
  const double d = r.load_station_m - r.separation_station_m;
  return 1.0 + (1.0 / r.convection_velocity_ratio - 1.0) * d / r.load_station_m;
}

double lagged_load_delay_s(const SeparatedFlowRegion& r, double velocity_mps) {
  return convective_lag_factor(r) * r.load_station_m / velocity_mps;
}

double lagged_normal_force_derivative(const SeparatedFlowRegion& r) {
  return (r.load_station_m - r.separation_station_m) * r.dcn_dy_per_m + r.dcn_dalpha_n;
}

double lagged_axial_moment_derivative(const SeparatedFlowRegion& r) {
  return (r.load_station_m - r.separation_station_m) * r.dcma_dy_per_m + r.dcma_dalpha_n;
}

double effective_area_ratio(const SeparatedFlowRegion& r) {
  return r.convection_velocity_ratio * r.convection_velocity_ratio;
}

double convection_velocity_ratio_from_axial_force(double separated, double attached) {
  if (!(attached > 0.0) || !(separated >= 0.0) || separated > attached) {
    throw std::invalid_argument("axial-force deficit: need 0 <= separated <= attached, attached > 0");
  }
  return std::sqrt(separated / attached);
}

bool in_effective_area_region(const SeparatedFlowRegion& r, double x_m) {
  return r.reattachment_station_m && x_m >= r.separation_station_m && x_m <= *r.reattachment_station_m;
}

double effective_area_factor(const GustAeroConfiguration& config, double x_m) {
  for (const auto& r : config.separated_regions) {
    if (in_effective_area_region(r, x_m)) return effective_area_ratio(r);
  }
  return 1.0;
}

}  // namespace aeroresp::gust
