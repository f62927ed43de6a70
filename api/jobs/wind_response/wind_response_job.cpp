#include "api/jobs/wind_response/wind_response_job.hpp"

#include <algorithm>
#include <cmath>

#include "api/jobs/cached_kernels.hpp"
#include "api/inputs/extremes_json.hpp"
#include "api/inputs/field_reader.hpp"
#include "api/inputs/representations_json.hpp"
#include "api/validation/problem.hpp"
#include "api/validation/problem_types.hpp"
#include "api/jobs/result_warnings.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "api/inputs/wind_json.hpp"
#include "api/jobs/job_kinds.hpp"
#include "api/jobs/wind_response/wind_response_plots.hpp"
#include "api/jobs/wind_response/wind_response_tables.hpp"
#include "core/dynamics/equations_of_motion.hpp"
#include "core/response/band_wind_response.hpp"
#include "core/response/output_coordinates.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

// The band's responses to the wind through the prepared kernels of the cache (the route of an
// ensemble, api/jobs/cached_kernels.hpp); progress advances from `progress_from` by 80 % of
// `progress_span` as the kernels are ready (the convolutions and statistics are the rest).
response::BandWindResponse wind_band_response(JobContext& context, const vehicle::Vehicle& vehicle,
                                         const vehicle::VehicleBand& band, const wind::WindProfile& wind,
                                         const std::vector<aero::Representation>& reps,
                                         const std::vector<std::string>& coordinates,
                                         const response::WindResponseOptions& settings, double progress_from,
                                         double progress_span) {
  response::require_band_wind_inputs(vehicle, band, wind, coordinates);  // names the altitudes or the coordinate
  auto bank = cached_band_kernel_bank(context, vehicle, band, reps, coordinates, settings, wind.min_altitude_m(),
                                      [&](std::size_t done) {
                                        context.progress(progress_from + progress_span * 0.8 *
                                                                             static_cast<double>(done) /
                                                                             static_cast<double>(reps.size()));
                                      });
  return bank.respond(wind);
}

// What both the run and the estimate read first: the vehicle, the wind, the representations and
// the reference among them.
struct WindResponseRequest {
  std::shared_ptr<const vehicle::Vehicle> vehicle;
  std::shared_ptr<const wind::WindProfile> wind;
  std::vector<aero::Representation> reps;
  std::string reference;
  bool with_histories = true;
};

// `generate` false: a spectral model wind is checked, not generated (the estimate's outline).
WindResponseRequest read_wind_response_request(const json& job, bool generate = true) {
  WindResponseRequest r;
  r.vehicle = resolve_job_vehicle(job, "flight_times_s");
  if (generate) r.wind = resolve_wind(job.at("wind"), "/wind");
  const JobRepresentations representations = read_job_representations_and_reference(job);
  r.reps = representations.reps;
  r.reference = representations.reference;
  r.with_histories = job.value("include_responses", true);
  return r;
}

}  // namespace

JobEstimate estimate_wind_response_job(const json& job) {
  // The same reads and checks as run_wind_response_job up to the convolutions, band by band.
  const WindResponseRequest request = read_wind_response_request(job, false);
  const WindOutline wind = outline_wind(job.at("wind"), "/wind");
  const auto& vehicle = request.vehicle;
  const auto& reps = request.reps;
  const bool with_histories = request.with_histories;
  const response::WindResponseOptions settings;
  JobEstimate estimate;
  estimate.result_bytes = 4000.0;
  estimate.work = wind.work;
  estimate.memory_bytes = wind.memory_bytes;
  double kernel_memory = 0.0;
  const auto& times = job.at("flight_times_s");
  for (std::size_t b = 0; b < times.size(); ++b) {
    const std::string band_pointer = "/flight_times_s/" + std::to_string(b);
    const auto* band = &resolve_band_at(*vehicle, times[b].get<double>(), band_pointer);
    const auto model = dynamics::model_outline(*band);  // naming an output reads no matrix
    double coordinates = 0.0;
    if (job.contains("coordinates")) {
      const auto& list = job.at("coordinates");
      for (std::size_t c = 0; c < list.size(); ++c) {
        if (const auto problem = response::coordinate_problem(model, *band, vehicle->stations, list[c].get<std::string>())) {
          invalid_value("/coordinates/" + std::to_string(c), *problem);
        }
      }
      coordinates = static_cast<double>(list.size());
    } else {
      coordinates = 3.0 + static_cast<double>(band->bending_modes.size() + band->slosh_modes.size());
    }
    const auto window = response::band_window(*band);
    if (wind.min_altitude_m > window.from_m || wind.max_altitude_m < window.to_m) {
      invalid_value("/wind", "the wind covers " + std::to_string(wind.min_altitude_m) + "-" +
                                 std::to_string(wind.max_altitude_m) + " m but band " + times[b].dump() + " s needs " +
                                 std::to_string(window.from_m) + "-" + std::to_string(window.to_m) + " m");
    }
    const auto grid = response::convolution_grid(*band, window, wind.min_altitude_m, settings.max_step_s);
    const double samples = static_cast<double>(grid.samples);
    // Kernels: an exact propagation per step and representation (api/jobs/cached_kernels.hpp);
    // convolutions by FFT of the record per coordinate and representation; statistics linear in
    // the window.
    const BandKernelSize kernel = band_kernel_size(*vehicle, *band, static_cast<double>(grid.samples - 1) * grid.step_s);
    estimate.work += static_cast<double>(reps.size()) *
              (kernel.work + coordinates * samples * std::log2(samples + 2.0) * 0.05);
    // One band's kernels at once, and its FFT buffers and histories per coordinate.
    kernel_memory = std::max(kernel_memory, static_cast<double>(reps.size()) * (kernel.memory_bytes +
                                                                                 coordinates * samples * 8.0 * 6.0));
    if (with_histories) {
      estimate.result_bytes += static_cast<double>(grid.window_samples().size()) * (static_cast<double>(reps.size()) * coordinates + 1.0) * 22.0;
    }
    estimate.result_bytes += static_cast<double>(reps.size()) * coordinates * 2000.0;
  }
  estimate.memory_bytes += kernel_memory;
  estimate.work_pointer = "/flight_times_s";
  estimate.size_pointer = with_histories ? "/include_responses" : "/flight_times_s";
  // A spectral model's generation: its components and its realization shifts.
  if (wind.profile == nullptr && wind.work > 0.5 * estimate.work) estimate.work_pointer = "/wind/model/" + wind.work_field;
  if (wind.profile == nullptr && wind.memory_bytes > 0.5 * estimate.memory_bytes) estimate.memory_pointer = "/wind/model/" + wind.memory_field;
  return estimate;
}

namespace {

// The coordinates asked for, or the band's model coordinates when none are.
std::vector<std::string> wind_response_coordinates(const json& job, const vehicle::VehicleBand& band) {
  std::vector<std::string> coordinates;
  if (job.contains("coordinates")) {
    for (const auto& c : job.at("coordinates")) coordinates.push_back(c.get<std::string>());
  } else {
    coordinates.push_back("y0");
    coordinates.push_back("phi");
    for (std::size_t i = 0; i < band.bending_modes.size(); ++i) coordinates.push_back("eta" + std::to_string(i + 1));
    for (std::size_t i = 0; i < band.slosh_modes.size(); ++i) coordinates.push_back("xi" + std::to_string(i + 1));
    coordinates.push_back("beta_c");
  }
  return coordinates;
}

// Band `index` of `count`: its responses through the band's kernels, progress reported within
// its share of the job.
response::BandWindResponse respond_to_wind(JobContext& context, const WindResponseRequest& request,
                                           const vehicle::VehicleBand& band, const std::vector<std::string>& coordinates,
                                           std::size_t index, std::size_t count) {
  try {
    const response::WindResponseOptions settings;
    return wind_band_response(context, *request.vehicle, band, *request.wind, request.reps, coordinates, settings,
                              static_cast<double>(index) / static_cast<double>(count), 1.0 / static_cast<double>(count));
  } catch (const ParameterError& e) {
    rethrow_parameter_error(e, "");
  } catch (const std::invalid_argument& e) {
    invalid_value("/wind", e.what());
  }
}

// One band's part of the result (window, convergence, stability, paired extremes and, when asked,
// the histories); its ratio rows are appended to `rows`. An unstable band's responses grow without
// end: its statistics are withheld, naming the root.
json wind_response_band_json(const WindResponseRequest& request, const vehicle::VehicleBand& band,
                             const std::string& band_pointer, const std::vector<std::string>& coordinates,
                             const response::BandWindResponse& r, const statistics::PairingOptions& pairing,
                             json& warnings, json& rows) {
  json responses = json::object();
  if (request.with_histories) {
    for (const auto& [code, per_coordinate] : r.responses) {
      for (const auto& [name, series] : per_coordinate) responses[code][name] = series;
    }
  }
  std::vector<std::string> codes;
  for (auto rep : request.reps) codes.emplace_back(aero::representation_code(rep));
  const dynamics::Stability stability =
      band_stability(dynamics::assemble_equations_of_motion(band, request.vehicle->body));
  add_unstable_band_warning(warnings, stability, band.flight_time_s, band_pointer);
  // The envelope is selected once, on the reference, and matched in the others.
  const auto analysis =
      stability.stable
          ? statistics::analyze_band(r.altitude_m, r.responses, codes, coordinates, request.reference, band.flight_time_s,
                                     pairing)
          : statistics::withheld_band_analysis(codes, coordinates, request.reference, band.flight_time_s,
                                               unstable_reason(stability, band.flight_time_s));
  json extremes = paired_extremes_json(analysis);
  json band_json = {{"flight_time_s", band.flight_time_s},
                    {"window_m", {r.window.from_m, r.window.to_m}},
                    {"response_increment_m", r.window.response_increment_m},
                    {"converged", r.converged},
                    {"window_opens_after_s", r.window_opens_after_s},
                    {"settle_time_s", r.settle_time_s},
                    {"convergence", convergence_json(r.window_opens_after_s, r.coordinate_settle_time_s)},
                    {"stability", stability_json(stability)},
                    {"velocity_mps", band.velocity_mps},
                    {"extremes", std::move(extremes)},
                    {"pairing", pairing_json(analysis, pairing)}};
  if (request.with_histories) {
    band_json["altitude_m"] = r.altitude_m;
    band_json["responses"] = std::move(responses);
  }
  for (const auto& row : analysis.rows) rows.push_back(paired_ratio_row_json(row));
  return band_json;
}

json wind_response_units(const json& job) {
  json units = {{"altitude_m", "m"}};
  for (const auto& [group, unit] : response::model_coordinate_unit_groups()) units[group] = unit;
  if (job.contains("coordinates")) {
    for (const auto& c : job.at("coordinates")) {
      if (const auto unit = response::load_indicator_unit(c.get<std::string>())) units[c.get<std::string>()] = *unit;
    }
  }
  return units;
}

}  // namespace

json run_wind_response_job(const json& job, JobContext& context) {
  const WindResponseRequest request = read_wind_response_request(job);
  const auto& vehicle = request.vehicle;
  const auto& wind = request.wind;
  const statistics::PairingOptions pairing = wind_pairing_settings_from_job(job);

  json bands = json::array();
  json rows = json::array();
  json warnings = json::array();
  std::vector<const vehicle::VehicleBand*> used;
  const auto& times = job.at("flight_times_s");
  for (std::size_t b = 0; b < times.size(); ++b) {
    const std::string band_pointer = "/flight_times_s/" + std::to_string(b);
    const auto* band = &resolve_band_at(*vehicle, times[b].get<double>(), band_pointer);
    const std::vector<std::string> coordinates = wind_response_coordinates(job, *band);
    const response::BandWindResponse r = respond_to_wind(context, request, *band, coordinates, b, times.size());
    used.push_back(band);
    bands.push_back(wind_response_band_json(request, *band, band_pointer, coordinates, r, pairing, warnings, rows));
    context.progress(static_cast<double>(b + 1) / static_cast<double>(times.size()));
  }
  json vehicle_warnings = json::array();
  add_vehicle_warnings(vehicle_warnings, job, *vehicle, used);
  for (auto& w : warnings) vehicle_warnings.push_back(std::move(w));
  json descriptions = json::object();
  if (job.contains("coordinates")) {
    add_bending_moment_notes(descriptions, vehicle_warnings, job.at("coordinates").get<std::vector<std::string>>(),
                             "/coordinates");
  }
  json result = {{"kind", "wind_response"},
          {"warnings", std::move(vehicle_warnings)},
          {"vehicle", vehicle->name},
          {"wind", {{"component", wind->component()},
                    {"altitude_range_m", {wind->min_altitude_m(), wind->max_altitude_m()}}}},
          {"units", wind_response_units(job)},
          {"bands", std::move(bands)},
          {"ratios", {{"reference", request.reference}, {"rows", std::move(rows)}}}};
  if (!descriptions.empty()) result["descriptions"] = std::move(descriptions);
  return result;
}

JobKind wind_response_job_kind() {
  return {"wind_response", "Responses to a wind profile over Table II's windows, extremes and ratios (CR-326 §III.D, §IV)",
          &run_wind_response_job, &plots::wind_response_plots, &figure_from_result<plots::wind_response_figure>, &csv::wind_response_tables,
          {"wind_response"}, &estimate_wind_response_job};
}

}  // namespace aeroresp::api
