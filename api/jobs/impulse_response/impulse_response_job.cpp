#include "api/jobs/impulse_response/impulse_response_job.hpp"

#include <algorithm>
#include <cmath>

#include "api/jobs/cached_kernels.hpp"
#include "api/inputs/field_reader.hpp"
#include "api/inputs/representations_json.hpp"
#include "api/jobs/result_json.hpp"
#include "api/jobs/job_cost.hpp"
#include "api/validation/problem.hpp"
#include "api/jobs/result_warnings.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "api/jobs/job_kinds.hpp"
#include "api/jobs/impulse_response/impulse_response_plots.hpp"
#include "api/jobs/impulse_response/impulse_response_tables.hpp"
#include "core/aero/growth_functions.hpp"
#include "core/dynamics/equations_of_motion.hpp"
#include "core/dynamics/gust_entry_response.hpp"
#include "core/response/output_kernel.hpp"
#include "core/dynamics/modal_analysis.hpp"
#include "core/dynamics/response_events.hpp"
#include "core/dynamics/trajectory_sampling.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

constexpr double kMaxOutputSamples = 1.0e6;

// Coordinates reported: the physical ones (the control auxiliaries N, P are internal).
bool reported(const std::string& name) { return name != "beta_c_dd" && name != "beta_c_4d"; }

const char* event_name(dynamics::EventType t) {
  switch (t) {
    case dynamics::EventType::Max: return "MAX";
    case dynamics::EventType::Min: return "MIN";
    case dynamics::EventType::Cross: return "CROSS";
  }
  return "?";
}

// Everything the integration needs, read and checked: what the submission-time check runs.
struct ImpulseSetup {
  std::shared_ptr<const vehicle::Vehicle> vehicle;
  const vehicle::VehicleBand* band = nullptr;
  bool impulse = true;
  double duration = 0.0;
  double output_dt = 0.0;
  dynamics::GustEntryOptions settings;
  std::vector<aero::Representation> reps;
  dynamics::SecondOrderModel model;
  // Load indicators asked for besides the model's coordinates.
  std::vector<response::OutputCoordinate> indicators;
};

ImpulseSetup setup_impulse_response(const json& job) {
  ImpulseSetup setup;
  setup.vehicle = resolve_job_vehicle(job, "flight_time_s");
  setup.band = &resolve_band(*setup.vehicle, job);
  const auto& band = *setup.band;
  setup.impulse = job.at("input").get<std::string>() == "impulse";
  const double duration = setup.duration = job.value("duration_s", 20.0);
  const double output_dt = setup.output_dt = job.value("output_dt_s", 0.01);
  if (duration / output_dt + 1.0 > kMaxOutputSamples) {
    invalid_value("/output_dt_s", "duration_s / output_dt_s gives more than 1e6 output samples per coordinate");
  }
  dynamics::GustEntryOptions& settings = setup.settings;
  settings.duration_s = duration;
  settings.integrator =
      job.value("integrator", std::string("exact")) == "rk4-paper" ? dynamics::Integrator::Rk4Paper : dynamics::Integrator::Exact;
  settings.schedule = band.rk4_schedule;
  if (job.value("hold", std::string("quadratic")) == "first_order") settings.set_hold(dynamics::ForcingHold::FirstOrder);
  settings.rk4_refinement = static_cast<int>(FieldReader(job).integer_or("rk4_refinement", 1, 1, 1000));
  settings.coarse_dt_s = std::min(0.004, output_dt);
  with_parameter_pointer("", [&] { settings.validate(); });

  setup.reps = read_job_representations(job).reps;

  try {
    setup.model = dynamics::assemble_equations_of_motion(band, setup.vehicle->body);
  } catch (const std::invalid_argument& e) {
    invalid_value("/vehicle", e.what());
  }
  if (job.contains("load_indicators")) {
    const auto& list = job.at("load_indicators");
    if (!list.is_array()) invalid_value("/load_indicators", "'load_indicators' must be an array of names");
    for (std::size_t c = 0; c < list.size(); ++c) {
      const std::string pointer = "/load_indicators/" + std::to_string(c);
      if (!list[c].is_string()) invalid_value(pointer, "a load indicator is a name");
      const auto name = list[c].get<std::string>();
      if (setup.model.index_of(name) >= 0) {
        invalid_value(pointer, "'" + name + "' is a model coordinate, reported anyway");
      }
      if (const auto problem = response::coordinate_problem(setup.model, band, setup.vehicle->stations, name)) {
        invalid_value(pointer, *problem);
      }
      setup.indicators.push_back(*response::output_coordinate(setup.model, band, name, setup.vehicle->stations));
    }
  }
  return setup;
}

}  // namespace

JobEstimate estimate_impulse_response_job(const json& job) {
  const ImpulseSetup setup = setup_impulse_response(job);
  // Per representation: the integration (api/jobs/cached_kernels.hpp: steps, states, the body's
  // lifting segments), and the resampling of every coordinate at output_dt_s. Result: every
  // coordinate's history at output_dt_s. Memory: one trajectory at a time, with its encoding.
  const double reps = static_cast<double>(setup.reps.size());
  const double samples = std::floor(setup.duration / setup.output_dt) + 1.0;
  const double coordinates = static_cast<double>(setup.model.size() + setup.indicators.size());
  const BandKernelSize kernel = band_kernel_size(*setup.vehicle, *setup.band, setup.settings);
  JobEstimate estimate;
  estimate.work = reps * (kernel.work + coordinates * samples * 0.5);
  // Turning points (include_events): at most two per period of the fastest mode (and the control
  // roots, a few Hz), about 60 bytes each.
  double fastest_hz = 5.0;
  for (const auto& mode : setup.band->bending_modes) fastest_hz = std::max(fastest_hz, mode.frequency_hz);
  for (const auto& mode : setup.band->slosh_modes) fastest_hz = std::max(fastest_hz, mode.frequency_hz);
  const double events = job.value("include_events", true) ? 2.0 * fastest_hz * setup.duration + 8.0 : 0.0;
  estimate.result_bytes = 8000.0 + reps * coordinates * (samples * 22.0 + 400.0 + events * 60.0);
  estimate.memory_bytes = kernel.memory_bytes * 1.5 + reps * coordinates * samples * 8.0;
  estimate.work_pointer = "/duration_s";
  estimate.size_pointer = "/output_dt_s";
  estimate.memory_pointer = setup.settings.integrator == dynamics::Integrator::Rk4Paper ? "/rk4_refinement" : "/duration_s";
  return estimate;
}

namespace {

// One representation's part of the result: histories at the output times, decay, the jump at
// t = 0+, turning points, and the load indicators (with an impulse's deltas apart).
struct RepresentationJson {
  json responses = json::object(), events = json::object(), decay = json::object(), initial = json::object(),
       deltas = json::object();
};

RepresentationJson representation_json(const ImpulseSetup& setup, const dynamics::GustEntryResponse& r,
                                       const std::vector<double>& output_times, bool with_events) {
  const dynamics::SecondOrderModel& model = setup.model;
  const auto n = static_cast<Eigen::Index>(model.size());
  const auto& traj = r.trajectory;
  RepresentationJson out;
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& name = model.coordinates[static_cast<std::size_t>(i)];
    if (!reported(name)) continue;
    const Eigen::RowVectorXd value = traj.states.row(i), rate = traj.states.row(n + i);
    out.responses[name] = dynamics::hermite_resample(traj.time_s, value, rate, output_times);
    const double peak = value.cwiseAbs().maxCoeff();
    out.decay[name] = peak > 0.0 ? std::abs(value[value.size() - 1]) / peak : 0.0;
    out.initial[name] = r.initial_state[i];
    out.initial[name + "_dot"] = r.initial_state[n + i];
    if (with_events) {
      json list = json::array();
      for (const auto& e : dynamics::find_events(traj.time_s, value.transpose(), rate.transpose(), 1e-9 * peak)) {
        list.push_back({{"t_s", e.time_s}, {"value", e.value}, {"type", event_name(e.type)}});
      }
      out.events[name] = std::move(list);
    }
  }
  // Load indicators: y = c x + a z'' (+ d for a step wind) for t > 0; an impulse's deltas
  // (an acceleration's, the flow angle's) are reported apart, as weights at t = 0.
  for (const auto& indicator : setup.indicators) {
    auto k = response::output_history(r, indicator, setup.output_dt, output_times.size(), !setup.impulse);
    double peak = 0.0;
    for (const double v : k.samples) peak = std::max(peak, std::abs(v));
    out.decay[indicator.name] = peak > 0.0 ? std::abs(k.samples.back()) / peak : 0.0;
    if (setup.impulse) out.deltas[indicator.name] = k.delta;
    out.responses[indicator.name] = std::move(k.samples);
  }
  return out;
}

json steady_state_json(const dynamics::SecondOrderModel& model, const aero::GrowthFunctions& growth,
                       aero::WindInput input) {
  const auto s = dynamics::steady_state(model, growth, input);
  if (!s) return nullptr;
  json steady = json::object();
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(model.size()); ++i) {
    const auto& name = model.coordinates[static_cast<std::size_t>(i)];
    if (reported(name)) steady[i == 0 ? "y0_dot" : name] = (*s)[i];
  }
  return steady;
}

json roots_json(const dynamics::SecondOrderModel& model) {
  json roots = json::array();
  for (const auto& root : dynamics::system_roots(model)) {
    roots.push_back({{"re", root.real}, {"im", root.imag}, {"frequency_hz", root.frequency_hz},
                     {"damping_ratio", root.damping_ratio}, {"label", root.coordinate}, {"role", root.role}});
  }
  return roots;
}

std::vector<double> output_times_of(double duration, double output_dt) {
  std::vector<double> times;
  for (long k = 0;; ++k) {
    const double t = k * output_dt;
    if (t > duration + 1e-9) break;
    times.push_back(std::min(t, duration));
  }
  return times;
}

}  // namespace

json run_impulse_response_job(const json& job, JobContext& context) {
  const ImpulseSetup setup = setup_impulse_response(job);
  const auto& band = *setup.band;
  const auto input = setup.impulse ? aero::WindInput::Impulse : aero::WindInput::Step;
  const dynamics::SecondOrderModel& model = setup.model;
  const auto sys = model.state_space();
  const aero::GrowthFunctions growth = dynamics::band_growth_functions(*setup.vehicle, band);
  const std::vector<double> output_times = output_times_of(setup.duration, setup.output_dt);
  const bool with_events = job.value("include_events", true);

  const json band_material = context.has_cache() ? band_key_material(*setup.vehicle, band) : json();
  json responses = json::object(), events = json::object(), decay = json::object(), initial = json::object();
  json impulse_deltas = json::object();
  for (std::size_t rep_index = 0; rep_index < setup.reps.size(); ++rep_index) {
    const auto rep = setup.reps[rep_index];
    const std::string code(aero::representation_code(rep));
    const auto r = cached_gust_entry_response(context, band_material, rep, input, setup.settings, [&] {
      return dynamics::gust_entry_response(model, sys, growth, rep, input, setup.settings);
    });
    RepresentationJson part = representation_json(setup, r, output_times, with_events);
    if (!setup.indicators.empty() && setup.impulse) impulse_deltas[code] = std::move(part.deltas);
    responses[code] = std::move(part.responses);
    decay[code] = std::move(part.decay);
    initial[code] = std::move(part.initial);
    if (with_events) events[code] = std::move(part.events);
    context.progress(static_cast<double>(rep_index + 1) / static_cast<double>(setup.reps.size() + 1));
  }

  // An unstable band's histories are reported (they show the growth); its steady state is none.
  const dynamics::Stability stability = band_stability(model);
  json warnings = json::array();
  add_vehicle_warnings(warnings, job, *setup.vehicle, {setup.band});
  add_unstable_band_warning(warnings, stability, band.flight_time_s, "/flight_time_s");
  json descriptions = json::object();
  std::vector<std::string> indicator_names;
  for (const auto& indicator : setup.indicators) indicator_names.push_back(indicator.name);
  add_bending_moment_notes(descriptions, warnings, indicator_names, "/load_indicators");

  const std::string per = setup.impulse ? "per (m/s)*s of wind" : "per (m/s) of wind";
  json units = {{"time_s", "s"}};
  for (const auto& [group, unit] : response::model_coordinate_unit_groups()) units[group] = unit + " " + per;
  json result = {
      {"kind", "impulse_response"},
      {"vehicle", setup.vehicle->name},
      {"flight_time_s", band.flight_time_s},
      {"input", setup.impulse ? "impulse" : "step"},
      {"integrator", setup.settings.integrator == dynamics::Integrator::Exact ? "exact" : "rk4-paper"},
      {"units", units},
      {"time_s", output_times},
      {"responses", std::move(responses)},
      {"initial_conditions", std::move(initial)},
      {"steady_state", stability.stable ? steady_state_json(model, growth, input) : json(nullptr)},
      {"decay", std::move(decay)},
      {"eigenvalues", roots_json(model)},
      {"stability", stability_json(stability)},
      {"warnings", std::move(warnings)},
  };
  if (!descriptions.empty()) result["descriptions"] = std::move(descriptions);
  if (with_events) result["events"] = std::move(events);
  if (!setup.indicators.empty()) {
    json units = json::object();
    for (const auto& indicator : setup.indicators) units[indicator.name] = indicator.unit + " " + per;
    result["load_indicator_units"] = std::move(units);
    if (setup.impulse) result["load_indicator_deltas"] = std::move(impulse_deltas);
  }
  if (job.value("include_state_space", false)) {
    result["state_space"] = {{"states", model.state_names()}, {"inputs", model.inputs},
                             {"F", matrix_rows_json(sys.F)}, {"G", matrix_rows_json(sys.G)}};
  }
  return result;
}

JobKind impulse_response_job_kind() {
  return {"impulse_response", "Impulsive or indicial responses of a band's coupled model (CR-326 §III.C)",
          &run_impulse_response_job, &plots::response_plots, &figure_from_result<plots::response_figure>, &csv::impulse_response_tables,
          {"impulse_response"}, &estimate_impulse_response_job};
}

}  // namespace aeroresp::api
