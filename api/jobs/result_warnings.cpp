#include "api/jobs/result_warnings.hpp"

#include <cmath>
#include <algorithm>
#include <cstdio>

#include "core/vehicle/plausibility.hpp"

namespace aeroresp::api {

using nlohmann::json;

json warning_json(const std::string& code, const std::string& pointer, const std::string& detail) {
  return {{"code", code}, {"pointer", pointer}, {"detail", detail}};
}

dynamics::Stability band_stability(const dynamics::SecondOrderModel& model) {
  return dynamics::stability(dynamics::system_roots(model));
}

json stability_json(const dynamics::Stability& s) {
  return {{"stable", s.stable},
          {"max_real_part_per_s", std::isfinite(s.max_real_part_per_s) ? json(s.max_real_part_per_s) : json(nullptr)}};
}

std::string unstable_reason(const dynamics::Stability& s, double flight_time_s) {
  char text[320];
  std::snprintf(text, sizeof text,
                "band %g s is unstable: its %s root (%s) at %.6g %+.6gi 1/s grows by e every %.4g s, so its "
                "responses grow without end and no statistic of them is given",
                flight_time_s, s.root.role.c_str(), s.root.coordinate.c_str(), s.root.real, s.root.imag,
                1.0 / s.max_real_part_per_s);
  return text;
}

void add_unstable_band_warning(json& warnings, const dynamics::Stability& s, double flight_time_s,
                               const std::string& pointer) {
  if (s.stable) return;
  warnings.push_back(warning_json("unstable-band", pointer, unstable_reason(s, flight_time_s)));
}

void add_vehicle_warnings(json& warnings, const json& job, const vehicle::Vehicle& v,
                          const std::vector<const vehicle::VehicleBand*>& bands) {
  add_vehicle_warnings(warnings, job.contains("vehicle") && job.at("vehicle").is_object(), v, bands);
}

void add_vehicle_warnings(json& warnings, bool inline_vehicle, const vehicle::Vehicle& v,
                          const std::vector<const vehicle::VehicleBand*>& bands) {
  if (!inline_vehicle) return;
  std::vector<const vehicle::VehicleBand*> seen;
  for (const auto* band : bands) {
    if (band == nullptr || std::find(seen.begin(), seen.end(), band) != seen.end()) continue;
    seen.push_back(band);
    const auto index = static_cast<std::size_t>(band - v.bands.data());
    const std::string base = "/vehicle/bands/" + std::to_string(index) + "/";
    for (const auto& f : vehicle::implausible_band_data(v.body, *band)) {
      warnings.push_back(warning_json("implausible-vehicle", base + f.field, f.detail));
    }
    for (const auto& f : vehicle::inconsistent_mode_data(v.body, *band)) {
      warnings.push_back(warning_json("inconsistent-mode-data", base + f.field, f.detail));
    }
  }
}

std::optional<std::string> coordinate_description(const std::string& name) {
  if (name.rfind("bending_moment@", 0) != 0) return std::nullopt;
  return "elastic bending moment at " + name.substr(15) +
         " by the mode-displacement method, M(x) = sum_i M_i(x) eta_i (M_i = EI Y_i'' of the vehicle's tables): "
         "the bending modes' share only. It leaves out the rigid body's share, the moment of the distributed "
         "aerodynamic load and of the inertia of the rigid-body motion (the quasi-steady load of the angle of "
         "attack), which the model cannot give: it carries neither the distributed gust loads nor the mass "
         "distribution. It is not the total moment at the station.";
}

void add_bending_moment_notes(json& descriptions, json& warnings, const std::vector<std::string>& coordinates,
                              const std::string& pointer) {
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    const auto text = coordinate_description(coordinates[i]);
    if (!text) continue;
    descriptions[coordinates[i]] = *text;
    warnings.push_back(warning_json("bending-moment-elastic-only", pointer + "/" + std::to_string(i),
                                    "'" + coordinates[i] + "' is the elastic (mode-displacement) moment only, without "
                                    "the rigid body's share of the distributed aerodynamic and inertial loads: "
                                    "add that share from a loads model before comparing it with an allowable"));
  }
}

}  // namespace aeroresp::api
