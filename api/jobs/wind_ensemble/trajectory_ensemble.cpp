#include "api/jobs/wind_ensemble/trajectory_ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "api/inputs/extremes_json.hpp"
#include "api/inputs/field_reader.hpp"
#include "api/inputs/representations_json.hpp"
#include "api/jobs/trajectory_response/trajectory_response_job.hpp"
#include "api/jobs/wind_ensemble/ensemble_winds.hpp"
#include "api/jobs/wind_ensemble/wind_ensemble_job.hpp"
#include "api/validation/problem.hpp"
#include "api/validation/problem_types.hpp"
#include "api/jobs/result_warnings.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "core/dynamics/equations_of_motion.hpp"
#include "core/parameter_error.hpp"
#include "core/response/output_coordinates.hpp"
#include "core/response/trajectory_response.hpp"
#include "core/statistics/ensemble_statistics.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

// A maximum this soon after the start may be the start's transient (as trajectory_response
// warns: the wind is switched on at the start altitude).
constexpr double kEnvelopeStartTransientS = 20.0;
constexpr std::string_view kMomentPrefix = "bending_moment@";
// The per-profile values a part keeps of each (coordinate, representation).
const char* const kTrajectoryValues[] = {"observed_max", "observed_abs_max", "time_s"};

}  // namespace

EnvelopePlan make_envelope_plan(const json& job) {
  EnvelopePlan plan;
  read_plan_vehicle_and_representations(job, plan);
  if (plan.vehicle->bands.empty()) invalid_value("/vehicle", "the vehicle has no bands");
  if (job.contains("flight_times_s")) {
    invalid_value("/flight_times_s", "a trajectory ensemble flies flight_time_s {from, to}, not frozen bands");
  }
  if (!job.value("keep_histories", json::array()).empty()) {
    invalid_value("/keep_histories", "a trajectory ensemble keeps no histories: run trajectory_response with the profile's wind");
  }
  const auto& band = earliest_band(*plan.vehicle);
  const auto model = dynamics::model_outline(band);  // naming an output reads no matrix
  const json asked = job.value("coordinates", json::array());
  for (std::size_t c = 0; c < asked.size(); ++c) {
    const std::string name = asked[c].get<std::string>();
    if (const auto problem = response::coordinate_problem(model, band, plan.vehicle->stations, name)) {
      invalid_value("/coordinates/" + std::to_string(c), *problem);
    }
    plan.coordinates.push_back(name);
  }
  // The bending moment at every named station, after the coordinates asked.
  for (const auto& station : plan.vehicle->stations) {
    const std::string name = std::string(kMomentPrefix) + station.name;
    if (std::find(plan.coordinates.begin(), plan.coordinates.end(), name) != plan.coordinates.end()) continue;
    if (const auto problem = response::coordinate_problem(model, band, plan.vehicle->stations, name)) {
      plan.skipped.push_back(station.name + ": " + *problem);
      continue;
    }
    plan.coordinates.push_back(name);
  }
  for (const auto& c : plan.coordinates) {
    if (response::load_indicator_unit(c)) plan.envelope.push_back(c);
  }
  if (plan.envelope.empty()) {
    invalid_value("/coordinates", "the vehicle names no station and no load indicator is asked: the load envelope would be empty");
  }

  plan.settings = read_trajectory_settings(job);
  // An unknown band is refused as for the other kinds (before the size, which also needs the band).
  if (plan.settings.frozen_at_s) {
    plan.bands.push_back(&resolve_band_at(*plan.vehicle, *plan.settings.frozen_at_s, "/coefficients/frozen_at_s"));
  } else {
    // The bands on either side of every time flown.
    for (const auto& b : plan.vehicle->bands) plan.bands.push_back(&b);
  }
  try {
    const auto size = response::trajectory_size(plan.settings);
    check_flight_within_bands(*plan.vehicle, plan.settings);
    const double end = plan.settings.from_s + static_cast<double>(size.steps) * size.step_s;
    plan.start_altitude_m = response::table_altitude_m(*plan.vehicle, plan.settings.from_s);
    plan.end_altitude_m = response::flown_altitude_m(*plan.vehicle, plan.settings, end);
  } catch (const ParameterError& e) {
    rethrow_parameter_error(e, "");
  }
  return plan;
}

// Every profile must cover the altitudes flown: checked before any work, naming the profile.
void check_flight_coverage(const EnsembleWinds& winds, const EnvelopePlan& plan) {
  for (std::size_t i = 0; i < winds.count(); ++i) {
    const std::pair<double, double> covered = winds.extent(i);
    if (covered.first > plan.start_altitude_m || covered.second < plan.end_altitude_m) {
      invalid_value(winds.pointer_of(i), "profile " + std::to_string(i) + " ('" + winds.id(i) + "') covers " +
                                             json(covered.first).dump() + "-" + json(covered.second).dump() +
                                             " m but the flight climbs from " + json(plan.start_altitude_m).dump() +
                                             " m to " + json(plan.end_altitude_m).dump() +
                                             " m (vertical flight at the bands' velocity)");
    }
    if (winds.source() == "generator") break;  // every profile on the one grid
  }
}

namespace {

// The largest value, the largest |value| and its time of one history; NaN for a history that
// is not finite.
struct HistoryMaxima {
  double max = std::numeric_limits<double>::quiet_NaN();
  double abs_max = std::numeric_limits<double>::quiet_NaN();
  double time_s = std::numeric_limits<double>::quiet_NaN();
};

HistoryMaxima history_maxima(const std::vector<double>& values, const std::vector<double>& time_s) {
  HistoryMaxima m;
  double max = -std::numeric_limits<double>::infinity(), abs_max = -1.0;
  std::size_t at = 0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!std::isfinite(values[k])) return m;
    max = std::max(max, values[k]);
    if (std::abs(values[k]) > abs_max) {
      abs_max = std::abs(values[k]);
      at = k;
    }
  }
  if (values.empty()) return m;
  m.max = max;
  m.abs_max = abs_max;
  m.time_s = time_s[at];
  return m;
}

json stability_rows(const response::TrajectoryResponse& t) {
  json rows = json::array();
  for (const auto& s : t.stability) {
    rows.push_back({{"flight_time_s", s.flight_time_s},
                    {"max_real_part_per_s", s.max_real_part_per_s},
                    {"stable", s.max_real_part_per_s < 0.0},
                    {"altitude_m", s.altitude_m},
                    {"table_altitude_m", s.table_altitude_m}});
  }
  return rows;
}

// The station and its position of an enveloped load indicator: a bending moment's station
// name (or metres) and x; another indicator at a station is named in full, one without a
// station (q_alpha ...) has no x.
std::pair<std::string, json> envelope_station(const vehicle::Vehicle& vehicle, const std::string& coordinate) {
  const auto at = coordinate.find('@');
  if (at == std::string::npos) return {coordinate, json(nullptr)};
  const auto x = response::station_of(vehicle.stations, std::string_view(coordinate).substr(at + 1));
  const std::string station = coordinate.compare(0, kMomentPrefix.size(), kMomentPrefix) == 0 ? coordinate.substr(at + 1)
                                                                                              : coordinate;
  return {station, x ? json(*x) : json(nullptr)};
}

// The part's profiles flown so far: per (coordinate, representation) each value's per-profile
// values in profile order, the profiles not bounded, and the flight's stability and steps (from
// its first profile: they do not depend on the wind).
struct TrajectoryPartRecord {
  std::map<std::string, std::map<std::string, std::map<std::string, std::vector<double>>>> channels;
  json unbounded = json::array(), stability = json::array(), band_times = json::array();
  double step_s = 0.0;
  std::size_t steps = 0;
};

// Every band's model, outputs and growth-function kernels once for all the part's profiles
// (they do not depend on the wind): each profile then costs only its integration.
std::optional<response::TrajectoryFlight> prepare_trajectory_part_flight(const EnvelopePlan& plan, std::size_t count) {
  std::optional<response::TrajectoryFlight> flight;
  if (count > 0) {
    try {
      flight.emplace(*plan.vehicle, plan.reps, plan.coordinates, plan.settings);
    } catch (const ParameterError& e) {
      rethrow_parameter_error(e, "");
    } catch (const std::invalid_argument& e) {
      invalid_value("/vehicle", e.what());
    }
  }
  return flight;
}

// Profile i flown; a wind that does not cover the flight is refused naming the profile.
response::TrajectoryResponse fly_trajectory_profile(const response::TrajectoryFlight& flight, const EnsembleWinds& winds,
                                                    std::size_t i) {
  const auto profile = winds.profile(i);
  response::TrajectoryResponse flown;
  try {
    flown = flight.fly(*profile);
  } catch (const ParameterError& e) {
    if (e.path().rfind("/wind", 0) == 0) {
      invalid_value(winds.pointer_of(i), "profile " + std::to_string(i) + " ('" + winds.id(i) + "'): " + e.what());
    }
    rethrow_parameter_error(e, "");
  } catch (const std::invalid_argument& e) {
    invalid_value("/vehicle", e.what());
  }
  return flown;
}

// A flown profile's maxima of every (coordinate, representation) added to the record.
void record_trajectory_profile(TrajectoryPartRecord& record, const EnvelopePlan& plan,
                               const response::TrajectoryResponse& flown, const std::string& id, bool first_profile) {
  if (first_profile) {
    record.stability = stability_rows(flown);
    record.band_times = flown.band_times_s;
    record.step_s = flown.step_s;
    record.steps = flown.steps;
  }
  if (!flown.finite) record.unbounded.push_back(id);
  for (const auto& c : plan.coordinates) {
    for (const auto& code : plan.codes) {
      const HistoryMaxima m = history_maxima(flown.responses.at(code).at(c), flown.time_s);
      auto& ch = record.channels[c][code];
      ch["observed_max"].push_back(m.max);
      ch["observed_abs_max"].push_back(m.abs_max);
      ch["time_s"].push_back(m.time_s);
    }
  }
}

// coordinate -> representation -> each value's per-profile array (null where not finite); a
// part without profiles gives empty arrays.
json trajectory_part_channels_json(const EnvelopePlan& plan, TrajectoryPartRecord& record) {
  json coords = json::object();
  for (const auto& c : plan.coordinates) {
    for (const auto& code : plan.codes) {
      json values = json::object();
      for (const char* name : kTrajectoryValues) {
        json a = json::array();
        for (double x : record.channels[c][code][name]) a.push_back(finite_or_null(x));
        values[name] = std::move(a);
      }
      coords[c][code] = std::move(values);
    }
  }
  return coords;
}

}  // namespace

bool is_trajectory_ensemble(const json& job) { return job.value("dynamics", std::string("bands")) == "trajectory"; }

json run_trajectory_ensemble_profiles(const WindEnsembleSetup& setup, std::size_t first, std::size_t count,
                                      JobContext& context) {
  const EnvelopePlan& plan = *setup.trajectory;
  const EnsembleWinds& winds = setup.profiles();
  if (first > winds.count() || count > winds.count() - first) {
    throw std::invalid_argument("profile range beyond the ensemble");
  }
  TrajectoryPartRecord record;
  const std::optional<response::TrajectoryFlight> flight = prepare_trajectory_part_flight(plan, count);
  for (std::size_t i = first; i < first + count; ++i) {
    record_trajectory_profile(record, plan, fly_trajectory_profile(*flight, winds, i), winds.id(i), i == first);
    context.progress(0.95 * static_cast<double>(i - first + 1) / static_cast<double>(std::max<std::size_t>(count, 1)));
  }
  json coords = trajectory_part_channels_json(plan, record);
  json ids = json::array();
  for (std::size_t i = first; i < first + count; ++i) ids.push_back(winds.id(i));
  return {{"first", first},
          {"count", count},
          {"ids", std::move(ids)},
          {"bands", json::array()},
          {"histories", json::array()},
          {"cache", {{"hits", context.cache_usage().hits}, {"misses", context.cache_usage().misses}}},
          {"trajectory",
           {{"coordinates", std::move(coords)},
            {"unbounded", std::move(record.unbounded)},
            {"stability", std::move(record.stability)},
            {"band_times_s", std::move(record.band_times)},
            {"step_s", record.step_s},
            {"steps", record.steps}}}};
}

namespace {

// The shards' parts in profile order, checked to cover every profile once, and what they add up to.
struct TrajectoryParts {
  std::vector<const json*> ordered;
  std::size_t count = 0;
  std::int64_t hits = 0, misses = 0;
  json ids = json::array(), unbounded = json::array();
  const json* head = nullptr;  // the first part with profiles: the flight's stability and steps
};

TrajectoryParts gather_trajectory_parts(const std::vector<json>& parts, std::size_t profiles) {
  TrajectoryParts out;
  for (const json& part : parts) out.ordered.push_back(&part);
  std::sort(out.ordered.begin(), out.ordered.end(), [](const json* a, const json* b) {
    return a->at("first").get<std::size_t>() < b->at("first").get<std::size_t>();
  });
  for (const json* part : out.ordered) {
    if (part->at("first").get<std::size_t>() != out.count) throw std::invalid_argument("ensemble parts leave a gap or overlap");
    out.count += part->at("count").get<std::size_t>();
    for (const auto& id : part->at("ids")) out.ids.push_back(id);
    for (const auto& id : part->at("trajectory").at("unbounded")) out.unbounded.push_back(id);
    out.hits += part->at("cache").at("hits").get<std::int64_t>();
    out.misses += part->at("cache").at("misses").get<std::int64_t>();
    if (out.head == nullptr && part->at("count").get<std::size_t>() > 0) out.head = part;
  }
  if (out.count != profiles) throw std::invalid_argument("ensemble parts do not cover every profile");
  return out;
}

// The load envelope's rows of one coordinate and representation: the percentiles of the
// profiles' largest |y| with their order-statistic bounds.
void add_envelope_rows(const EnvelopePlan& plan, const std::string& coordinate, const std::string& code,
                       const std::vector<double>& abs_maxima, const std::vector<double>& percents, double confidence,
                       json& rows, std::map<std::string, std::string>& missing_bounds) {
  std::vector<double> finite;
  for (double x : abs_maxima) {
    if (std::isfinite(x)) finite.push_back(x);
  }
  std::sort(finite.begin(), finite.end());
  const auto [station, x_m] = envelope_station(*plan.vehicle, coordinate);
  for (double pc : percents) {
    json row = {{"station", station}, {"x_m", x_m}, {"representation", code}, {"percentile", pc}};
    if (finite.empty()) {
      row.update({{"value", nullptr}, {"ci_low", nullptr}, {"ci_high", nullptr}});
    } else {
      const auto q = statistics::quantile_interval(finite, pc / 100.0, confidence);
      row.update({{"value", q.estimate},
                  {"ci_low", q.lower ? json(*q.lower) : json(nullptr)},
                  {"ci_high", q.upper ? json(*q.upper) : json(nullptr)}});
      if (!q.reason.empty()) missing_bounds.try_emplace(json(pc).dump(), q.reason);
    }
    rows.push_back(std::move(row));
  }
}

struct TrajectoryStatistics {
  json coordinates = json::object();  // coordinate -> representation -> per-profile values and their percentiles
  json envelope_rows = json::array();
};

// Every coordinate's per-profile values gathered from the parts, their percentiles and the load
// envelope; warnings for maxima in the start's transient and for missing confidence bounds.
TrajectoryStatistics trajectory_statistics(const WindEnsembleSetup& setup, const TrajectoryParts& parts,
                                           json& warnings) {
  const EnvelopePlan& plan = *setup.trajectory;
  const double confidence = setup.aggregate.confidence;
  const std::vector<double>& percents = setup.aggregate.percents;
  TrajectoryStatistics out;
  const double transient_end = plan.settings.from_s + kEnvelopeStartTransientS;
  std::map<std::string, std::string> missing_bounds;  // percent text -> the first reason
  for (const auto& c : plan.coordinates) {
    const bool enveloped = std::find(plan.envelope.begin(), plan.envelope.end(), c) != plan.envelope.end();
    std::size_t in_transient = 0;
    for (const auto& code : plan.codes) {
      std::map<std::string, std::vector<double>> values;
      json entry = json::object();
      for (const char* name : kTrajectoryValues) {
        json all = json::array();
        for (const json* part : parts.ordered) {
          for (const auto& x : part->at("trajectory").at("coordinates").at(c).at(code).at(name)) {
            values[name].push_back(x.is_number() ? x.get<double>() : std::numeric_limits<double>::quiet_NaN());
            all.push_back(x);
          }
        }
        entry[name] = std::move(all);
      }
      if (c != "y0") {
        for (double t : values["time_s"]) in_transient += (std::isfinite(t) && t < transient_end) ? 1 : 0;
      }
      entry["maxima"] = {{"observed_max", ensemble_percentiles_json(values["observed_max"], percents, confidence)},
                         {"observed_abs_max", ensemble_percentiles_json(values["observed_abs_max"], percents, confidence)}};
      if (enveloped) {
        add_envelope_rows(plan, c, code, values["observed_abs_max"], percents, confidence, out.envelope_rows, missing_bounds);
      }
      out.coordinates[c][code] = std::move(entry);
    }
    if (in_transient > 0) {
      warnings.push_back({{"code", "maximum-in-start-transient"}, {"pointer", "/flight_time_s/from"},
                          {"detail", "in " + std::to_string(in_transient) + " of " +
                                         std::to_string(parts.count * plan.codes.size()) + " flights (profiles x representations) the largest |" +
                                         c + "| comes within " + json(kEnvelopeStartTransientS).dump() +
                                         " s of the start, where the response still carries the transient of the wind "
                                         "switched on at the start altitude: start the flight earlier"}});
    }
  }
  for (const auto& [pc, reason] : missing_bounds) {
    warnings.push_back({{"code", "envelope-bound-missing"}, {"pointer", "/percentiles"},
                        {"detail", "the " + pc + " % envelope lacks a confidence bound (null): " + reason}});
  }
  return out;
}

json trajectory_ensemble_units(const EnvelopePlan& plan) {
  json units = {{"time_s", "s"}, {"altitude_m", "m"}, {"x_m", "m"}};
  for (const auto& [group, unit] : response::model_coordinate_unit_groups()) units[group] = unit;
  for (const auto& c : plan.coordinates) {
    if (const auto unit = response::load_indicator_unit(c)) units[c] = *unit;
  }
  return units;
}

}  // namespace

json aggregate_trajectory_ensemble(const WindEnsembleSetup& setup, const std::vector<json>& parts_in) {
  const EnvelopePlan& plan = *setup.trajectory;
  const EnsembleWinds& winds = setup.profiles();
  const double confidence = setup.aggregate.confidence;
  const std::vector<double>& percents = setup.aggregate.percents;
  TrajectoryParts parts = gather_trajectory_parts(parts_in, winds.count());
  const std::size_t count = parts.count;
  const json* head = parts.head;

  json warnings = json::array();
  add_vehicle_warnings(warnings, setup.inline_vehicle, *plan.vehicle, plan.bands);
  json descriptions = json::object();
  add_bending_moment_notes(descriptions, warnings, plan.coordinates, "/coordinates");
  for (const auto& why : plan.skipped) {
    warnings.push_back({{"code", "station-not-enveloped"}, {"pointer", "/vehicle"},
                        {"detail", "no bending moment at station " + why}});
  }
  if (!parts.unbounded.empty()) {
    warnings.push_back({{"code", "not-bounded"}, {"pointer", "/flight_time_s"},
                        {"detail", std::to_string(parts.unbounded.size()) + " of " + std::to_string(count) +
                                       " profiles gave a history that is not finite (first '" +
                                       parts.unbounded[0].get<std::string>() + "'): their maxima are null and left out"}});
  }
  TrajectoryStatistics by_coordinate = trajectory_statistics(setup, parts, warnings);
  const json stability = head != nullptr ? head->at("trajectory").at("stability") : json::array();
  bool frozen_stable = true;
  for (const auto& s : stability) {
    if (s.at("stable").get<bool>()) continue;
    frozen_stable = false;
    warnings.push_back({{"code", "frozen-band-unstable"}, {"pointer", "/vehicle"},
                        {"detail", "the frozen state matrix at " + s.at("flight_time_s").dump() +
                                       " s has a root with real part " + s.at("max_real_part_per_s").dump() + " 1/s"}});
  }

  const json coefficients =
      plan.settings.frozen_at_s ? json({{"frozen_at_s", *plan.settings.frozen_at_s}}) : json("interpolated");
  json envelope_coordinates = plan.envelope;
  json result = {
      {"kind", "wind_ensemble"},
      {"dynamics", "trajectory"},
      {"warnings", std::move(warnings)},
      {"vehicle", plan.vehicle->name},
      {"reference", plan.reference},
      {"representations", plan.codes},
      {"coordinates", plan.coordinates},
      {"profiles", {{"count", count}, {"source", winds.source()}, {"ids", std::move(parts.ids)}}},
      {"settings", {{"percentiles", percents}, {"confidence", confidence}}},
      {"units", trajectory_ensemble_units(plan)},
      {"bands", json::array()},
      {"summary", json::array()},
      {"histories", json::array()},
      {"cache", {{"hits", parts.hits}, {"misses", parts.misses}}},
      {"trajectory",
       {{"flight_time_s", {{"from", plan.settings.from_s}, {"to", plan.settings.to_s}}},
        {"coefficients", coefficients},
        {"output_dt_s", plan.settings.output_dt_s},
        {"altitude_m", {plan.start_altitude_m, plan.end_altitude_m}},
        {"integration", {{"method", "rk4"}, {"order", 4},
                         {"step_s", head != nullptr ? head->at("trajectory").at("step_s") : json(nullptr)},
                         {"steps", head != nullptr ? head->at("trajectory").at("steps") : json(nullptr)}}},
        {"band_times_s", head != nullptr ? head->at("trajectory").at("band_times_s") : json::array()},
        {"stability", {{"bands", stability}, {"bounded", parts.unbounded.empty() && frozen_stable}}},
        {"coordinates", std::move(by_coordinate.coordinates)}}},
      {"load_envelope",
       {{"statistic", "observed_abs_max"},
        {"coordinates", std::move(envelope_coordinates)},
        {"confidence", confidence},
        {"basis", "per profile the largest |y| over the whole flight; value: its sample percentile over the profiles "
                  "(rank p (n + 1)); ci_low, ci_high: distribution-free order-statistic bounds of the population "
                  "percentile at the stated confidence, null where the ensemble is too small to give one"},
        {"rows", std::move(by_coordinate.envelope_rows)}}}};
  if (!descriptions.empty()) result["descriptions"] = std::move(descriptions);
  return result;
}

JobEstimate estimate_trajectory_ensemble(const WindEnsembleSetup& setup) {
  const EnvelopePlan& plan = *setup.trajectory;
  const EnsembleWinds& winds = setup.profiles();
  const auto size = response::trajectory_size(plan.settings);
  const double profiles = static_cast<double>(winds.count());
  const double reps = static_cast<double>(plan.reps.size());
  const double coordinates = static_cast<double>(plan.coordinates.size());
  const double outputs = static_cast<double>(size.outputs);
  JobEstimate estimate;
  // Every profile flown through the trajectory (the trajectory_response job's count per flight).
  estimate.work = winds.generation_work() + profiles * trajectory_flight_work(*plan.vehicle, plan.settings, plan.reps.size());
  // One flight's histories at a time (with the integrator's copies), and three values per
  // profile, coordinate and representation in the part and the result's tree.
  estimate.memory_bytes = winds.generation_memory_bytes() + outputs * (reps * coordinates + 2.0) * 8.0 * 3.0 +
                   profiles * reps * coordinates * 3.0 * 8.0 * 6.0;
  estimate.result_bytes = 8000.0 + profiles * (reps * coordinates * 3.0 * 24.0 + 40.0) +
                   coordinates * reps * 2.0 * (600.0 + 200.0 * static_cast<double>(setup.aggregate.percents.size()));
  estimate.work_pointer = winds.source() == "generator" ? "/winds/generator/count" : "/winds";
  estimate.size_pointer = estimate.work_pointer;
  return estimate;
}

}  // namespace aeroresp::api
