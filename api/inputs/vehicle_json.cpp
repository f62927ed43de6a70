#include "api/inputs/vehicle_json.hpp"
#include "api/inputs/embedded_json.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>

#include "api/inputs/field_reader.hpp"
#include "api/inputs/lazy_catalog.hpp"
#include "api/validation/problem.hpp"
#include "api/validation/problem_types.hpp"
#include "api/resources.hpp"
#include "core/atmosphere/us_standard_atmosphere_1976.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

// Shorthands for FieldReader(obj, pointer): the one reader of fields, with the bands' rules on top.
const json& member(const json& obj, const std::string& pointer, std::string_view key) {
  return FieldReader(obj, pointer).member(key);
}

// j[key] when given, else an empty array; 422 at `pointer` (j's key) when it is not an array.
const json& optional_array_member(const json& j, const std::string& pointer, const char* key) {
  static const json empty = json::array();
  const json& list = j.contains(key) ? j.at(key) : empty;
  if (!list.is_array()) invalid_value(pointer, std::string("'") + key + "' must be an array");
  return list;
}

double number(const json& obj, const std::string& pointer, std::string_view key) {
  return FieldReader(obj, pointer).number(key);
}

double number_or(const json& obj, const std::string& pointer, std::string_view key, double fallback) {
  return FieldReader(obj, pointer).number_or(key, fallback);
}

std::vector<double> numbers(const json& obj, const std::string& pointer, std::string_view key) {
  return FieldReader(obj, pointer).numbers(key);
}

// The relations between fields a schema cannot state (docs/reliability.md, "Field ranges").
void require_on_body(double x, const std::string& pointer, const geometry::BodyOfRevolution& body, std::string_view what) {
  if (x < 0.0 || x > body.length_m()) {
    std::ostringstream detail;
    detail << what << " must lie on the body (0 to L = " << body.length_m() << " m), not at " << x << " m";
    invalid_value(pointer, detail.str());
  }
}

// Stations that must increase strictly: the first one that does not is named by its element.
void require_increasing(const std::vector<double>& xs, const std::string& pointer, std::string_view what) {
  for (std::size_t i = 1; i < xs.size(); ++i) {
    if (!(xs[i] > xs[i - 1])) {
      invalid_value(append_json_pointer(pointer, std::to_string(i)),
                    std::string(what) + " must increase strictly (element " + std::to_string(i) + " is not above element " +
                        std::to_string(i - 1) + ")");
    }
  }
}

// Inline vehicles are typed by hand: a misspelt optional field must not fall back silently.
void check_known_fields(const json& obj, const std::string& pointer, std::initializer_list<std::string_view> known) {
  if (!obj.is_object()) invalid_value(pointer, "expected an object");
  for (const auto& [key, value] : obj.items()) {
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::string list;
      for (auto k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      invalid_value(append_json_pointer(pointer, key), "unknown field '" + key + "' (known: " + list + ")");
    }
  }
}

// Core constructors throw ParameterError (its path under the object they read) or
// std::invalid_argument; give either the pointer of that object.
template <typename F>
auto with_pointer(const std::string& pointer, F&& build) {
  try {
    return build();
  } catch (const ParameterError& e) {
    rethrow_parameter_error(e, pointer);
  } catch (const std::invalid_argument& e) {
    invalid_value(pointer, e.what());
  }
}

// Time, flight condition, mass properties, thrust and stations of a band. Their rules are the
// core's (VehicleBand::validate_flight_state, checked by parse_band).
void parse_flight_state(const json& j, const std::string& p, vehicle::VehicleBand& b) {
  b.flight_time_s = number(j, p, "flight_time_s");
  b.valid_from_s = number_or(j, p, "valid_from_s", b.flight_time_s - 5.0);
  b.valid_to_s = number_or(j, p, "valid_to_s", b.flight_time_s + 5.0);
  b.altitude_m = number_or(j, p, "altitude_m", 0.0);
  b.mach = number(j, p, "mach");
  // Velocity and dynamic pressure follow from altitude and Mach (US 1976) when not given; a
  // negative altitude is left to the band's rule, which names it.
  if ((!j.contains("velocity_mps") || !j.contains("dynamic_pressure_pa")) && b.altitude_m >= 0.0) {
    if (!j.contains("altitude_m")) {
      invalid_value(append_json_pointer(p, "altitude_m"), "give altitude_m, or both velocity_mps and dynamic_pressure_pa");
    }
    const auto air = with_pointer(append_json_pointer(p, "altitude_m"), [&] {
      try {
        return atmosphere::us_standard_atmosphere_1976(b.altitude_m);
      } catch (const std::out_of_range& e) {
        throw std::invalid_argument(e.what());
      }
    });
    b.velocity_mps = number_or(j, p, "velocity_mps", b.mach * air.speed_of_sound_mps);
    b.dynamic_pressure_pa = number_or(j, p, "dynamic_pressure_pa", 0.5 * air.density_kgpm3 * b.velocity_mps * b.velocity_mps);
  } else if (j.contains("velocity_mps") && j.contains("dynamic_pressure_pa")) {
    b.velocity_mps = number(j, p, "velocity_mps");
    b.dynamic_pressure_pa = number(j, p, "dynamic_pressure_pa");
  }
  b.mass_kg = number(j, p, "mass_kg");
  b.pitch_inertia_kgm2 = number(j, p, "pitch_inertia_kgm2");
  b.cg_station_m = number(j, p, "cg_station_m");
  b.thrust_n = number_or(j, p, "thrust_n", 0.0);
  b.swivel_thrust_fraction = number_or(j, p, "swivel_thrust_fraction", 0.8);
  b.gimbal_station_m = number(j, p, "gimbal_station_m");
  b.gravity_mps2 = number_or(j, p, "gravity_mps2", 9.80665);
}

// The band's bending modes: frequency, damping, generalized mass, shape and, optionally, the
// bending moment per unit of generalized coordinate.
std::vector<vehicle::BendingMode> parse_bending_modes(const json& j, const std::string& p, double gimbal_station_m) {
  std::vector<vehicle::BendingMode> out;
  const std::string bp = append_json_pointer(p, "bending_modes");
  const json& modes = optional_array_member(j, bp, "bending_modes");
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const std::string mp = append_json_pointer(bp, std::to_string(i));
    check_known_fields(modes[i], mp, {"frequency_hz", "damping_ratio", "generalized_mass_kg", "shape", "bending_moment"});
    vehicle::BendingMode m;
    m.frequency_hz = number(modes[i], mp, "frequency_hz");
    m.damping_ratio = number_or(modes[i], mp, "damping_ratio", 0.0);
    m.generalized_mass_kg = number(modes[i], mp, "generalized_mass_kg");
    const std::string sp = append_json_pointer(mp, "shape");
    const auto& shape = member(modes[i], mp, "shape");
    auto xs = numbers(shape, sp, "stations_m");
    auto ys = numbers(shape, sp, "deflections");
    require_increasing(xs, append_json_pointer(sp, "stations_m"), "a mode shape's stations");
    m.shape = with_pointer(sp, [&] { return geometry::ModeShape(xs, ys, gimbal_station_m); });
    if (modes[i].contains("bending_moment")) {
      const std::string mmp = append_json_pointer(mp, "bending_moment");
      const auto& moment = member(modes[i], mp, "bending_moment");
      check_known_fields(moment, mmp, {"stations_m", "moment_nm"});
      auto mx = numbers(moment, mmp, "stations_m");
      auto my = numbers(moment, mmp, "moment_nm");
      require_increasing(mx, append_json_pointer(mmp, "stations_m"), "a moment table's stations");
      if (mx.size() != my.size()) invalid_value(append_json_pointer(mmp, "moment_nm"), "needs one moment per station");
      m.bending_moment_nm = with_pointer(mmp, [&] { return numerics::CubicSpline(mx, my); });
    }
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<vehicle::SloshMode> parse_slosh_modes(const json& j, const std::string& p, const geometry::BodyOfRevolution& body) {
  std::vector<vehicle::SloshMode> out;
  const std::string slp = append_json_pointer(p, "slosh_modes");
  const json& slosh = optional_array_member(j, slp, "slosh_modes");
  for (std::size_t i = 0; i < slosh.size(); ++i) {
    const std::string sp = append_json_pointer(slp, std::to_string(i));
    check_known_fields(slosh[i], sp, {"mass_kg", "station_m", "frequency_hz", "damping_ratio", "tank"});
    out.push_back({number(slosh[i], sp, "mass_kg"), number(slosh[i], sp, "station_m"), number(slosh[i], sp, "frequency_hz"),
                   number_or(slosh[i], sp, "damping_ratio", 0.0)});
  }
  return out;
}

// The autopilot: gains a0, a1, b0, the filter coefficients abar_0..6 and the sensor stations.
void parse_control(const json& j, const std::string& p, const geometry::BodyOfRevolution& body, vehicle::VehicleBand& b) {
  const std::string cp = append_json_pointer(p, "control");
  const auto& c = j.at("control");
  check_known_fields(c, cp, {"a0", "a1_s", "b0", "abar", "attitude_sensor_station_m", "flow_sensor_station_m"});
  b.control.a0 = number(c, cp, "a0");
  b.control.a1 = number(c, cp, "a1_s");
  b.control.b0 = number_or(c, cp, "b0", 0.0);
  const auto abar = numbers(c, cp, "abar");
  if (abar.size() != 7) invalid_value(append_json_pointer(cp, "abar"), "'abar' holds the seven coefficients abar_0..abar_6");
  std::copy(abar.begin(), abar.end(), b.control.abar.begin());
  // The actuator and filter polynomial abar_0 + ... + abar_6 s^6 (CR-326 I-7): sixth order
  // when there is one, of a time scale T = (abar_6/abar_0)^(1/6) the equations are scaled by
  // (0.026 s in the catalog); an actuator faster than 0.1 ms or slower than 100 s is a slip.
  const std::string ap = append_json_pointer(cp, "abar");
  for (std::size_t k = 0; k < abar.size(); ++k) {
    if (abar[k] < 0.0) invalid_value(append_json_pointer(ap, std::to_string(k)), "the coefficients abar_k must be >= 0");
  }
  if (std::any_of(abar.begin(), abar.end(), [](double a) { return a != 0.0; })) {
    if (!(abar[0] > 0.0)) invalid_value(append_json_pointer(ap, "0"), "abar_0 must be > 0 (the polynomial's constant term)");
    if (!(abar[6] > 0.0)) invalid_value(append_json_pointer(ap, "6"), "abar_6 must be > 0: the control law is sixth order (CR-326 I-7)");
    const double time_scale_s = std::pow(abar[6] / abar[0], 1.0 / 6.0);
    if (!(time_scale_s >= 1e-4 && time_scale_s <= 100.0)) {
      std::ostringstream detail;
      detail << "the actuator's time scale (abar_6/abar_0)^(1/6) is " << time_scale_s << " s; it must be 1e-4..100 s";
      invalid_value(append_json_pointer(ap, "6"), detail.str());
    }
  }
  b.control.attitude_sensor_station_m = number(c, cp, "attitude_sensor_station_m");
  b.control.flow_sensor_station_m = number(c, cp, "flow_sensor_station_m");
  require_on_body(b.control.attitude_sensor_station_m, append_json_pointer(cp, "attitude_sensor_station_m"), body,
                  "the attitude sensor");
  require_on_body(b.control.flow_sensor_station_m, append_json_pointer(cp, "flow_sensor_station_m"), body,
                  "the flow-angle sensor");
}

// The swivelled engine's inertia and its actuator compliance.
void parse_engine(const json& j, const std::string& p, vehicle::VehicleBand& b) {
  const std::string ep = append_json_pointer(p, "engine");
  const auto& e = j.at("engine");
  check_known_fields(e, ep, {"mass_kg", "first_moment_kgm", "inertia_kgm2", "compliance_stiffness_nm_per_rad",
                             "compliance_damping_nms_per_rad"});
  b.engine.mass_kg = number_or(e, ep, "mass_kg", 0.0);
  b.engine.first_moment_kgm = number_or(e, ep, "first_moment_kgm", 0.0);
  b.engine.inertia_kgm2 = number_or(e, ep, "inertia_kgm2", 0.0);
  if (e.contains("compliance_stiffness_nm_per_rad")) {
    b.engine.compliance_stiffness_nm_per_rad = number(e, ep, "compliance_stiffness_nm_per_rad");
  }
  b.engine.compliance_damping_nms_per_rad = number_or(e, ep, "compliance_damping_nms_per_rad", 0.0);
}

vehicle::VehicleBand parse_band(const json& j, const std::string& p, const geometry::BodyOfRevolution& body) {
  check_known_fields(j, p,
                     {"flight_time_s", "valid_from_s", "valid_to_s", "altitude_m", "mach", "velocity_mps",
                      "dynamic_pressure_pa", "density_kgpm3", "speed_of_sound_mps", "mass_kg", "pitch_inertia_kgm2",
                      "cg_station_m", "thrust_n", "swivel_thrust_fraction", "gimbal_station_m", "gravity_mps2",
                      "axial_acceleration_mps2", "bending_modes", "slosh_modes", "control", "engine", "rk4_schedule",
                      "wind_window", "notes"});
  vehicle::VehicleBand b;
  parse_flight_state(j, p, b);
  // The gimbal must be on the body before the mode shapes are normalised there.
  with_parameter_pointer(p, [&] { b.validate_flight_state(body.length_m()); });
  b.bending_modes = parse_bending_modes(j, p, b.gimbal_station_m);
  b.slosh_modes = parse_slosh_modes(j, p, body);
  if (j.contains("control")) parse_control(j, p, body, b);
  if (j.contains("engine")) parse_engine(j, p, b);
  if (j.contains("rk4_schedule")) {
    const std::string rp = append_json_pointer(p, "rk4_schedule");
    const auto& r = j.at("rk4_schedule");
    b.rk4_schedule = {number(r, rp, "dt1_s"), number(r, rp, "t1_s"), number(r, rp, "dt2_s"), number(r, rp, "t2_s"),
                      number(r, rp, "dt3_s")};
  }
  if (j.contains("wind_window")) {
    const std::string wp = append_json_pointer(p, "wind_window");
    const auto& w = j.at("wind_window");
    b.wind_window = vehicle::WindWindow{number(w, wp, "from_s"), number(w, wp, "to_s"), number(w, wp, "altitude_from_m"),
                                        number(w, wp, "altitude_to_m"), number(w, wp, "response_increment_m")};
  }
  with_parameter_pointer(p, [&] { b.validate(body.length_m()); });
  return b;
}

// The vehicle without its bands: name, description, body and named stations.
vehicle::Vehicle parse_vehicle_head(const json& j, const std::string& p) {
  if (!j.is_object()) invalid_value(p, "a vehicle is a catalog name or an object");
  check_known_fields(j, p, {"name", "description", "sources", "body", "bands", "notes", "stations"});
  vehicle::Vehicle v;
  // json::value would throw a type_error (a 500) for a number here: say which field instead.
  for (const char* field : {"name", "description"}) {
    if (j.contains(field) && !j.at(field).is_string()) invalid_value(append_json_pointer(p, field), "must be a string");
  }
  v.name = j.value("name", std::string("inline"));
  v.description = j.value("description", std::string());
  const std::string body_p = append_json_pointer(p, "body");
  const auto& body = member(j, p, "body");
  auto stations = numbers(body, body_p, "stations_m");
  auto radii = numbers(body, body_p, "radii_m");
  require_increasing(stations, append_json_pointer(body_p, "stations_m"), "the body's stations");
  v.body = with_pointer(body_p, [&] { return geometry::BodyOfRevolution(stations, radii); });
  // Named load stations: coordinates lateral_acceleration@<name>, bending_moment@<name>.
  const std::string st_p = append_json_pointer(p, "stations");
  const json& named = optional_array_member(j, st_p, "stations");
  for (std::size_t i = 0; i < named.size(); ++i) {
    const std::string sp = append_json_pointer(st_p, std::to_string(i));
    if (!named[i].is_object()) invalid_value(sp, "a station is an object {name, station_m}");
    check_known_fields(named[i], sp, {"name", "station_m", "description", "source"});
    const auto& name = member(named[i], sp, "name");
    if (!name.is_string()) invalid_value(append_json_pointer(sp, "name"), "a station's name is a string of 1-64 characters");
    v.stations.push_back({name.get<std::string>(), number(named[i], sp, "station_m")});
    // The station's rules are the core's (vehicle::validate_station).
    with_parameter_pointer(sp, [&] { vehicle::validate_station(v.stations, i, v.body.length_m()); });
  }
  return v;
}

// A catalog vehicle read as the jobs ask for it. Its 133 kB document is skimmed first (the
// name, each band's text and flight time); a job that runs named bands gets a vehicle of those
// bands alone, each band parsed once from its own text (a process that runs one band of eight
// reads an eighth of the numbers), or copied from the whole vehicle once that has been read (a
// server's worker reads it before its first job). The whole vehicle and the document are read
// when asked for. A band parses to the same values from its own text as from the document's,
// and carries its document pointer ("/bands/<i>") for errors. Thread-safe.
class CatalogVehicle {
 public:
  explicit CatalogVehicle(std::string_view text) : text_(text) {
    for (const EmbeddedMember& m : embedded_object_members(text_, "bands", band_text_)) {
      if (m.name == "name") name_ = read_embedded_json(m.value).get<std::string>();
      if (m.name == "bands" && bands_text_.empty() && m.value.front() == '[') bands_text_ = m.value;  // the elements' array
    }
    for (const std::string_view band : band_text_) {
      double t = kNaN;
      if (const auto time = embedded_object_member(band, "flight_time_s")) {
        const json value = read_embedded_json(*time);
        if (value.is_number()) t = value.get<double>();
      }
      band_time_.push_back(t);
    }
    bands_.resize(band_text_.size());
  }

  const std::string& name() const { return name_; }

  std::shared_ptr<const vehicle::Vehicle> whole() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!whole_) {
      // Parsed from the document itself, as an inline vehicle would be.
      whole_ = std::make_shared<vehicle::Vehicle>(parse_vehicle(document_locked(), ""));
    }
    return whole_;
  }

  // The vehicle with the bands at these flight times, in the document's order; the whole
  // vehicle when a time is no band's (so that its problem lists every band).
  std::shared_ptr<const vehicle::Vehicle> with_bands(const std::vector<double>& flight_times_s) {
    std::vector<bool> used(band_text_.size(), false);
    for (const double t : flight_times_s) {
      std::size_t i = 0;
      while (i < band_time_.size() && !(std::abs(band_time_[i] - t) < 1e-9)) ++i;  // as Vehicle::band_at
      if (i == band_time_.size()) return whole();
      used[i] = true;
    }
    const std::lock_guard<std::mutex> lock(mutex_);
    auto v = std::make_shared<vehicle::Vehicle>(head_locked());
    for (std::size_t i = 0; i < used.size(); ++i) {
      if (!used[i]) continue;
      if (whole_) {  // the same numbers, already parsed
        v->bands.push_back(whole_->bands[i]);
        continue;
      }
      if (!bands_[i]) {
        bands_[i] = parse_band(read_embedded_json(band_text_[i]), "/bands/" + std::to_string(i), v->body);
      }
      v->bands.push_back(*bands_[i]);
    }
    return v;
  }

  const json& document() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return document_locked();
  }

 private:
  const json& document_locked() {
    if (!document_) document_ = read_embedded_json(text_);
    return *document_;
  }
  // The vehicle without bands: the document's text with its bands left out.
  const vehicle::Vehicle& head_locked() {
    if (!head_) {
      const auto from = static_cast<std::size_t>(bands_text_.data() - text_.data());
      const std::string without_bands =
          std::string(text_.substr(0, from)) + "[]" + std::string(text_.substr(from + bands_text_.size()));
      head_ = parse_vehicle_head(read_embedded_json(without_bands), "");
    }
    return *head_;
  }

  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const std::string_view text_;
  std::string name_;
  std::string_view bands_text_;
  std::vector<std::string_view> band_text_;
  std::vector<double> band_time_;
  std::mutex mutex_;
  std::optional<json> document_;
  std::optional<vehicle::Vehicle> head_;
  std::vector<std::optional<vehicle::VehicleBand>> bands_;
  std::shared_ptr<const vehicle::Vehicle> whole_;
};

struct CatalogEntry {
  std::unique_ptr<CatalogVehicle> vehicle;  // a mutex inside: the catalog's map node holds it in place
};

constexpr std::string_view kVehicleCatalogPrefix = "api/catalog/vehicles/";

std::pair<std::string, CatalogEntry> read_catalog_vehicle(std::string_view resource_name) {
  auto v = std::make_unique<CatalogVehicle>(*resource(resource_name));
  std::string name = v->name();
  return {std::move(name), CatalogEntry{std::move(v)}};
}

LazyCatalog<CatalogEntry>& catalog() {
  // Made on first use and never destroyed: freeing the parsed vehicles at exit would only cost
  // the process time (and no thread can find it gone while it ends).
  static LazyCatalog<CatalogEntry>* const entries = new LazyCatalog<CatalogEntry>(kVehicleCatalogPrefix, &read_catalog_vehicle);
  return *entries;
}

// The flight times job[field] names: one number, or an array of numbers; none otherwise.
std::optional<std::vector<double>> named_flight_times(const json& job, std::string_view field) {
  if (field.empty()) return std::nullopt;
  const auto it = job.find(field);
  if (it == job.end()) return std::nullopt;
  if (it->is_number()) return std::vector<double>{it->get<double>()};
  if (!it->is_array() || it->empty()) return std::nullopt;
  std::vector<double> times;
  for (const json& t : *it) {
    if (!t.is_number()) return std::nullopt;
    times.push_back(t.get<double>());
  }
  return times;
}

}  // namespace

vehicle::Vehicle parse_vehicle(const json& j, const std::string& p) {
  vehicle::Vehicle v = parse_vehicle_head(j, p);
  const std::string bands_p = append_json_pointer(p, "bands");
  const auto& bands = member(j, p, "bands");
  if (!bands.is_array() || bands.empty()) invalid_value(bands_p, "'bands' must be a non-empty array");
  for (std::size_t i = 0; i < bands.size(); ++i) {
    v.bands.push_back(parse_band(bands[i], append_json_pointer(bands_p, std::to_string(i)), v.body));
  }
  return v;
}

std::vector<std::string> catalog_vehicle_names() { return catalog().names(); }

std::shared_ptr<const vehicle::Vehicle> catalog_vehicle(std::string_view name) {
  const CatalogEntry* entry = catalog().find(name);
  return entry == nullptr ? nullptr : entry->vehicle->whole();
}

const json* catalog_vehicle_document(std::string_view name) {
  const CatalogEntry* entry = catalog().find(name);
  return entry == nullptr ? nullptr : &entry->vehicle->document();
}

std::shared_ptr<const vehicle::Vehicle> resolve_job_vehicle(const json& job, std::string_view band_field) {
  const auto& v = job.at("vehicle");
  if (v.is_string()) {
    const CatalogEntry* entry = catalog().find(v.get<std::string>());
    std::shared_ptr<const vehicle::Vehicle> found;
    if (entry != nullptr) {
      const auto times = named_flight_times(job, band_field);
      found = times ? entry->vehicle->with_bands(*times) : entry->vehicle->whole();
    }
    if (!found) {
      std::ostringstream names;
      for (const auto& n : catalog_vehicle_names()) names << (names.tellp() > 0 ? ", " : "") << n;
      throw_problem("unknown-vehicle", "no catalog vehicle named '" + v.get<std::string>() + "' (known: " + names.str() + ")", "/vehicle");
    }
    return found;
  }
  return std::make_shared<vehicle::Vehicle>(parse_vehicle(v, "/vehicle"));
}

const vehicle::VehicleBand& resolve_band(const vehicle::Vehicle& v, const json& job, std::string_view field) {
  return resolve_band_at(v, job.at(std::string(field)).get<double>(), "/" + std::string(field));
}

const vehicle::VehicleBand& resolve_band_at(const vehicle::Vehicle& v, double t, const std::string& pointer) {
  if (const auto* band = v.band_at(t)) return *band;
  std::ostringstream times;
  for (const auto& b : v.bands) times << (times.tellp() > 0 ? ", " : "") << b.flight_time_s;
  std::ostringstream asked;
  asked << t;
  throw_problem("unknown-band", "vehicle '" + v.name + "' has no band at flight time " + asked.str() + " s (bands: " + times.str() + " s)",
                pointer);
}

}  // namespace aeroresp::api
