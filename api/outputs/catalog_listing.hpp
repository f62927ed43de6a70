#pragma once
// What the catalog routes list for each entry (GET /v1/vehicles, /v1/winds, /v1/surfaces): its
// name, a one-line description and the figures a user picks it by, read from the entry's own
// document (the detail route, /v1/<kind>/{name}, gives the whole document).

#include <string_view>

#include <nlohmann/json.hpp>

namespace aeroresp::api {

// The first sentence or clause of a description (up to ": " or ". "), for a listing line.
std::string catalog_one_line(std::string_view description);

// {"name", "description" (one line), "key_figures": {...}} of one catalog document:
//   vehicle: length_m, bands, flight_times_s, bending_modes, slosh_modes, stations (the names
//            load indicators take, bending_moment@<station>)
//   wind:    the profile model's component, altitude range and step, jet peak and its altitude
//   surface: semispan_m, root_chord_m, sweep_deg, pitch_frequency_hz and the measured flutter
//            point (MIT/WADC report App. II Table 4: mach, speed_mps, frequency_hz; null when
//            the model did not flutter)
nlohmann::json vehicle_catalog_entry(const nlohmann::json& document);
nlohmann::json wind_catalog_entry(const nlohmann::json& document);
nlohmann::json surface_catalog_entry(const nlohmann::json& document);

}  // namespace aeroresp::api
