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
  setup.vehicle = resolve_job_vehicle(job);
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

json run_growth_functions_job(const json& job, JobContext& context) {
  const GrowthSetup setup = setup_growth_functions(job);
  const auto& vehicle = setup.vehicle;
  const auto& band = *setup.band;
  const double dt = setup.dt;
  const std::size_t every = setup.every;
  const bool impulse = setup.impulse;
  const auto input = impulse ? aero::WindInput::Impulse : aero::WindInput::Step;
  const std::vector<aero::Representation>& reps = setup.reps;
  const aero::GrowthMethod method = setup.method;
  const double samples = setup.samples;

  const auto shapes = band.mode_shapes();
  const aero::GrowthFunctions growth(vehicle->body,
                                     {band.mach, band.velocity_mps, band.dynamic_pressure_pa}, band.cg_station_m,
                                     shapes, method);

  std::vector<double> times;
  for (std::size_t i = 0; i < static_cast<std::size_t>(samples); ++i) times.push_back(dt * static_cast<double>(i));
  std::vector<double> output_times;
  for (std::size_t i = 0; i < times.size(); i += every) output_times.push_back(times[i]);

  json series = json::object();
  json steady_times = json::object();
  const json band_material = context.has_cache() ? band_key_material(*vehicle, band) : json();
  for (std::size_t rep_index = 0; rep_index < reps.size(); ++rep_index) {
    const auto rep = reps[rep_index];
    context.progress(static_cast<double>(rep_index) / static_cast<double>(reps.size()));
    const std::string code(aero::representation_code(rep));
    if (rep == aero::Representation::InstantaneousImmersion && impulse) {
      series[code] = {{"delta", forces_json(growth.immersion_impulse_weights())}};
      continue;
    }
    const auto s = cached_growth_series(context, band_material, method, rep, input, dt, times.size(),
                                        [&] { return growth.series(rep, input, times); });
    auto decimate = [&](const std::vector<double>& v) {
      std::vector<double> out;
      out.reserve(output_times.size());
      for (std::size_t i = 0; i < v.size(); i += every) out.push_back(v[i]);
      return out;
    };
    json q = json::array();
    for (const auto& qm : s.modal) q.push_back(decimate(qm));
    series[code] = {{"N", decimate(s.normal_force)}, {"M", decimate(s.moment)}, {"Q", std::move(q)}};
    if (rep != aero::Representation::InstantaneousImmersion) steady_times[code] = growth.steady_time_s(rep);
  }

  const auto e = growth.events();
  json fits = json::array();
  for (std::size_t m = 0; m < growth.mode_fits().size(); ++m) {
    json regions = json::array();
    for (const auto& f : growth.mode_fits()[m]) {
      regions.push_back({{"x_start_m", f.x_start_m}, {"x_end_m", f.x_end_m}, {"a", f.a}, {"b_per_m", f.b},
                         {"c_per_m2", f.c}, {"max_abs_error", f.max_abs_error}});
    }
    fits.push_back({{"mode", m + 1}, {"regions", std::move(regions)}});
  }
  const std::string per = impulse ? "((m/s)*s)" : "(m/s)";
  json warnings = json::array();
  add_vehicle_warnings(warnings, job, *vehicle, {&band});
  return {
      {"kind", "growth_functions"},
      {"warnings", std::move(warnings)},
      {"vehicle", vehicle->name},
      {"flight_time_s", band.flight_time_s},
      {"input", impulse ? "impulse" : "step"},
      {"method", method == aero::GrowthMethod::ClosedForm ? "closed_form" : "quadrature"},
      {"flow",
       {{"mach", band.mach},
        {"velocity_mps", band.velocity_mps},
        {"dynamic_pressure_pa", band.dynamic_pressure_pa},
        {"altitude_m", band.altitude_m},
        {"cg_station_m", band.cg_station_m}}},
      {"units", {{"time_s", "s"}, {"N", "N/" + per}, {"M", "N*m/" + per}, {"Q", "N/" + per},
                 {"delta", "N*s/((m/s)*s) for N and Q, N*m*s/((m/s)*s) for M"}}},
      {"time_s", output_times},
      {"series", std::move(series)},
      {"steady_state", forces_json(growth.steady_state())},
      {"events",
       {{"region_entry_s", e.region_entry_s},
        {"region_exit_s", e.region_exit_s},
        {"total_immersion_s", e.total_immersion_s},
        {"steady_s", std::move(steady_times)}}},
      {"mode_fits", std::move(fits)},
  };
}

JobKind growth_functions_job_kind() {
  return {"growth_functions", "Growth functions of N, M and Q_m for a unit step or impulse wind (CR-326 §III.B)",
          &run_growth_functions_job, &plots::growth_function_plots, &figure_from_result<plots::growth_function_figure>, &csv::growth_functions_tables,
          {"growth_functions", "growth_functions_impulse"}, &estimate_growth_functions_job};
}

}  // namespace aeroresp::api
