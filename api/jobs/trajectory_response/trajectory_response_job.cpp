#include "api/jobs/trajectory_response/trajectory_response_job.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "api/inputs/extremes_json.hpp"
#include "api/inputs/field_reader.hpp"
#include "api/inputs/representations_json.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "api/inputs/wind_json.hpp"
#include "api/validation/problem.hpp"
#include "api/jobs/job_kinds.hpp"
#include "api/jobs/trajectory_response/trajectory_response_plots.hpp"
#include "api/jobs/trajectory_response/trajectory_response_tables.hpp"
#include "core/dynamics/equations_of_motion.hpp"
#include "core/parameter_error.hpp"
#include "core/response/band_wind_response.hpp"
#include "core/response/output_coordinates.hpp"
#include "core/response/trajectory_response.hpp"
#include "core/statistics/paired_extremes.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

// A maximum in the first seconds of the flight may be the start's transient (the wind is
// switched on at the start altitude, as a band's record starts at its table's bottom): the
// attitude's slow root decays to a few per cent in about 20 s (docs/physics/wind-responses.md).
constexpr double kStartTransientS = 20.0;

struct TrajectoryRequest {
  std::shared_ptr<const vehicle::Vehicle> vehicle;
  std::shared_ptr<const wind::WindProfile> wind;
  std::vector<aero::Representation> reps;
  std::vector<std::string> codes;
  std::string reference;
  std::vector<std::string> coordinates;
  response::TrajectorySettings settings;
  bool compare_frozen = false;
};

}  // namespace

response::TrajectorySettings read_trajectory_settings(const json& job) {
  response::TrajectorySettings settings;
  const auto& flight = job.at("flight_time_s");
  settings.from_s = flight.at("from").get<double>();
  settings.to_s = flight.at("to").get<double>();
  settings.output_dt_s = job.value("output_dt_s", 0.05);
  if (job.contains("coefficients") && job.at("coefficients").is_object()) {
    settings.frozen_at_s = job.at("coefficients").at("frozen_at_s").get<double>();
  }
  return settings;
}

namespace {

TrajectoryRequest read_trajectory_request(const json& job) {
  TrajectoryRequest request;
  request.vehicle = resolve_job_vehicle(job);
  request.wind = resolve_wind(job.at("wind"), "/wind");
  JobRepresentations representations = read_job_representations_and_reference(job);
  request.reps = std::move(representations.reps);
  request.codes = std::move(representations.codes);
  request.reference = std::move(representations.reference);
  if (request.vehicle->bands.empty()) invalid_value("/vehicle", "the vehicle has no bands");
  const auto& band = earliest_band(*request.vehicle);
  if (job.contains("coordinates")) {
    for (const auto& c : job.at("coordinates")) request.coordinates.push_back(c.get<std::string>());
  } else {
    request.coordinates = {"y0", "phi"};
    for (std::size_t i = 0; i < band.bending_modes.size(); ++i) request.coordinates.push_back("eta" + std::to_string(i + 1));
    for (std::size_t i = 0; i < band.slosh_modes.size(); ++i) request.coordinates.push_back("xi" + std::to_string(i + 1));
    request.coordinates.push_back("beta_c");
  }
  const auto model = dynamics::model_outline(band);  // naming an output reads no matrix
  for (std::size_t c = 0; c < request.coordinates.size(); ++c) {
    if (const auto problem = response::coordinate_problem(model, band, request.vehicle->stations, request.coordinates[c])) {
      invalid_value("/coordinates/" + std::to_string(c), *problem);
    }
  }
  request.settings = read_trajectory_settings(job);
  request.compare_frozen = job.value("compare_frozen", false);
  if (request.compare_frozen && request.settings.frozen_at_s) {
    invalid_value("/compare_frozen", "compare_frozen overlays frozen bands on an interpolated flight; the coefficients are frozen already");
  }
  // The range checks the run makes before integrating.
  try {
    const auto size = response::trajectory_size(request.settings);
    (void)size;
    check_flight_within_bands(*request.vehicle, request.settings);
    if (request.settings.frozen_at_s) {
      (void)resolve_band_at(*request.vehicle, *request.settings.frozen_at_s, "/coefficients/frozen_at_s");
    }
    // The wind must cover the altitudes flown (the refusal names the time its top is reached).
    response::check_trajectory_wind(*request.vehicle, *request.wind, request.settings);
  } catch (const ParameterError& e) {
    rethrow_parameter_error(e, "");
  }
  return request;
}

// The bands a compare_frozen overlay flies: those whose times lie in the flight.
std::vector<const vehicle::VehicleBand*> overlay_bands(const TrajectoryRequest& request) {
  std::vector<const vehicle::VehicleBand*> bands;
  for (const auto& b : request.vehicle->bands) {
    if (b.flight_time_s >= request.settings.from_s - 1e-9 && b.flight_time_s <= request.settings.to_s + 1e-9) bands.push_back(&b);
  }
  std::sort(bands.begin(), bands.end(), [](const auto* a, const auto* b) { return a->flight_time_s < b->flight_time_s; });
  return bands;
}

// A frozen band flown from the flight's start altitude at the band's velocity up to the top of
// its window (or the flight's last altitude): the settings, and the window it reports.
struct OverlayRun {
  response::TrajectorySettings settings;
  double from_m = 0.0, to_m = 0.0;
};
std::optional<OverlayRun> overlay_run(const TrajectoryRequest& request, const vehicle::VehicleBand& band, double start_m,
                                      double end_m) {
  const auto window = response::band_window(band);
  OverlayRun run;
  run.from_m = std::max(window.from_m, start_m);
  run.to_m = std::min({window.to_m, end_m, request.wind->max_altitude_m()});
  if (!(run.to_m > run.from_m)) return std::nullopt;
  run.settings = request.settings;
  run.settings.frozen_at_s = band.flight_time_s;
  run.settings.start_altitude_m = start_m;
  run.settings.to_s = request.settings.from_s + (run.to_m - start_m) / band.velocity_mps;
  if (!(run.settings.to_s - run.settings.from_s >= run.settings.output_dt_s)) return std::nullopt;
  return run;
}

json maxima_row(const std::string& code, const std::string& name, const std::vector<double>& values,
                const std::vector<double>& time_s, const std::vector<double>& altitude_m) {
  std::size_t at = 0;
  double max = -INFINITY, abs_max = -1.0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    max = std::max(max, values[k]);
    if (std::abs(values[k]) > abs_max) {
      abs_max = std::abs(values[k]);
      at = k;
    }
  }
  return {{"representation", code}, {"coordinate", name}, {"observed_max", max}, {"observed_abs_max", abs_max},
          {"time_s", time_s.empty() ? json() : json(time_s[at])}, {"altitude_m", altitude_m.empty() ? json() : json(altitude_m[at])}};
}

// The flight time at which the trajectory reaches altitude h (its altitude rises monotonically).
double time_at_altitude(const std::vector<double>& time_s, const std::vector<double>& altitude_m, double h) {
  const auto above = std::lower_bound(altitude_m.begin(), altitude_m.end(), h);
  if (above == altitude_m.begin()) return time_s.front();
  if (above == altitude_m.end()) return time_s.back();
  const auto k = static_cast<std::size_t>(above - altitude_m.begin());
  const double w = (h - altitude_m[k - 1]) / (altitude_m[k] - altitude_m[k - 1]);
  return time_s[k - 1] + w * (time_s[k] - time_s[k - 1]);
}

}  // namespace

namespace {
// Per step and representation: four stages of an n x n product and the penetration forces
// (some tens of wind intervals over the kernel's reach, two bands).
double trajectory_step_work(const vehicle::Vehicle& vehicle, std::size_t representations) {
  const auto& band = earliest_band(vehicle);
  const double states = 2.0 * static_cast<double>(dynamics::model_outline(band).size());
  return static_cast<double>(representations) * (states * states * 4.0 / 1000.0 + 3.0);
}
}  // namespace

const vehicle::VehicleBand& earliest_band(const vehicle::Vehicle& v) {
  const vehicle::VehicleBand* first = &v.bands.front();
  for (const auto& b : v.bands) {
    if (b.flight_time_s < first->flight_time_s) first = &b;
  }
  return *first;
}

void check_flight_within_bands(const vehicle::Vehicle& vehicle, const response::TrajectorySettings& settings) {
  double first = vehicle.bands.front().flight_time_s, last = first;
  for (const auto& b : vehicle.bands) {
    first = std::min(first, b.flight_time_s);
    last = std::max(last, b.flight_time_s);
  }
  if (settings.from_s < first - 1e-9 || settings.from_s > last) {
    invalid_value("/flight_time_s/from", "the flight must start within the vehicle's bands (" + json(first).dump() + "-" +
                                             json(last).dump() + " s): coefficients are interpolated, never extrapolated");
  }
  if (settings.to_s > last + 1e-9) {
    invalid_value("/flight_time_s/to", "the flight must end by the vehicle's last band (" + json(last).dump() + " s)");
  }
}

double trajectory_flight_work(const vehicle::Vehicle& vehicle, const response::TrajectorySettings& settings,
                              std::size_t representations) {
  const auto size = response::trajectory_size(settings);
  // The steps, and per band and representation the growth-function tables (a few thousand
  // evaluations: measured at most 2 ms each, from 20 flights of the wind_ensemble_trajectory
  // example in 0.96 s of CPU with every band's tables built per flight).
  return static_cast<double>(size.steps) * trajectory_step_work(vehicle, representations) +
         static_cast<double>(vehicle.bands.size()) * static_cast<double>(representations) * 2.0e3;
}

JobEstimate estimate_trajectory_response_job(const json& job) {
  const TrajectoryRequest request = read_trajectory_request(job);
  const auto size = response::trajectory_size(request.settings);
  const double reps = static_cast<double>(request.reps.size()), coords = static_cast<double>(request.coordinates.size());
  const double per_step = trajectory_step_work(*request.vehicle, request.reps.size());
  JobEstimate estimate;
  estimate.work = trajectory_flight_work(*request.vehicle, request.settings, request.reps.size());
  estimate.result_bytes = 4000.0 + static_cast<double>(size.outputs) * (reps * coords + 2.0) * 22.0 + reps * coords * 300.0;
  if (request.compare_frozen) {
    // Each overlay band flies at most the flight's altitude range at its own velocity.
    for (const auto* b : overlay_bands(request)) {
      const auto window = response::band_window(*b);
      const double duration =
          (window.to_m - response::table_altitude_m(*request.vehicle, request.settings.from_s)) / b->velocity_mps;
      const double steps = std::max(0.0, duration) / size.step_s;
      estimate.work += steps * per_step;
      estimate.result_bytes +=
          (window.to_m - window.from_m) / (b->velocity_mps * request.settings.output_dt_s) * (reps * coords + 2.0) * 22.0;
    }
  }
  estimate.work_pointer = "/flight_time_s";
  estimate.size_pointer = "/output_dt_s";
  return estimate;
}

namespace {

response::TrajectoryResponse fly_trajectory(const TrajectoryRequest& request, const response::TrajectorySettings& s) {
  try {
    return response::trajectory_response(*request.vehicle, *request.wind, request.reps, request.coordinates, s);
  } catch (const ParameterError& e) {
    rethrow_parameter_error(e, "");
  } catch (const std::invalid_argument& e) {
    invalid_value("/vehicle", e.what());
  }
}

struct TrajectoryHistories {
  json responses = json::object();
  json maxima = json::array();
};

// Every history and its maximum, with a warning for a maximum inside the start's transient.
TrajectoryHistories trajectory_histories(const TrajectoryRequest& request, const response::TrajectoryResponse& t,
                                         json& warnings) {
  TrajectoryHistories out;
  for (const auto& code : request.codes) {
    for (const auto& name : request.coordinates) {
      const auto& values = t.responses.at(code).at(name);
      out.responses[code][name] = values;
      json row = maxima_row(code, name, values, t.time_s, t.altitude_m);
      if (row["time_s"].is_number() && row["time_s"].get<double>() < request.settings.from_s + kStartTransientS && name != "y0") {
        warnings.push_back({{"code", "maximum-in-start-transient"},
                            {"pointer", "/flight_time_s/from"},
                            {"detail", "the largest |" + name + "| of " + code + " comes " +
                                           json(row["time_s"].get<double>() - request.settings.from_s).dump() +
                                           " s after the start, where the response still carries the transient of the wind switched on at the start altitude: start the flight earlier"}});
      }
      out.maxima.push_back(std::move(row));
    }
  }
  return out;
}

// Ratios on the paired extremes of the whole flight, against altitude as the other kinds pair.
json trajectory_ratio_rows(const json& job, const TrajectoryRequest& request, const response::TrajectoryResponse& t,
                           json& warnings) {
  const statistics::PairingOptions pairing = wind_pairing_settings_from_job(job);
  json ratio_rows = json::array();
  try {
    const auto analysis = statistics::analyze_band(t.altitude_m, t.responses, request.codes, request.coordinates, request.reference,
                                                   request.settings.from_s, pairing);
    for (const auto& row : analysis.rows) {
      ratio_rows.push_back(paired_ratio_row_json(row));  // flight_time_s: the flight's start
    }
  } catch (const std::invalid_argument& e) {
    warnings.push_back({{"code", "ratios-not-given"}, {"pointer", "/reference"}, {"detail", e.what()}});
  }
  return ratio_rows;
}

// Stability along the flight: each band's frozen roots, whether the flight stayed bounded.
json trajectory_stability(const TrajectoryRequest& request, const response::TrajectoryResponse& t, json& warnings) {
  json stability_bands = json::array();
  bool frozen_stable = true;
  for (const auto& s : t.stability) {
    const bool stable = s.max_real_part_per_s < 0.0;
    frozen_stable = frozen_stable && stable;
    stability_bands.push_back({{"flight_time_s", s.flight_time_s},
                               {"max_real_part_per_s", s.max_real_part_per_s},
                               {"stable", stable},
                               {"altitude_m", s.altitude_m},
                               {"table_altitude_m", s.table_altitude_m}});
    if (!stable) {
      warnings.push_back({{"code", "frozen-band-unstable"}, {"pointer", "/vehicle"},
                          {"detail", "the frozen state matrix at " + json(s.flight_time_s).dump() +
                                         " s has a root with real part " + json(s.max_real_part_per_s).dump() + " 1/s"}});
    }
    if (!request.settings.frozen_at_s && s.altitude_differs_from_table()) {
      warnings.push_back({{"code", "altitude-differs-from-table"}, {"pointer", "/flight_time_s"},
                          {"detail", "at " + json(s.flight_time_s).dump() + " s the vertical flight is at " +
                                         json(std::round(s.altitude_m)).dump() + " m, the band's table at " +
                                         json(s.table_altitude_m).dump() +
                                         " m: the wind is traversed at the full velocity, as in CR-326's vertical flight"}});
    }
  }
  const bool bounded = t.finite && frozen_stable;
  if (!t.finite) {
    warnings.push_back({{"code", "not-bounded"}, {"pointer", "/flight_time_s"}, {"detail", "a response history is not finite"}});
  }
  return {{"bands", std::move(stability_bands)},
          {"bounded", bounded},
          {"basis", "bounded: every history finite and every frozen state matrix along the flight stable "
                    "(a slowly varying system whose frozen roots lie left of the axis stays bounded: Desoer, "
                    "IEEE Trans. Autom. Control 14, 1969, 780-781)"}};
}

json trajectory_units(const TrajectoryRequest& request) {
  json units = {{"time_s", "s"}, {"altitude_m", "m"}};
  for (const auto& [group, unit] : response::model_coordinate_unit_groups()) units[group] = unit;
  for (const auto& c : request.coordinates) {
    if (const auto unit = response::load_indicator_unit(c)) units[c] = *unit;
  }
  return units;
}

// The frozen bands' responses over their windows of the same wind, their maxima and each
// coordinate's trajectory maximum against the largest frozen one (`maxima` the trajectory's rows).
json frozen_band_overlays(const TrajectoryRequest& request, const response::TrajectoryResponse& t,
                          const std::vector<const vehicle::VehicleBand*>& overlays, const json& maxima,
                          JobContext& context, double runs) {
  json bands = json::array();
  std::map<std::pair<std::string, std::string>, json> frozen_max;  // (rep, coordinate) -> row
  const double start_m = t.altitude_m.front(), end_m = t.altitude_m.back();
  std::size_t done = 0;
  for (const auto* band : overlays) {
    const auto plan = overlay_run(request, *band, start_m, end_m);
    if (!plan) continue;
    const auto f = fly_trajectory(request, plan->settings);
    std::vector<std::size_t> keep;
    for (std::size_t k = 0; k < f.altitude_m.size(); ++k) {
      if (f.altitude_m[k] >= plan->from_m - 1e-9 && f.altitude_m[k] <= plan->to_m + 1e-9) keep.push_back(k);
    }
    std::vector<double> altitude, time;
    for (auto k : keep) {
      altitude.push_back(f.altitude_m[k]);
      time.push_back(time_at_altitude(t.time_s, t.altitude_m, f.altitude_m[k]));
    }
    json per_rep = json::object();
    for (const auto& code : request.codes) {
      for (const auto& name : request.coordinates) {
        std::vector<double> values;
        for (auto k : keep) values.push_back(f.responses.at(code).at(name)[k]);
        json row = maxima_row(code, name, values, time, altitude);
        auto& best = frozen_max[{code, name}];
        if (best.is_null() || row["observed_abs_max"].get<double>() > best["observed_abs_max"].get<double>()) {
          row["flight_time_s"] = band->flight_time_s;
          best = row;
        }
        per_rep[code][name] = std::move(values);
      }
    }
    bands.push_back({{"flight_time_s", band->flight_time_s},
                     {"window_m", {plan->from_m, plan->to_m}},
                     {"time_s", std::move(time)},
                     {"altitude_m", std::move(altitude)},
                     {"responses", std::move(per_rep)}});
    context.progress((2.0 + static_cast<double>(done++)) / runs);
  }
  json frozen_rows = json::array(), comparison = json::array();
  for (const auto& code : request.codes) {
    for (const auto& name : request.coordinates) {
      const auto found = frozen_max.find({code, name});
      if (found == frozen_max.end()) continue;
      frozen_rows.push_back(found->second);
      const auto& traj = *std::find_if(maxima.begin(), maxima.end(), [&](const json& row) {
        return row["representation"] == code && row["coordinate"] == name;
      });
      const double a = traj["observed_abs_max"].get<double>(), b = found->second["observed_abs_max"].get<double>();
      comparison.push_back({{"representation", code}, {"coordinate", name}, {"trajectory_abs_max", a},
                            {"frozen_abs_max", b}, {"ratio", b > 0.0 ? json(a / b) : json()}});
    }
  }
  return {{"bands", std::move(bands)}, {"maxima", {{"rows", std::move(frozen_rows)}}},
          {"comparison", {{"rows", std::move(comparison)}}}};
}

}  // namespace

json run_trajectory_response_job(const json& job, JobContext& context) {
  const TrajectoryRequest request = read_trajectory_request(job);
  const auto& vehicle = *request.vehicle;
  const auto& wind = *request.wind;
  const auto overlays = request.compare_frozen ? overlay_bands(request) : std::vector<const vehicle::VehicleBand*>();
  const double runs = 1.0 + static_cast<double>(overlays.size());
  const response::TrajectoryResponse t = fly_trajectory(request, request.settings);
  context.progress(1.0 / runs);

  // The warnings in the order the parts are written: maxima, ratios, stability.
  json warnings = json::array();
  TrajectoryHistories histories = trajectory_histories(request, t, warnings);
  json ratio_rows = trajectory_ratio_rows(job, request, t, warnings);
  json stability = trajectory_stability(request, t, warnings);
  json coefficients = request.settings.frozen_at_s ? json({{"frozen_at_s", *request.settings.frozen_at_s}}) : json("interpolated");
  json result = {
      {"kind", "trajectory_response"},
      {"vehicle", vehicle.name},
      {"wind", {{"component", wind.component()}, {"altitude_range_m", {wind.min_altitude_m(), wind.max_altitude_m()}}}},
      {"flight_time_s", {{"from", request.settings.from_s}, {"to", request.settings.to_s}}},
      {"coefficients", coefficients},
      {"units", trajectory_units(request)},
      {"integration", {{"method", "rk4"}, {"order", 4}, {"step_s", t.step_s}, {"steps", t.steps}, {"output_dt_s", request.settings.output_dt_s}}},
      {"band_times_s", t.band_times_s},
      {"history", {{"time_s", t.time_s}, {"altitude_m", t.altitude_m}, {"responses", std::move(histories.responses)}}},
      {"maxima", {{"rows", std::move(histories.maxima)}}},
      {"ratios", {{"reference", request.reference}, {"rows", std::move(ratio_rows)}}},
      {"stability", std::move(stability)}};
  if (request.compare_frozen) {
    result["frozen"] = frozen_band_overlays(request, t, overlays, result["maxima"]["rows"], context, runs);
  }
  result["warnings"] = std::move(warnings);
  context.progress(1.0);
  return result;
}

JobKind trajectory_response_job_kind() {
  return {"trajectory_response", "Flight through a wind with coefficients interpolated along the trajectory (or frozen at a band)",
          &run_trajectory_response_job, &plots::trajectory_response_plots, &figure_from_result<plots::trajectory_response_figure>, &csv::trajectory_response_tables,
          {"trajectory_response"}, &estimate_trajectory_response_job};
}

}  // namespace aeroresp::api
