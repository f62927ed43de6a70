#include "core/gust_aero/gust_aero_configuration.hpp"

#include <stdexcept>
#include <string>

#include "core/parameter_error.hpp"

namespace aeroresp::gust {

void validate(const GustAeroConfiguration& c, double body_length_m) {
  if (!(c.reference_area_m2 > 0.0)) throw ParameterError("/reference_area_m2", "reference_area_m2 must be positive");
  if (!(c.reference_length_m > 0.0)) throw ParameterError("/reference_length_m", "reference_length_m must be positive");
  if (!(c.max_lump_length_m >= 0.0)) throw ParameterError("/max_lump_length_m", "max_lump_length_m must be >= 0");
  for (std::size_t i = 0; i < c.separated_regions.size(); ++i) {
    const auto& r = c.separated_regions[i];
    const std::string at = "separated_flow[" + std::to_string(i) + "].";
    const std::string path = "/separated_flow/" + std::to_string(i) + "/";
    if (!(r.separation_station_m >= 0.0) || r.separation_station_m > body_length_m) {
      throw ParameterError(path + "separation_station_m", at + "separation_station_m must lie on the body");
    }
    if (!(r.load_station_m > r.separation_station_m) || r.load_station_m > body_length_m) {
      throw ParameterError(path + "load_station_m", at + "load_station_m must lie on the body aft of the separation station");
    }
    if (!(r.convection_velocity_ratio > 0.0) || r.convection_velocity_ratio > 1.0) {
      throw ParameterError(path + "convection_velocity_ratio", at + "convection_velocity_ratio must be in (0, 1]");
    }
    if (r.reattachment_station_m && !(*r.reattachment_station_m > r.separation_station_m)) {
      throw ParameterError(path + "reattachment_station_m", at + "reattachment_station_m must lie aft of the separation station");
    }
  }
  if (c.fins && (!(c.fins->trailing_edge_station_m >= 0.0) || c.fins->trailing_edge_station_m > body_length_m)) {
    throw ParameterError("/fins/trailing_edge_station_m", "fins.trailing_edge_station_m must lie on the body");
  }
}

}  // namespace aeroresp::gust
