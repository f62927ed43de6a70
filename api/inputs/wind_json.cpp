#include "api/inputs/wind_json.hpp"
#include "api/inputs/embedded_json.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "api/inputs/field_reader.hpp"
#include "api/inputs/lazy_catalog.hpp"
#include "api/validation/problem.hpp"
#include "api/validation/problem_types.hpp"
#include "api/resources.hpp"
#include "api/inputs/wind_text.hpp"
#include "core/wind/wind_direction.hpp"
#include "core/parameter_error.hpp"
#include "core/wind/spectral_wind_model.hpp"
#include "core/wind/synthetic_winds.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

constexpr std::string_view kCatalogPrefix = "api/catalog/winds/";

std::string element_pointer(const std::string& pointer, std::string_view key, std::size_t index) {
  return append_json_pointer(append_json_pointer(pointer, key), std::to_string(index));
}


std::string join(std::initializer_list<std::string_view> words) {
  std::string out;
  for (auto w : words) out += (out.empty() ? "" : ", ") + std::string(w);
  return out;
}

// Specs are typed by hand: a misspelt optional field must not fall back to its default silently.
void check_known_wind_fields(const json& obj, const std::string& pointer, std::initializer_list<std::string_view> known) {
  for (const auto& [key, value] : obj.items()) {
    if (key == "name" || key == "description" || key == "source") continue;
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      invalid_value(append_json_pointer(pointer, key), "unknown field '" + key + "' (known: " + join(known) + ")");
    }
  }
}

int wind_integer_or(const json& obj, const std::string& pointer, std::string_view key, int fallback) {
  return static_cast<int>(FieldReader(obj, pointer).integer_or(key, fallback, std::numeric_limits<int>::min(),
                                                               std::numeric_limits<int>::max()));
}

std::string text_or(const json& obj, const std::string& pointer, std::string_view key, std::string fallback) {
  const FieldReader reader(obj, pointer);
  if (!reader.has(key)) return fallback;
  std::string text = reader.text(key);
  if (text.empty()) invalid_value(reader.at(key), quoted(key) + " must be a non-empty string");
  return text;
}

std::vector<double> wind_numbers(const json& obj, const std::string& pointer, std::string_view key) {
  return FieldReader(obj, pointer).numbers(key);
}

// The physical ranges of schemas/wind.schema.json, checked again here in SI units for what no
// schema sees: an ensemble's list of profiles, values after a unit's conversion, text tables.
constexpr double kLowestWindAltitudeM = -1000.0;  // below sea level (the Dead Sea's -430 m)
constexpr double kHighestWindAltitudeM = 1e6;     // no air beyond 1,000 km
constexpr double kFastestWindMps = 1000.0;        // jet streams peak near 100 m/s

std::string range_text(double lo, double hi) {
  std::ostringstream out;
  out << lo << ".." << hi;
  return out.str();
}

double in_wind_range(double value, const std::string& pointer, std::string_view what, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream detail;
    detail << what << " must be " << range_text(lo, hi) << " (got " << value << ")";
    invalid_value(pointer, detail.str());
  }
  return value;
}

double wind_ranged(const json& obj, const std::string& pointer, std::string_view key, double lo, double hi) {
  return in_wind_range(FieldReader(obj, pointer).number(key), append_json_pointer(pointer, key), quoted(key), lo, hi);
}

double wind_ranged_or(const json& obj, const std::string& pointer, std::string_view key, double fallback, double lo,
                      double hi) {
  return obj.contains(std::string(key)) ? wind_ranged(obj, pointer, key, lo, hi) : fallback;
}

double wind_altitude(const json& obj, const std::string& pointer, std::string_view key) {
  return wind_ranged(obj, pointer, key, kLowestWindAltitudeM, kHighestWindAltitudeM);
}

double wind_speed(const json& obj, const std::string& pointer, std::string_view key) {
  return wind_ranged(obj, pointer, key, -kFastestWindMps, kFastestWindMps);
}

double wind_length(const json& obj, const std::string& pointer, std::string_view key) {
  return wind_ranged(obj, pointer, key, 0.1, 1e6);
}

double wind_speed_or(const json& obj, const std::string& pointer, std::string_view key, double fallback) {
  return wind_ranged_or(obj, pointer, key, fallback, -kFastestWindMps, kFastestWindMps);
}

double wind_length_or(const json& obj, const std::string& pointer, std::string_view key, double fallback) {
  return wind_ranged_or(obj, pointer, key, fallback, 0.1, 1e6);
}

void require_wind_values(const std::vector<double>& values, const std::string& pointer, std::string_view what, double lo,
                         double hi) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!(values[i] >= lo && values[i] <= hi)) {
      in_wind_range(values[i], append_json_pointer(pointer, std::to_string(i)), what, lo, hi);
    }
  }
}

double max_gap(const json& obj, const std::string& pointer) {
  return wind_ranged_or(obj, pointer, "max_gap_m", wind::kDefaultMaxGapM, 0.001, 1e6);
}

double heading(const json& obj, const std::string& pointer) { return wind_ranged(obj, pointer, "heading_deg", -360.0, 360.0); }

// Core builders throw ParameterError naming the parameter ("/amplitude_mps", "/step_m"); point at
// that field when the spec has it, at the spec when the value was a default.
template <typename Build>
auto with_field_pointer(const json& obj, const std::string& pointer, Build&& build) {
  try {
    return build();
  } catch (const wind::WindProfileError& e) {
    invalid_value(pointer, e.what());
  } catch (const ParameterError& e) {
    const std::string name = e.path().empty() ? std::string() : e.path().substr(1);
    invalid_value(!name.empty() && obj.contains(name) ? append_json_pointer(pointer, name) : pointer, e.what());
  } catch (const std::invalid_argument& e) {
    invalid_value(pointer, e.what());
  }
}

// --- tables with units ------------------------------------------------------

// Altitudes from "altitude_m" (metres) or "altitude" with "altitude_unit" ("m", "ft", ...: never
// assumed, since a profile in feet read as metres is 3.3 times too high and gives no other sign);
// `key` is the field used, for pointers.
struct Altitudes {
  std::vector<double> metres;
  std::string key;
};

Altitudes altitudes(const json& j, const std::string& p) {
  const bool in_metres = j.contains("altitude_m");
  if (in_metres && j.contains("altitude")) invalid_value(append_json_pointer(p, "altitude"), "give 'altitude_m' or 'altitude', not both");
  if (in_metres) {
    if (j.contains("altitude_unit")) {
      invalid_value(append_json_pointer(p, "altitude_unit"), "'altitude_unit' goes with 'altitude'; 'altitude_m' is in metres already");
    }
    std::vector<double> metres = wind_numbers(j, p, "altitude_m");
    require_wind_values(metres, append_json_pointer(p, "altitude_m"), "an altitude (m)", kLowestWindAltitudeM,
                        kHighestWindAltitudeM);
    return {std::move(metres), "altitude_m"};
  }
  if (!j.contains("altitude")) invalid_value(append_json_pointer(p, "altitude_m"), "required field 'altitude_m' (or 'altitude' with 'altitude_unit') is missing");
  if (!j.contains("altitude_unit")) {
    invalid_value(append_json_pointer(p, "altitude_unit"),
                  "'altitude_unit' is required with 'altitude' (one of " + altitude_unit_choices() + "), or give 'altitude_m'");
  }
  const json& u = j.at("altitude_unit");
  const auto parsed = u.is_string() ? parse_altitude_unit(u.get<std::string>()) : std::nullopt;
  if (!parsed) invalid_value(append_json_pointer(p, "altitude_unit"), "'altitude_unit' must be one of " + altitude_unit_choices());
  const wind::AltitudeUnit unit = *parsed;
  std::vector<double> values = wind_numbers(j, p, "altitude");
  for (double& h : values) h *= wind::metres_per(unit);
  require_wind_values(values, append_json_pointer(p, "altitude"), "an altitude in metres", kLowestWindAltitudeM,
                      kHighestWindAltitudeM);
  return {std::move(values), "altitude"};
}

// Speeds from `key_mps` (m/s) or `key` with "speed_unit" ("m/s", "kt", "ft/s", "km/h", ...: never
// assumed, a knot read as m/s is a factor 1.94 on the load).
// `key_mps` empty: only `key` exists (the speed of a speed/direction profile).
struct Speeds {
  std::vector<double> mps;
  std::string key;
};

Speeds speeds(const json& j, const std::string& p, const std::string& key_mps, const std::string& key) {
  const bool in_mps = !key_mps.empty() && j.contains(key_mps);
  if (in_mps && j.contains(key)) invalid_value(append_json_pointer(p, key), "give '" + key_mps + "' or '" + key + "', not both");
  if (in_mps) {
    if (j.contains("speed_unit")) {
      invalid_value(append_json_pointer(p, "speed_unit"), "'speed_unit' goes with '" + key + "'; '" + key_mps + "' is in m/s already");
    }
    std::vector<double> mps = wind_numbers(j, p, key_mps);
    require_wind_values(mps, append_json_pointer(p, key_mps), "a wind speed (m/s)", -kFastestWindMps, kFastestWindMps);
    return {std::move(mps), key_mps};
  }
  if (!j.contains(key)) {
    if (key_mps.empty()) invalid_value(append_json_pointer(p, key), "required field '" + key + "' is missing");
    invalid_value(append_json_pointer(p, key_mps), "required field '" + key_mps + "' (or '" + key + "' with 'speed_unit') is missing");
  }
  if (!j.contains("speed_unit")) {
    std::string detail = "'speed_unit' is required with '" + key + "' (one of " + speed_unit_choices() + ")";
    if (!key_mps.empty()) detail += ", or give '" + key_mps + "' in m/s";
    invalid_value(append_json_pointer(p, "speed_unit"), detail);
  }
  const json& u = j.at("speed_unit");
  const auto parsed = u.is_string() ? parse_speed_unit(u.get<std::string>()) : std::nullopt;
  if (!parsed) invalid_value(append_json_pointer(p, "speed_unit"), "'speed_unit' must be one of " + speed_unit_choices());
  const wind::SpeedUnit unit = *parsed;
  std::vector<double> values = wind_numbers(j, p, key);
  for (double& x : values) x *= wind::metres_per_second_per(unit);
  require_wind_values(values, append_json_pointer(p, key), "a wind speed in m/s", -kFastestWindMps, kFastestWindMps);
  return {std::move(values), key};
}

// A WindProfileError names the core's array ("altitude_m", "wind_mps", "u_mps", ...); point at the
// field the request used for it.
template <typename Build>
wind::WindProfile with_element_pointer(const std::string& pointer, const std::map<std::string, std::string>& keys,
                                       Build&& build) {
  try {
    return build();
  } catch (const wind::WindProfileError& e) {
    const auto it = keys.find(e.field());
    const std::string key = it == keys.end() ? e.field() : it->second;
    invalid_value(e.has_index() ? element_pointer(pointer, key, e.index()) : append_json_pointer(pointer, key), e.what());
  } catch (const std::invalid_argument& e) {
    invalid_value(pointer, e.what());
  }
}

wind::WindProfile parse_table(const json& j, const std::string& p) {
  check_known_wind_fields(j, p, {"altitude_m", "altitude", "altitude_unit", "wind_mps", "wind", "speed_unit", "component",
                            "max_gap_m"});
  auto h = altitudes(j, p);
  auto w = speeds(j, p, "wind_mps", "wind");
  const auto component = text_or(j, p, "component", "W-E");
  const double gap = max_gap(j, p);
  return with_element_pointer(p, {{"altitude_m", h.key}, {"wind_mps", w.key}}, [&] {
    return wind::WindProfile(std::move(h.metres), std::move(w.mps), component, gap);
  });
}

wind::WindProfile parse_components(const json& j, const std::string& p) {
  check_known_wind_fields(j, p, {"altitude_m", "altitude", "altitude_unit", "u_mps", "v_mps", "u", "v", "speed_unit",
                            "heading_deg", "max_gap_m"});
  auto h = altitudes(j, p);
  const auto u = speeds(j, p, "u_mps", "u");
  const auto v = speeds(j, p, "v_mps", "v");
  const double heading_deg = heading(j, p);
  const double gap = max_gap(j, p);
  return with_element_pointer(p, {{"altitude_m", h.key}, {"u_mps", u.key}, {"v_mps", v.key}}, [&] {
    return wind::from_components(std::move(h.metres), u.mps, v.mps, heading_deg, gap);
  });
}

// {"speed": [...], "direction_deg": [...], "heading_deg": h}: meteorological "from" directions
// (core/wind/wind_direction.hpp).
wind::WindProfile parse_speed_direction(const json& j, const std::string& p) {
  check_known_wind_fields(j, p, {"altitude_m", "altitude", "altitude_unit", "speed", "speed_unit", "direction_deg",
                            "heading_deg", "max_gap_m"});
  auto h = altitudes(j, p);
  const auto speed = speeds(j, p, "", "speed");
  const auto direction = wind_numbers(j, p, "direction_deg");
  require_wind_values(direction, append_json_pointer(p, "direction_deg"), "a direction (deg)", 0.0, 360.0);
  const double heading_deg = heading(j, p);
  const double gap = max_gap(j, p);
  return with_element_pointer(p, {{"altitude_m", h.key}, {"speed", "speed"}, {"direction_deg", "direction_deg"}}, [&] {
    return wind::from_speed_direction(std::move(h.metres), speed.mps, direction, heading_deg, gap);
  });
}

std::string_view text_field(const json& j, const std::string& p, std::string_view key, std::string_view what) {
  const json& text = FieldReader(j, p).member(key);
  if (!text.is_string()) invalid_value(append_json_pointer(p, key), quoted(key) + " must be a string holding the " + std::string(what));
  return text.get_ref<const std::string&>();
}

// `pointer`: the text's field, for a value out of the physical range.
wind::WindProfile profile_of_table(const WindTextTable& table, const WindTextOptions& options, const std::string& pointer) {
  const WindColumns columns = find_wind_columns(table, options, false);
  std::vector<std::size_t> rows(table.rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = i;
  wind::WindProfile profile = wind_profile_from_rows(table, columns, rows, options);
  for (std::size_t i = 0; i < profile.altitudes_m().size(); ++i) {
    in_wind_range(profile.altitudes_m()[i], pointer, "level " + std::to_string(i + 1) + "'s altitude in metres",
                  kLowestWindAltitudeM, kHighestWindAltitudeM);
    in_wind_range(profile.winds_mps()[i], pointer, "level " + std::to_string(i + 1) + "'s wind in m/s", -kFastestWindMps,
                  kFastestWindMps);
  }
  return profile;
}

// A header naming the columns ("altitude_m,wind_mps", "altitude_ft,speed_kt,direction_deg", ...);
// blank lines and lines starting with '#' anywhere.
wind::WindProfile parse_csv(const json& j, const std::string& p) {
  check_known_wind_fields(j, p, {"csv", "component", "max_gap_m", "heading_deg", "altitude_unit", "speed_unit"});
  const std::string_view text = text_field(j, p, "csv", "CSV text");
  const WindTextOptions options = wind_text_options(j, p);
  return profile_of_table(read_wind_csv_text(text, append_json_pointer(p, "csv")), options, append_json_pointer(p, "csv"));
}

// Radiosonde-style whitespace table (api/inputs/wind_text.hpp).
wind::WindProfile parse_sounding(const json& j, const std::string& p) {
  check_known_wind_fields(j, p, {"sounding", "component", "max_gap_m", "heading_deg", "altitude_unit", "speed_unit"});
  const std::string_view text = text_field(j, p, "sounding", "sounding's text table");
  const WindTextOptions options = wind_text_options(j, p);
  return profile_of_table(read_wind_sounding_text(text, append_json_pointer(p, "sounding")), options,
                          append_json_pointer(p, "sounding"));
}

wind::AltitudeGrid parse_grid(const json& j, const std::string& p) {
  return {wind_altitude(j, p, "from_m"), wind_altitude(j, p, "to_m"), wind_ranged_or(j, p, "step_m", 25.0, 0.01, 1e5)};
}

wind::WindProfile parse_builder(const json& j, const std::string& p) {
  const std::string kind = text_or(j, p, "builder", "");
  if (kind == "sinusoidal") {
    check_known_wind_fields(j, p, {"builder", "steady_mps", "amplitude_mps", "wavelength_m", "start_altitude_m", "cycles",
                              "from_m", "to_m", "step_m"});
    const auto grid = parse_grid(j, p);
    const double steady = wind_speed_or(j, p, "steady_mps", 0.0), amplitude = wind_speed(j, p, "amplitude_mps");
    const double wavelength = wind_length(j, p, "wavelength_m"), start = wind_altitude(j, p, "start_altitude_m");
    const int cycles = wind_integer_or(j, p, "cycles", 1);
    return with_field_pointer(j, p, [&] { return wind::sinusoidal_gust(grid, steady, amplitude, wavelength, start, cycles); });
  }
  if (kind == "one_minus_cosine") {
    check_known_wind_fields(j, p, {"builder", "peak_mps", "length_m", "start_altitude_m", "from_m", "to_m", "step_m"});
    const auto grid = parse_grid(j, p);
    const double peak = wind_speed(j, p, "peak_mps"), length = wind_length(j, p, "length_m");
    const double start = wind_altitude(j, p, "start_altitude_m");
    return with_field_pointer(j, p, [&] { return wind::one_minus_cosine_gust(grid, peak, length, start); });
  }
  if (kind == "quasi_square_wave") {
    check_known_wind_fields(j, p, {"builder", "amplitude_mps", "wavelength_m", "start_altitude_m", "cycles",
                              "ramp_fraction", "from_m", "to_m", "step_m"});
    const auto grid = parse_grid(j, p);
    const double amplitude = wind_speed_or(j, p, "amplitude_mps", 9.0), wavelength = wind_length(j, p, "wavelength_m");
    const double start = wind_altitude(j, p, "start_altitude_m"), ramp = FieldReader(j, p).number_or("ramp_fraction", 0.1);
    const int cycles = wind_integer_or(j, p, "cycles", 1);
    return with_field_pointer(
        j, p, [&] { return wind::quasi_square_wave_gust(grid, amplitude, wavelength, start, cycles, ramp); });
  }
  if (kind == "step") {
    check_known_wind_fields(j, p, {"builder", "magnitude_mps", "start_altitude_m", "from_m", "to_m", "step_m"});
    const auto grid = parse_grid(j, p);
    const double magnitude = wind_speed(j, p, "magnitude_mps"), start = wind_altitude(j, p, "start_altitude_m");
    return with_field_pointer(j, p, [&] { return wind::step_wind(grid, magnitude, start); });
  }
  invalid_value(append_json_pointer(p, "builder"), "unknown builder '" + kind + "' (known: sinusoidal, one_minus_cosine, quasi_square_wave, step)");
}

wind::SpectralWindModel read_spectral_model(const json& j, const std::string& p) {
  check_known_wind_fields(j, p, {"model"});
  const std::string mp = append_json_pointer(p, "model");
  const json& given = FieldReader(j, p).member("model");
  if (!given.is_object()) invalid_value(mp, "'model' must be an object of spectral-model parameters");
  const json m = expand_spectral_model(given, mp);
  check_known_wind_fields(m, mp, {"seed", "from_m", "to_m", "step_m", "component", "peak_mps", "peak_altitude_m",
                             "background_mps", "width_below_m", "width_above_m", "rms_mps", "longest_wavelength_m",
                             "transition_wavelength_m", "shortest_wavelength_m", "components",
                             "max_realization_shift_m", "structure_exponent", "shear_rms_mps", "shear_interval_m"});
  // The calibrated form's amplitude has no published value to default to
  // (docs/physics/wind-shear-calibration.md): it must be given, and only one amplitude may be.
  if (m.contains("shear_rms_mps") && m.contains("rms_mps")) {
    invalid_value(append_json_pointer(mp, "rms_mps"), "give 'shear_rms_mps' or 'rms_mps', not both (each sets the structure's amplitude)");
  }
  if (m.contains("structure_exponent") && !m.contains("shear_rms_mps")) {
    invalid_value(append_json_pointer(mp, "shear_rms_mps"),
                  "'shear_rms_mps' is required with 'structure_exponent': the ensemble rms wind change over "
                  "'shear_interval_m' (default 1000 m), in m/s; no published value is built in "
                  "(docs/physics/wind-shear-calibration.md)");
  }
  const json& seed = FieldReader(m, mp).member("seed");
  if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<std::int64_t>() >= 0)) {
    invalid_value(append_json_pointer(mp, "seed"), "'seed' must be a non-negative integer");
  }
  wind::SpectralWindModel model;
  model.seed = seed.get<std::uint64_t>();
  model.grid = parse_grid(m, mp);
  model.component = text_or(m, mp, "component", "W-E");
  model.jet.peak_mps = wind_speed(m, mp, "peak_mps");
  model.jet.peak_altitude_m = wind_altitude(m, mp, "peak_altitude_m");
  model.jet.background_mps = wind_speed_or(m, mp, "background_mps", model.jet.background_mps);
  model.jet.width_below_m = wind_length_or(m, mp, "width_below_m", model.jet.width_below_m);
  model.jet.width_above_m = wind_length_or(m, mp, "width_above_m", model.jet.width_above_m);
  auto& s = model.spectrum;
  s.rms_mps = wind_ranged_or(m, mp, "rms_mps", s.rms_mps, 0.0, 100.0);
  s.longest_wavelength_m = wind_length_or(m, mp, "longest_wavelength_m", s.longest_wavelength_m);
  s.transition_wavelength_m = wind_length_or(m, mp, "transition_wavelength_m", s.transition_wavelength_m);
  s.shortest_wavelength_m = wind_length_or(m, mp, "shortest_wavelength_m", s.shortest_wavelength_m);
  s.components = wind_integer_or(m, mp, "components", s.components);
  model.max_realization_shift_m =
      wind_ranged_or(m, mp, "max_realization_shift_m", model.max_realization_shift_m, 0.0, 1e12);
  s.structure_exponent = FieldReader(m, mp).number_or("structure_exponent", s.structure_exponent);
  s.shear_rms_mps = wind_ranged_or(m, mp, "shear_rms_mps", s.shear_rms_mps, 0.0, 100.0);
  if (m.contains("shear_rms_mps") && !(s.shear_rms_mps > 0.0)) {
    invalid_value(append_json_pointer(mp, "shear_rms_mps"), "'shear_rms_mps' must be > 0");
  }
  s.shear_interval_m = wind_ranged_or(m, mp, "shear_interval_m", s.shear_interval_m, 0.1, 1e6);
  with_field_pointer(m, mp, [&] { wind::validate_spectral_wind_model(model); });
  return model;
}

wind::WindProfile parse_model(const json& j, const std::string& p) {
  const wind::SpectralWindModel model = read_spectral_model(j, p);
  const std::string mp = append_json_pointer(p, "model");
  return with_field_pointer(j.at("model"), mp, [&] { return wind::spectral_wind_profile(model); });
}

struct WindCatalogEntry {
  json document;
  std::shared_ptr<const wind::WindProfile> profile;
};

std::pair<std::string, WindCatalogEntry> read_catalog_wind(std::string_view resource_name) {
  auto doc = read_embedded_json(*resource(resource_name));
  std::string name = doc.value("name", std::string());
  if (name.empty()) {
    // The file's stem, for a document that does not name itself.
    name = std::string(resource_name.substr(kCatalogPrefix.size()));
    name = name.substr(0, name.rfind(".json"));
  }
  // A generator model (its amplitude a required input) is a document, not a profile.
  std::shared_ptr<const wind::WindProfile> profile;
  if (!doc.contains("generator_model")) profile = std::make_shared<const wind::WindProfile>(parse_wind(doc, ""));
  return {std::move(name), WindCatalogEntry{std::move(doc), std::move(profile)}};
}

// A builder wind may name another catalog wind: its reading looks that one up (recursive lock).
using WindCatalog = LazyCatalog<WindCatalogEntry, std::recursive_mutex>;

WindCatalog& wind_catalog() {
  static WindCatalog catalog(kCatalogPrefix, &read_catalog_wind);
  return catalog;
}

std::string catalog_list() {
  std::string names;
  for (const std::string& name : wind_catalog().names()) names += (names.empty() ? "" : ", ") + name;
  return names;
}

}  // namespace

wind::WindProfile parse_wind(const json& spec, const std::string& pointer) {
  if (spec.is_string()) return *resolve_wind(spec, pointer);
  if (!spec.is_object()) {
    invalid_value(pointer,
            "a wind is a catalog name or an object (a table, speed/direction, u/v components, CSV or sounding text, "
            "a builder or a model)");
  }
  if (spec.contains("builder")) return parse_builder(spec, pointer);
  if (spec.contains("csv")) return parse_csv(spec, pointer);
  if (spec.contains("sounding")) return parse_sounding(spec, pointer);
  if (spec.contains("model")) return parse_model(spec, pointer);
  if (spec.contains("speed") || spec.contains("direction_deg")) return parse_speed_direction(spec, pointer);
  if (spec.contains("u_mps") || spec.contains("v_mps") || spec.contains("u") || spec.contains("v") ||
      spec.contains("heading_deg")) {
    return parse_components(spec, pointer);
  }
  if (spec.contains("altitude_m") || spec.contains("wind_mps") || spec.contains("altitude") || spec.contains("wind")) {
    return parse_table(spec, pointer);
  }
  invalid_value(pointer,
          "a wind object needs one of: altitude_m + wind_mps (a table), altitude_m + speed + direction_deg + "
          "heading_deg, altitude_m + u_mps + v_mps + heading_deg, csv, sounding, builder, or model");
}

WindOutline outline_wind(const json& spec, const std::string& pointer) {
  WindOutline outline;
  if (spec.is_object() && spec.contains("model") && !spec.contains("builder") && !spec.contains("csv") &&
      !spec.contains("sounding")) {
    const wind::SpectralWindModel model = read_spectral_model(spec, pointer);
    const wind::SpectralWindCost cost = wind::spectral_wind_cost(model);
    outline.min_altitude_m = model.grid.from_m;
    outline.max_altitude_m = model.grid.to_m;
    // About 2 ns per sinusoid update (100,000 components on 20,001 points: 3.8 s), taken as 4.
    outline.work = 0.004 * cost.sinusoid_updates + 0.002 * cost.peak_checks;
    outline.memory_bytes = 8.0 * cost.doubles;
    const double n = (model.grid.to_m - model.grid.from_m) / model.grid.step_m + 1.0;
    const double shifts = model.max_realization_shift_m / model.grid.step_m;
    const bool shifts_dominate = shifts > n;
    outline.work_field = outline.memory_field = shifts_dominate ? "max_realization_shift_m" : "components";
    return outline;
  }
  outline.profile = resolve_wind(spec, pointer);
  outline.min_altitude_m = outline.profile->min_altitude_m();
  outline.max_altitude_m = outline.profile->max_altitude_m();
  return outline;
}

std::shared_ptr<const wind::WindProfile> resolve_wind(const json& spec, const std::string& pointer) {
  if (!spec.is_string()) return std::make_shared<const wind::WindProfile>(parse_wind(spec, pointer));
  const auto& name = spec.get_ref<const std::string&>();
  auto profile = catalog_wind(name);
  if (!profile && catalog_wind_document(name) != nullptr) {
    invalid_value(pointer, "'" + name + "' is a generator model whose amplitude is a required input: use {\"model\": "
                           "{\"base\": \"" + name + "\", \"seed\": <n>, \"shear_rms_mps\": <m/s>}} "
                           "(docs/physics/wind-shear-calibration.md)");
  }
  if (!profile) {
    throw_problem("unknown-wind", "no catalog wind profile named '" + name + "'; known: " + catalog_list(), pointer);
  }
  return profile;
}

std::vector<std::string> catalog_wind_names() { return wind_catalog().names(); }

const json* catalog_wind_document(std::string_view name) {
  const WindCatalogEntry* entry = wind_catalog().find(name);
  return entry == nullptr ? nullptr : &entry->document;
}

std::shared_ptr<const wind::WindProfile> catalog_wind(std::string_view name) {
  const WindCatalogEntry* entry = wind_catalog().find(name);
  return entry == nullptr ? nullptr : entry->profile;
}

json expand_spectral_model(const json& model, const std::string& pointer) {
  if (!model.is_object() || !model.contains("base")) return model;
  const std::string bp = append_json_pointer(pointer, "base");
  const json& base = model.at("base");
  if (!base.is_string()) invalid_value(bp, "'base' must be the name of a catalog wind with a spectral model");
  const json* doc = catalog_wind_document(base.get<std::string>());
  const json* parameters = nullptr;
  if (doc != nullptr) {
    if (doc->contains("generator_model")) parameters = &doc->at("generator_model");
    else if (doc->contains("model")) parameters = &doc->at("model");
  }
  if (parameters == nullptr) {
    throw_problem("unknown-wind", "no catalog wind with a spectral model named " + base.dump() + "; known: " + catalog_list(), bp);
  }
  json out = *parameters;
  for (const auto& [key, value] : model.items()) {
    if (key != "base") out[key] = value;
  }
  return out;
}

json wind_profile_json(const wind::WindProfile& profile) {
  return {{"component", profile.component()}, {"altitude_m", profile.altitudes_m()}, {"wind_mps", profile.winds_mps()}};
}

}  // namespace aeroresp::api
