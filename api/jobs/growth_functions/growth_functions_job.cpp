#include "api/jobs/growth_functions/growth_functions_job.hpp"

#include <algorithm>
#include <cmath>

#include "api/jobs/cached_kernels.hpp"
#include "api/inputs/field_reader.hpp"
#include "api/jobs/job_cost.hpp"
#include "api/validation/problem.hpp"
#include "api/jobs/result_warnings.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "api/jobs/job_kinds.hpp"
#include "api/jobs/growth_functions/growth_functions_plots.hpp"
#include "api/jobs/growth_functions/growth_functions_tables.hpp"
#include "core/aero/growth_functions.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

// A bound on the work and the size of one result; beyond it ask for a coarser step.
constexpr double kMaxSamples = 2.0e6;
constexpr double kMaxQuadratureSamples = 2.0e4;

json forces_json(const aero::GeneralizedForces& f) {
  return {{"N", f.normal_force}, {"M", f.moment}, {"Q", f.modal}};
}

}  // namespace

namespace {

// Everything the series need, read and checked: what the submission-time check runs.
struct GrowthSetup {
  std::shared_ptr<const vehicle::Vehicle> vehicle;
  const vehicle::VehicleBand* band = nullptr;
  double t_end = 0.0, dt = 0.0;
  std::size_t every = 1;
  bool impulse = true;
  std::vector<aero::Representation> reps;
  aero::GrowthMethod method = aero::GrowthMethod::ClosedForm;
  double samples = 0.0;
};

GrowthSetup setup_growth_functions(const json& job) {
  GrowthSetup setup;
  setup.vehicle = resolve_job_vehicle(job, "flight_time_s");
  const auto& vehicle = setup.vehicle;
  setup.band = &resolve_band(*vehicle, job);
  const double t_end = setup.t_end = job.at("t_end_s").get<double>();
  const double dt = setup.dt = job.at("dt_s").get<double>();
  // A 64-bit read: 2^53 must not wrap to 0 (an endless decimation loop).
  setup.every = static_cast<std::size_t>(FieldReader(job).integer_or("output_every", 1, 1));
  setup.impulse = job.at("input").get<std::string>() == "impulse";

  std::vector<aero::Representation>& reps = setup.reps;
  for (const auto& code : job.value("aero", json::array({"PWLG", "PP", "II"}))) {
    reps.push_back(*aero::parse_representation(code.get<std::string>()));
  }

  const bool closed_ok = aero::GrowthFunctions::closed_form_applies(vehicle->body);
  auto& method = setup.method;
  method = closed_ok ? aero::GrowthMethod::ClosedForm : aero::GrowthMethod::Quadrature;
  if (job.contains("method")) {
    if (job.at("method") == "closed_form") {
      if (!closed_ok) {
        invalid_value("/method", "the closed form (CR-326 App. II) covers expanding conic regions only and this body has a "
                      "contracting one; use \"quadrature\"");
      }
      method = aero::GrowthMethod::ClosedForm;
    } else {
      method = aero::GrowthMethod::Quadrature;
    }
  }
  const double samples = setup.samples = std::floor(t_end / dt + 1e-9) + 1.0;
  const double limit = method == aero::GrowthMethod::Quadrature ? kMaxQuadratureSamples : kMaxSamples;
  if (samples > limit) {
    invalid_value("/dt_s", "t_end_s / dt_s gives " + json(samples).dump() + " samples; at most " +
                      std::to_string(static_cast<long long>(limit)) + " with this method");
  }
  if (static_cast<double>(setup.every) > samples) {
    invalid_value("/output_every", "output_every (" + std::to_string(setup.every) + ") exceeds the " +
                                       std::to_string(static_cast<long long>(samples)) + " samples of the record");
  }
  return setup;
}

}  // namespace

JobEstimate estimate_growth_functions_job(const json& job) {
  const GrowthSetup setup = setup_growth_functions(job);
  // Per representation and sample: N, M and every Q_m, by closed form (about 1.3 us each, encoding included) or by
  // quadrature over the body (about 30 us). Result: every series at every output_every-th sample.
  const double series = 2.0 + static_cast<double>(setup.band->bending_modes.size());
  const double reps = static_cast<double>(setup.reps.size());
  // What each evaluation sums: the body's regions, and for quadrature the mode shapes' stations
  // (the quadrature nodes follow them). Calibrated on the examples (a few regions, a few hundred
  // stations) and on 35,000-station shapes (33 s).
  double regions = 0.0, stations = 0.0;
  for (const auto& seg : setup.vehicle->body.segments()) regions += seg.carries_wind_force() ? 1.0 : 0.0;
  for (const auto& mode : setup.band->bending_modes) stations = std::max(stations, static_cast<double>(mode.shape.stations_m().size()));
  const double per_sample_us = setup.method == aero::GrowthMethod::Quadrature ? 30.0 * (1.0 + (stations + regions) / 100.0)
                                                                          : 1.3 * (1.0 + regions / 20.0);
  const double kept = std::floor((setup.samples - 1.0) / static_cast<double>(setup.every)) + 1.0;
  JobEstimate estimate;
  estimate.work = setup.samples * reps * series * per_sample_us + 50.0 * stations * (regions + 1.0);
  estimate.result_bytes = 6000.0 + kept * (reps * series + 1.0) * 22.0 + 200.0 * regions * series;
  // Every series at every sample for one representation, its decimated copy and the times.
  estimate.memory_bytes = setup.samples * (series + 2.0) * 8.0 * 2.0 + kept * reps * series * 8.0;
  estimate.work_pointer = "/dt_s";
  estimate.size_pointer = "/output_every";
  return estimate;
}

namespace {

// Every `every`-th value, from the first.
std::vector<double> every_nth_value(const std::vector<double>& v, std::size_t every) {
  std::vector<double> out;
  out.reserve((v.size() + every - 1) / every);
  for (std::size_t i = 0; i < v.size(); i += every) out.push_back(v[i]);
  return out;
}

struct GrowthSeriesJson {
  json series = json::object();        // representation -> N, M, Q at the output times (II impulse: delta)
  json steady_times = json::object();  // representation -> its steady time (not II)
};

// Each representation's series, computed over `times` (or read from the cache) and kept at every
// output_every-th sample; the instantaneous immersion's impulse response is its delta weights.
GrowthSeriesJson growth_series_json(const GrowthSetup& setup, const aero::GrowthFunctions& growth,
                                    const std::vector<double>& times, JobContext& context) {
  const auto input = setup.impulse ? aero::WindInput::Impulse : aero::WindInput::Step;
  const std::vector<aero::Representation>& reps = setup.reps;
  GrowthSeriesJson out;
  const json band_material = context.has_cache() ? band_key_material(*setup.vehicle, *setup.band) : json();
  for (std::size_t rep_index = 0; rep_index < reps.size(); ++rep_index) {
    const auto rep = reps[rep_index];
    context.progress(static_cast<double>(rep_index) / static_cast<double>(reps.size()));
    const std::string code(aero::representation_code(rep));
    if (rep == aero::Representation::InstantaneousImmersion && setup.impulse) {
      out.series[code] = {{"delta", forces_json(growth.immersion_impulse_weights())}};
      continue;
    }
    const auto series = cached_growth_series(context, band_material, setup.method, rep, input, setup.dt, times.size(),
                                             [&] { return growth.series(rep, input, times); });
    json q = json::array();
    for (const auto& qm : series.modal) q.push_back(every_nth_value(qm, setup.every));
    out.series[code] = {{"N", every_nth_value(series.normal_force, setup.every)},
                        {"M", every_nth_value(series.moment, setup.every)},
                        {"Q", std::move(q)}};
    if (rep != aero::Representation::InstantaneousImmersion) out.steady_times[code] = growth.steady_time_s(rep);
  }
  return out;
}

// The quadratic fits of each mode shape over the conic regions, with their errors.
json growth_mode_fits_json(const aero::GrowthFunctions& growth) {
  json fits = json::array();
  for (std::size_t m = 0; m < growth.mode_fits().size(); ++m) {
    json regions = json::array();
    for (const auto& f : growth.mode_fits()[m]) {
      regions.push_back({{"x_start_m", f.x_start_m}, {"x_end_m", f.x_end_m}, {"a", f.a}, {"b_per_m", f.b},
                         {"c_per_m2", f.c}, {"max_abs_error", f.max_abs_error}});
    }
    fits.push_back({{"mode", m + 1}, {"regions", std::move(regions)}});
  }
  return fits;
}

json growth_flow_json(const vehicle::VehicleBand& band) {
  return {{"mach", band.mach},
          {"velocity_mps", band.velocity_mps},
          {"dynamic_pressure_pa", band.dynamic_pressure_pa},
          {"altitude_m", band.altitude_m},
          {"cg_station_m", band.cg_station_m}};
}

json growth_units_json(bool impulse) {
  const std::string per = impulse ? "((m/s)*s)" : "(m/s)";
  return {{"time_s", "s"}, {"N", "N/" + per}, {"M", "N*m/" + per}, {"Q", "N/" + per},
          {"delta", "N*s/((m/s)*s) for N and Q, N*m*s/((m/s)*s) for M"}};
}

json growth_events_json(const aero::GrowthEvents& events, json steady_times) {
  return {{"region_entry_s", events.region_entry_s},
          {"region_exit_s", events.region_exit_s},
          {"total_immersion_s", events.total_immersion_s},
          {"steady_s", std::move(steady_times)}};
}

}  // namespace

json run_growth_functions_job(const json& job, JobContext& context) {
  const GrowthSetup setup = setup_growth_functions(job);
  const auto& vehicle = setup.vehicle;
  const auto& band = *setup.band;
  const aero::GrowthFunctions growth(vehicle->body,
                                     {band.mach, band.velocity_mps, band.dynamic_pressure_pa}, band.cg_station_m,
                                     band.mode_shapes(), setup.method);

  std::vector<double> times;
  for (std::size_t i = 0; i < static_cast<std::size_t>(setup.samples); ++i) times.push_back(setup.dt * static_cast<double>(i));
  GrowthSeriesJson series = growth_series_json(setup, growth, times, context);

  const auto events = growth.events();
  json fits = growth_mode_fits_json(growth);
  json warnings = json::array();
  add_vehicle_warnings(warnings, job, *vehicle, {&band});
  return {
      {"kind", "growth_functions"},
      {"warnings", std::move(warnings)},
      {"vehicle", vehicle->name},
      {"flight_time_s", band.flight_time_s},
      {"input", setup.impulse ? "impulse" : "step"},
      {"method", setup.method == aero::GrowthMethod::ClosedForm ? "closed_form" : "quadrature"},
      {"flow", growth_flow_json(band)},
      {"units", growth_units_json(setup.impulse)},
      {"time_s", every_nth_value(times, setup.every)},
      {"series", std::move(series.series)},
      {"steady_state", forces_json(growth.steady_state())},
      {"events", growth_events_json(events, std::move(series.steady_times))},
      {"mode_fits", std::move(fits)},
  };
}

JobKind growth_functions_job_kind() {
  return {"growth_functions", "Growth functions of N, M and Q_m for a unit step or impulse wind (CR-326 §III.B)",
          &run_growth_functions_job, &plots::growth_function_plots, &figure_from_result<plots::growth_function_figure>, &csv::growth_functions_tables,
          {"growth_functions", "growth_functions_impulse"}, &estimate_growth_functions_job};
}

}  // namespace aeroresp::api
