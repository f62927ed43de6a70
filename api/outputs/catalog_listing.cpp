#include "api/outputs/catalog_listing.hpp"

#include <algorithm>
#include <initializer_list>
#include <string>

namespace aeroresp::api {
namespace {

using json = nlohmann::json;

json listing_head(const json& document) {
  return {{"name", document.value("name", std::string())},
          {"description", catalog_one_line(document.value("description", std::string()))}};
}

// The members of `from` named in `keys` that it has.
json picked(const json& from, std::initializer_list<const char*> keys) {
  json out = json::object();
  if (!from.is_object()) return out;
  for (const char* key : keys) {
    if (from.contains(key)) out[key] = from.at(key);
  }
  return out;
}

}  // namespace

std::string catalog_one_line(std::string_view description) {
  // The first ": " or ". " outside parentheses ("(Blackburn & St. John, 1965)" stays whole).
  std::size_t cut = description.size();
  int depth = 0;
  for (std::size_t i = 0; i + 1 < description.size(); ++i) {
    const char c = description[i];
    if (c == '(') ++depth;
    if (c == ')' && depth > 0) --depth;
    if (depth == 0 && (c == ':' || c == '.') && description[i + 1] == ' ') {
      cut = i;
      break;
    }
  }
  std::string line(description.substr(0, cut));
  while (!line.empty() && (line.back() == '.' || line.back() == ' ')) line.pop_back();
  return line;
}

json vehicle_catalog_entry(const json& document) {
  json entry = listing_head(document);
  json figures = json::object();
  const json& stations = document.contains("body") ? document.at("body").value("stations_m", json::array()) : json::array();
  if (!stations.empty()) figures["length_m"] = stations.back();
  const json bands = document.value("bands", json::array());
  figures["bands"] = bands.size();
  json times = json::array();
  std::size_t bending = 0, slosh = 0;
  for (const json& band : bands) {
    if (band.contains("flight_time_s")) times.push_back(band.at("flight_time_s"));
    bending = std::max(bending, band.value("bending_modes", json::array()).size());
    slosh = std::max(slosh, band.value("slosh_modes", json::array()).size());
  }
  figures["flight_times_s"] = std::move(times);
  figures["bending_modes"] = bending;
  figures["slosh_modes"] = slosh;
  json names = json::array();
  for (const json& s : document.value("stations", json::array())) {
    if (s.contains("name")) names.push_back(s.at("name"));
  }
  figures["stations"] = std::move(names);
  entry["key_figures"] = std::move(figures);
  return entry;
}

json wind_catalog_entry(const json& document) {
  json entry = listing_head(document);
  const json model = document.value("model", document.value("generator_model", json::object()));
  entry["key_figures"] = picked(model, {"component", "from_m", "to_m", "step_m", "peak_mps", "peak_altitude_m", "rms_mps",
                                        "structure_exponent", "shear_interval_m"});
  return entry;
}

json surface_catalog_entry(const json& document) {
  json entry = listing_head(document);
  const json surface = document.value("surface", json::object());
  json figures = picked(surface, {"semispan_m", "root_chord_m", "tip_chord_m", "sweep_deg"});
  const json measured = document.value("measured", json::object());
  if (measured.contains("pitch_frequency_hz")) figures["pitch_frequency_hz"] = measured.at("pitch_frequency_hz");
  const json flutter = measured.value("flutter", json());
  figures["measured_flutter"] = flutter.is_object() ? picked(flutter, {"mach", "speed_mps", "frequency_hz"}) : json();
  entry["key_figures"] = std::move(figures);
  return entry;
}

}  // namespace aeroresp::api
