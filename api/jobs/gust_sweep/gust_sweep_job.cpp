#include "api/jobs/gust_sweep/gust_sweep_job.hpp"

#include <algorithm>
#include <optional>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>

#include "api/jobs/cached_kernels.hpp"
#include "api/inputs/field_reader.hpp"
#include "api/jobs/job_cost.hpp"
#include "api/validation/problem.hpp"
#include "api/jobs/result_warnings.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "api/jobs/job_kinds.hpp"
#include "api/jobs/gust_sweep/gust_sweep_plots.hpp"
#include "api/jobs/gust_sweep/gust_sweep_tables.hpp"
#include "core/dynamics/equations_of_motion.hpp"
#include "core/gust/coupled_gust_sweep.hpp"
#include "core/response/output_coordinates.hpp"
#include "core/response/output_kernel.hpp"
#include "core/gust/gust_sweep.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxCoupledWavelengths = 2000;
constexpr double kMaxCoupledRecordS = 300.0;
// Lumps of the body's forces: each adds an event pair to every row and a line to the result's
// loads. 10,000 lump a 100 m vehicle's conic parts into centimetres, far finer than its modes.
constexpr double kMaxGustLumps = 10000.0;

// The body sections body_sections() will cut (core/gust_aero/lumped_gust_forces.cpp), counted from the
// segments alone and in floating point, so a tiny max_lump_length_m is refused before any is cut.
double gust_lump_count(const geometry::BodyOfRevolution& body, double max_lump_length_m) {
  double lumps = 0.0;
  for (const auto& seg : body.segments()) {
    lumps += seg.carries_wind_force() && max_lump_length_m > 0.0
                 ? std::max(1.0, std::ceil(seg.length_m() / max_lump_length_m - 1e-9))
                 : 1.0;
  }
  return lumps;
}

struct Sweep {
  std::string pointer;  // "/wavelength_m" or "/lb_over_lg"
  std::vector<double> wavelengths_m;
};

std::vector<double> evenly_spaced(const json& spec, const std::string& pointer) {
  const double from = spec.at("from").get<double>(), to = spec.at("to").get<double>();
  const auto count = static_cast<std::size_t>(FieldReader(spec, pointer).integer("count", 1, 20000));
  if (from > to) invalid_value(pointer + "/from", "sweep 'from' (" + spec.at("from").dump() + ") exceeds 'to' (" + spec.at("to").dump() + ")");
  if (count == 1 && from != to) invalid_value(pointer + "/count", "a sweep of count 1 needs from = to");
  if (count > 1 && from == to) invalid_value(pointer + "/to", "a sweep of " + std::to_string(count) + " values needs from < to");
  std::vector<double> v(count);
  for (std::size_t i = 0; i < count; ++i) v[i] = count == 1 ? from : from + (to - from) * static_cast<double>(i) / static_cast<double>(count - 1);
  return v;
}

Sweep sweep_from_job(const json& job, double characteristic_length_m) {
  Sweep s;
  if (job.contains("wavelength_m")) {
    s.pointer = "/wavelength_m";
    s.wavelengths_m = evenly_spaced(job.at("wavelength_m"), s.pointer);
  } else {
    s.pointer = "/lb_over_lg";
    for (double r : evenly_spaced(job.at("lb_over_lg"), s.pointer)) s.wavelengths_m.push_back(characteristic_length_m / r);
  }
  return s;
}

std::vector<aero::Representation> representations(const json& job) {
  std::vector<aero::Representation> reps;
  const json aero = job.value("aero", json("PP"));
  if (aero.is_string()) {
    reps.push_back(*aero::parse_representation(aero.get<std::string>()));
  } else {
    for (const auto& code : aero) reps.push_back(*aero::parse_representation(code.get<std::string>()));
  }
  return reps;
}

gust::GustAeroConfiguration configuration_from_job(const json& job, const vehicle::Vehicle& vehicle, aero::Representation rep) {
  gust::GustAeroConfiguration config;
  const double base_radius = 0.5 * vehicle.body.base_diameter_m();
  config.reference_area_m2 = job.value("reference_area_m2", std::numbers::pi * base_radius * base_radius);
  config.reference_length_m = job.value("reference_length_m", vehicle.body.base_diameter_m());
  config.max_lump_length_m = job.value("max_lump_length_m", 0.0);
  config.penetration = rep == aero::Representation::InstantaneousImmersion ? gust::GustPenetration::InstantaneousImmersion
                                                                            : gust::GustPenetration::Penetration;
  if (job.contains("separated_flow")) {
    for (const auto& r : job.at("separated_flow")) {
      gust::SeparatedFlowRegion region;
      region.separation_station_m = r.at("separation_station_m").get<double>();
      region.load_station_m = r.at("load_station_m").get<double>();
      if (r.contains("reattachment_station_m")) region.reattachment_station_m = r.at("reattachment_station_m").get<double>();
      region.convection_velocity_ratio = r.at("convection_velocity_ratio").get<double>();
      region.dcn_dalpha_s = r.value("dcn_dalpha_s", 0.0);
      region.dcn_dalpha_n = r.value("dcn_dalpha_n", 0.0);
      region.dcn_dy_per_m = r.value("dcn_dy_per_m", 0.0);
      region.dcma_dalpha_s = r.value("dcma_dalpha_s", 0.0);
      region.dcma_dalpha_n = r.value("dcma_dalpha_n", 0.0);
      region.dcma_dy_per_m = r.value("dcma_dy_per_m", 0.0);
      config.separated_regions.push_back(region);
    }
  }
  if (job.contains("fins")) {
    config.fins = gust::EquivalentFins{job.at("fins").at("normal_force_slope_per_rad").get<double>(),
                                       job.at("fins").at("trailing_edge_station_m").get<double>()};
  }
  return config;
}

json loads_json(const std::vector<gust::LumpedGustForce>& forces) {
  json out = json::array();
  for (const auto& f : forces) {
    out.push_back({{"source", std::string(gust::source_name(f.source))},
                   {"station_m", f.station_m},
                   {"delay_s", f.delay_s},
                   {"coefficient_n", f.coefficient_n}});
  }
  return out;
}

// Reports progress about every 5 % of the wavelengths.
class SweepProgress {
 public:
  SweepProgress(JobContext& context, std::size_t total, double start, double span)
      : context_(context), total_(total), start_(start), span_(span), every_(std::max<std::size_t>(1, (total + 19) / 20)) {}
  void done(std::size_t finished) {
    if (finished % every_ == 0 || finished == total_) context_.progress(start_ + span_ * static_cast<double>(finished) / total_);
  }

 private:
  JobContext& context_;
  std::size_t total_;
  double start_, span_;
  std::size_t every_;
};

}  // namespace

// Through the job cache: a second sweep of the same band (other wavelengths, amplitude or
// cycles) reuses the kernels.
response::ImpulseResponses coupled_impulse_responses(JobContext& context, const json& job,
                                                     const vehicle::Vehicle& vehicle,
                                                     const vehicle::VehicleBand& band,
                                                     const std::vector<aero::Representation>& reps,
                                                     double duration_s) {
  return cached_band_impulse_responses(context, job, vehicle, band, reps, duration_s,
                                       response::WindResponseOptions{}.kernel);
}

namespace {

// Everything the sweep needs, read and checked: what the submission-time check runs.
struct GustSweepSetup {
  std::shared_ptr<const vehicle::Vehicle> vehicle;
  const vehicle::VehicleBand* band = nullptr;
  int mode_number = 0;
  std::string method;
  bool coupled = false;
  std::vector<aero::Representation> reps;
  vehicle::BendingMode mode;
  double lb = 0.0;
  gust::FlowState flow;
  gust::GustAeroConfiguration config;
  gust::SingleModeGustModel model;
  Sweep sweep;
  gust::GustSweepOptions settings;
  gust::CoupledSweepOptions cs;
  double record = 0.0;  // coupled: the impulse-response record needed
  std::vector<std::string> coordinates;  // coupled: reported (model coordinates and load indicators)
  double lumps = 0.0;  // the lumped forces of the body (before separated flow and fins)
};

// The mode asked for, the method and the representations, each checked against the band.
void read_mode_and_method(const json& job, GustSweepSetup& setup) {
  const auto& band = *setup.band;
  // Read as a 64-bit integer: 2^31 or 2^53 must not wrap into a valid (or negative) index.
  const std::int64_t mode_asked = FieldReader(job).integer("mode", 1);
  if (mode_asked > static_cast<std::int64_t>(band.bending_modes.size())) {
    invalid_value("/mode", "band " + json(band.flight_time_s).dump() + " s has " + std::to_string(band.bending_modes.size()) +
                           " bending modes, not " + std::to_string(mode_asked));
  }
  setup.mode_number = static_cast<int>(mode_asked);
  setup.method = job.value("method", std::string("single_mode"));
  setup.coupled = setup.method == "coupled";
  setup.reps = representations(job);
  if (!setup.coupled) {
    if (setup.reps.size() != 1 || setup.reps[0] == aero::Representation::PenetrationWithLiftGrowth) {
      invalid_value("/aero", "single_mode takes one of PP or II (the report's loads are quasi-steady: no lift growth)");
    }
  } else {
    for (const char* field : {"separated_flow", "fins", "entry_state", "solution"}) {
      if (job.contains(field)) {
        invalid_value("/" + std::string(field), std::string(field) + " is part of the single-mode model only; the coupled model's forcing is the "
                                                "attached-flow slender-body growth functions");
      }
    }
  }
}

// The single-mode gust model of the mode (its lumped forces, damping and stiffness): every row's
// force and resonance come from it, whichever the method. Refuses a body cut into too many lumps
// and a mode that is not damped (0 < zeta_T < 1).
void build_single_mode_model(const json& job, GustSweepSetup& setup) {
  const auto& vehicle = *setup.vehicle;
  const auto& band = *setup.band;
  setup.mode = band.bending_modes[static_cast<std::size_t>(setup.mode_number - 1)];
  if (job.contains("structural_damping_ratio")) setup.mode.damping_ratio = job.at("structural_damping_ratio").get<double>();
  setup.lb = job.value("characteristic_length_m", vehicle.body.length_m());
  setup.flow = gust::FlowState{band.velocity_mps, band.dynamic_pressure_pa};
  setup.config = configuration_from_job(job, vehicle, setup.reps[0]);
  setup.lumps = gust_lump_count(vehicle.body, setup.config.max_lump_length_m);
  if (!(setup.lumps <= kMaxGustLumps)) {
    char count[32];
    std::snprintf(count, sizeof count, "%.4g", setup.lumps);
    invalid_value("/max_lump_length_m", "max_lump_length_m cuts the body into " + std::string(count) + " lumps; at most " +
                           std::to_string(static_cast<long long>(kMaxGustLumps)) + ": give a longer one");
  }
  setup.model = with_parameter_pointer("", [&] {
    return gust::single_mode_gust_model(vehicle.body, setup.mode, setup.mode_number, setup.flow, setup.config);
  });
  const auto& model = setup.model;
  if (!(model.damping.total() > 0.0 && model.damping.total() < 1.0)) {
    invalid_value(job.contains("separated_flow") ? "/separated_flow" : "/mode", "total damping zeta_T = " + std::to_string(model.damping.total()) + " (structural " +
                           std::to_string(model.damping.structural) + ", aerodynamic " +
                           std::to_string(model.damping.aerodynamic) +
                           ") is not in (0, 1): the mode is aeroelastically unstable here and has no bounded gust response");
  }
}

// The wavelengths and the gust of every row (amplitude, cycles, entry state, solution).
void read_sweep_settings(const json& job, GustSweepSetup& setup) {
  setup.sweep = sweep_from_job(job, setup.lb);
  auto& settings = setup.settings;
  settings.amplitude_mps = job.at("amplitude_mps").get<double>();
  settings.cycles = job.value("cycles", 3);
  settings.characteristic_length_m = setup.lb;
  settings.time_domain = job.value("solution", std::string("closed_form")) == "time_domain";
  if (job.contains("entry_state")) {
    settings.entry = {job.at("entry_state").value("displacement_m", 0.0), job.at("entry_state").value("velocity_mps", 0.0)};
  }
}

// Coupled: the convolution's settings and the impulse-response record the longest wavelength
// needs, both bounded.
void read_coupled_record(const json& job, GustSweepSetup& setup) {
  const Sweep& sweep = setup.sweep;
  if (sweep.wavelengths_m.size() > kMaxCoupledWavelengths) {
    invalid_value(sweep.pointer + "/count", "the coupled method takes at most " + std::to_string(kMaxCoupledWavelengths) + " wavelengths");
  }
  auto& cs = setup.cs;
  if (job.contains("coupled")) {
    cs.tail_s = job.at("coupled").value("tail_s", cs.tail_s);
    cs.max_step_s = job.at("coupled").value("max_step_s", cs.max_step_s);
  }
  double record = 0.0;
  for (double l : sweep.wavelengths_m) {
    record = std::max(record, gust::coupled_record_s({setup.settings.amplitude_mps, l, setup.settings.cycles, setup.flow.velocity_mps}, cs));
  }
  if (record > kMaxCoupledRecordS) {
    invalid_value(sweep.pointer, "the longest wavelength needs a " + std::to_string(record) + " s record (cycles L_g/U + tail); at most " +
                           std::to_string(kMaxCoupledRecordS) + " s");
  }
  setup.record = record;
}

// Coupled: the coordinates reported (the job's, each checked against the band's model, or every
// model coordinate but the control's internal auxiliaries).
void read_reported_coordinates(const json& job, GustSweepSetup& setup) {
  const auto& vehicle = *setup.vehicle;
  const auto& band = *setup.band;
  const auto model_eom = dynamics::model_outline(band);  // naming an output reads no matrix
  if (job.contains("coordinates")) {
    const auto& list = job.at("coordinates");
    if (!list.is_array() || list.empty()) invalid_value("/coordinates", "'coordinates' must be a non-empty array of names");
    for (std::size_t c = 0; c < list.size(); ++c) {
      const std::string pointer = "/coordinates/" + std::to_string(c);
      if (!list[c].is_string()) invalid_value(pointer, "a coordinate is a name");
      const auto name = list[c].get<std::string>();
      if (const auto problem = response::coordinate_problem(model_eom, band, vehicle.stations, name)) {
        invalid_value(pointer, *problem);
      }
      setup.coordinates.push_back(name);
    }
  } else {
    for (const auto& name : model_eom.coordinates) {
      if (name != "beta_c_dd" && name != "beta_c_4d") setup.coordinates.push_back(name);  // control auxiliaries, internal
    }
  }
}

GustSweepSetup setup_gust_sweep(const json& job) {
  GustSweepSetup setup;
  setup.vehicle = resolve_job_vehicle(job, "flight_time_s");
  setup.band = &resolve_band(*setup.vehicle, job);
  read_mode_and_method(job, setup);
  build_single_mode_model(job, setup);
  read_sweep_settings(job, setup);
  if (setup.coupled) {
    read_coupled_record(job, setup);
    read_reported_coordinates(job, setup);
  } else if (job.contains("coordinates")) {
    invalid_value("/coordinates", "'coordinates' are reported by the coupled method only");
  }
  return setup;
}

// A row's core call, its wavelength's ParameterError pointed at the sweep's field.
gust::GustSweepRow sweep_row(const GustSweepSetup& setup, double wavelength_m) {
  try {
    return gust::single_mode_gust_row(setup.model, wavelength_m, setup.settings);
  } catch (const ParameterError& e) {
    invalid_value(e.path() == "/wavelength_m" ? setup.sweep.pointer + "/to" : e.path(), e.what());
  }
}

}  // namespace

JobEstimate estimate_gust_sweep_job(const json& job) {
  const GustSweepSetup setup = setup_gust_sweep(job);
  // Single mode: the samples of every row (about 0.3 us each in closed form, 1.8 us as RK4 steps). Coupled: the cached impulse
  // responses (about 2 s of work per 100 s of record) and, per wavelength and representation,
  // a convolution over the record at the step max_step_s for every coordinate.
  double samples = 0.0;
  for (double l : setup.sweep.wavelengths_m) samples += gust::single_mode_row_samples(setup.model, l, setup.settings);
  JobEstimate estimate;
  const double rows = static_cast<double>(setup.sweep.wavelengths_m.size());
  const double forces = static_cast<double>(setup.model.forces.size());
  // Per row besides its samples: the forces' entry and exit events sorted and marched (at least
  // three samples per interval between events), about 0.4 us per force; building the lumps,
  // about 3 us each.
  estimate.work = (setup.settings.time_domain ? 1.8 : 0.3) * samples + rows * forces * 0.4 * (1.0 + std::log2(2.0 * forces + 1.0) / 8.0) +
                  3.0 * forces + 100.0;
  // The rows and the loads: a line of about 110 bytes per lumped force.
  estimate.result_bytes = 4000.0 + 330.0 * rows + 120.0 * forces;
  // The lumps (sections, forces) and one row's events at a time; a time-domain row keeps its history.
  estimate.memory_bytes = forces * 400.0 + rows * 200.0 + (setup.settings.time_domain ? 24.0 * samples / std::max(rows, 1.0) : 0.0);
  if (setup.coupled) {
    const double coordinates = 2.0 * static_cast<double>(setup.coordinates.size());
    estimate.work += 2.0e4 * setup.record + rows * static_cast<double>(setup.reps.size()) * coordinates * setup.record / setup.cs.max_step_s * 0.01;
    estimate.result_bytes += rows * static_cast<double>(setup.reps.size()) * coordinates * 30.0;
    const BandKernelSize kernels = band_kernel_size(*setup.vehicle, *setup.band, setup.record);
    estimate.work += static_cast<double>(setup.reps.size()) * kernels.work;
    estimate.memory_bytes += static_cast<double>(setup.reps.size()) * kernels.memory_bytes;
  }
  estimate.work_pointer = estimate.size_pointer = setup.sweep.pointer;
  // The wavelength that dominates: a long one is costly by itself, many are costly together.
  if (!setup.sweep.wavelengths_m.empty() &&
      gust::single_mode_row_samples(setup.model, setup.sweep.wavelengths_m.back(), setup.settings) * rows > 4.0 * samples) {
    estimate.work_pointer = setup.sweep.pointer + "/count";
  } else {
    estimate.work_pointer = setup.sweep.pointer + (setup.sweep.pointer == "/wavelength_m" ? "/to" : "/from");
  }
  estimate.size_pointer = setup.sweep.pointer + "/count";
  if (setup.config.max_lump_length_m > 0.0 && 110.0 * forces > 0.5 * estimate.result_bytes) {
    estimate.size_pointer = estimate.work_pointer = "/max_lump_length_m";
  }
  return estimate;
}

namespace {

// The coupled sweep: each wavelength's sinusoid convolved with the cached impulsive responses of
// every representation; the rows' force and resonance come from the single-mode model, their
// max_response from the mode's coordinate of the first representation.
struct CoupledSweep {
  std::vector<gust::GustSweepRow> rows;
  std::vector<json> coordinates;  // per row: {rep: {coordinate: maximum}}
  json settings;
};

CoupledSweep run_coupled_sweep(const json& job, JobContext& context, const GustSweepSetup& setup) {
  const auto& vehicle = setup.vehicle;
  const auto& band = *setup.band;
  const gust::CoupledSweepOptions& cs = setup.cs;
  const auto model_eom = dynamics::assemble_equations_of_motion(band, vehicle->body);
  const auto kernels = coupled_impulse_responses(context, job, *vehicle, band, setup.reps, setup.record + 1e-6);
  context.progress(0.2);
  std::vector<response::OutputCoordinate> outputs;
  const std::vector<std::string>& names = setup.coordinates;
  for (const auto& name : names) outputs.push_back(*response::output_coordinate(model_eom, band, name, vehicle->stations));
  const std::string eta = "eta" + std::to_string(setup.mode_number);
  // The mode's coordinate gives each row's max_response, asked for or not.
  const bool eta_asked = std::find(names.begin(), names.end(), eta) != names.end();
  if (!eta_asked) outputs.push_back(*response::output_coordinate(model_eom, band, eta));
  // Each representation's kernels projected onto the outputs once (the sweep's prepared
  // kernels); every wavelength then samples them at its own step.
  std::map<aero::Representation, std::vector<response::OutputKernelTable>> tables;
  for (const auto rep : setup.reps) {
    auto& per_rep = tables[rep];
    for (const auto& output : outputs) per_rep.push_back(response::output_kernel_table(kernels.at(rep), output));
  }
  CoupledSweep out;
  SweepProgress progress(context, setup.sweep.wavelengths_m.size(), 0.2, 0.8);
  for (std::size_t w = 0; w < setup.sweep.wavelengths_m.size(); ++w) {
    auto row = sweep_row(setup, setup.sweep.wavelengths_m[w]);  // force, resonance
    const gust::SinusoidalGust sinusoid{setup.settings.amplitude_mps, setup.sweep.wavelengths_m[w], setup.settings.cycles,
                                        setup.flow.velocity_mps};
    json coordinates = json::object();
    bool first = true;
    for (const auto rep : setup.reps) {
      const auto maxima = gust::coupled_sinusoid_maxima(tables.at(rep), sinusoid, cs);
      json per = json::object();
      for (std::size_t c = 0; c < names.size(); ++c) {
        per[names[c]] = maxima[c].value;
        if (first && names[c] == eta) row.response = maxima[c];
      }
      if (first && !eta_asked) row.response = maxima.back();
      coordinates[std::string(aero::representation_code(rep))] = std::move(per);
      first = false;
    }
    out.rows.push_back(row);
    out.coordinates.push_back(std::move(coordinates));
    progress.done(w + 1);
  }
  out.settings = {{"tail_s", cs.tail_s}, {"max_step_s", cs.max_step_s}, {"impulse_record_s", setup.record}};
  return out;
}

json sweep_row_json(const gust::GustSweepRow& r) {
  return {{"wavelength_m", r.wavelength_m},
          {"lb_over_lg", r.lb_over_lg},
          {"gust_frequency_hz", r.gust_frequency_hz},
          {"max_generalized_force", r.generalized_force.value},
          {"max_generalized_force_time_s", r.generalized_force.time_s},
          {"max_response", r.response.value},
          {"max_response_time_s", r.response.time_s},
          {"at_resonance", r.at_resonance}};
}

// Everything but the rows: the mode, flow, damping, loads, resonance and Strouhal numbers.
json sweep_summary_json(const json& job, const GustSweepSetup& setup, const std::vector<gust::GustSweepRow>& rows) {
  const auto& band = *setup.band;
  const auto& model = setup.model;
  const auto strouhal = gust::strouhal_numbers(setup.mode_number, model.omega_rad_s, setup.lb, setup.flow.velocity_mps);
  const auto extremes = gust::extreme_force_wavelengths(rows);
  json aero_codes = json::array();
  for (auto r : setup.reps) aero_codes.push_back(std::string(aero::representation_code(r)));
  return {
      {"kind", "gust_sweep"},
      {"vehicle", setup.vehicle->name},
      {"flight_time_s", band.flight_time_s},
      {"method", setup.method},
      {"aero", aero_codes},
      {"mode", {{"number", setup.mode_number}, {"frequency_hz", setup.mode.frequency_hz}, {"generalized_mass_kg", setup.mode.generalized_mass_kg}}},
      {"velocity_mps", setup.flow.velocity_mps},
      {"dynamic_pressure_pa", setup.flow.dynamic_pressure_pa},
      {"reference_area_m2", setup.config.reference_area_m2},
      {"reference_length_m", setup.config.reference_length_m},
      {"characteristic_length_m", setup.lb},
      {"body_length_m", setup.vehicle->body.length_m()},
      {"damping", {{"structural", model.damping.structural},
                   {"aerodynamic", model.damping.aerodynamic},
                   {"total", model.damping.total()},
                   {"d_attached", model.damping_coefficients.attached},
                   {"d_separated", model.damping_coefficients.separated},
                   {"d_fins", model.damping_coefficients.fins}}},
      {"aerodynamic_stiffness_ratio", model.aerodynamic_stiffness_ratio},
      {"cycles", job.value("cycles", 3)},
      {"amplitude_mps", setup.settings.amplitude_mps},
      {"loads", loads_json(model.forces)},
      {"resonance_wavelength_m", gust::resonance_wavelength_m(model.omega_rad_s, setup.flow.velocity_mps)},
      {"strouhal", {{"actual", strouhal.actual}, {"critical", strouhal.critical}, {"optimum", strouhal.optimum}}},
      {"extreme_force_wavelengths_m", {{"max", extremes.max}, {"min", extremes.min}}},
      {"units", {{"max_generalized_force", "N (mode shape 1 at the gimbal)"},
                 {"max_response", "m at the gimbal (the mode's coordinate)"},
                 {"coordinates", "y0, eta, xi: m; phi, beta: rad"},
                 {"coefficient_n", "N per rad of gust angle W/U"}}}};
}

}  // namespace

namespace {

// The single-mode oscillator's roots, lambda = omega (-zeta +- sqrt(zeta^2 - 1)).
dynamics::Stability single_mode_stability(double omega, double zeta, int mode_number) {
  dynamics::Stability s;
  dynamics::SystemRoot r;
  if (zeta < 1.0) {
    r.real = -zeta * omega;
    r.imag = omega * std::sqrt(1.0 - zeta * zeta);
  } else {
    r.real = omega * (-zeta + std::sqrt(zeta * zeta - 1.0));
  }
  r.frequency_hz = omega / (2.0 * std::numbers::pi);
  r.damping_ratio = zeta;
  r.coordinate = "eta" + std::to_string(mode_number);
  r.role = "bending " + std::to_string(mode_number);
  s.root = r;
  s.max_real_part_per_s = r.real;
  s.stable = r.real <= 1e-9 * (1.0 + omega);
  return s;
}

}  // namespace

json run_gust_sweep_job(const json& job, JobContext& context) {
  const GustSweepSetup setup = setup_gust_sweep(job);
  std::vector<gust::GustSweepRow> core_rows;
  std::optional<CoupledSweep> coupled;
  if (setup.coupled) {
    coupled = run_coupled_sweep(job, context, setup);
    core_rows = coupled->rows;
  } else {
    core_rows.reserve(setup.sweep.wavelengths_m.size());
    SweepProgress progress(context, setup.sweep.wavelengths_m.size(), 0.0, 1.0);
    for (std::size_t i = 0; i < setup.sweep.wavelengths_m.size(); ++i) {
      core_rows.push_back(sweep_row(setup, setup.sweep.wavelengths_m[i]));
      progress.done(i + 1);
    }
  }
  json rows = json::array();
  for (std::size_t i = 0; i < core_rows.size(); ++i) {
    json row = sweep_row_json(core_rows[i]);
    if (coupled) row["coordinates"] = std::move(coupled->coordinates[i]);
    rows.push_back(std::move(row));
  }
  // The band's stability: the coupled model's roots, or the single mode's -zeta_T omega +- ...
  dynamics::Stability stability;
  if (setup.coupled) {
    stability = band_stability(dynamics::assemble_equations_of_motion(*setup.band, setup.vehicle->body));
  } else {
    stability = single_mode_stability(setup.model.omega_rad_s, setup.model.damping.total(), setup.mode_number);
  }
  json warnings = json::array();
  add_vehicle_warnings(warnings, job, *setup.vehicle, {setup.band});
  add_unstable_band_warning(warnings, stability, setup.band->flight_time_s, "/flight_time_s");
  if (!stability.stable) {  // a growing response has no maximum
    for (auto& row : rows) {
      row["max_response"] = nullptr;
      row.erase("max_response_time_s");
      if (row.contains("coordinates")) {
        for (auto& [rep, per] : row["coordinates"].items()) {
          for (auto& [name, value] : per.items()) value = nullptr;
        }
      }
    }
  }
  json result = sweep_summary_json(job, setup, core_rows);
  result["rows"] = std::move(rows);
  result["stability"] = stability_json(stability);
  json descriptions = json::object();
  if (setup.coupled) add_bending_moment_notes(descriptions, warnings, setup.coordinates, "/coordinates");
  if (!descriptions.empty()) result["descriptions"] = std::move(descriptions);
  result["warnings"] = std::move(warnings);
  if (coupled) {
    for (const auto& c : setup.coordinates) {
      if (const auto unit = response::load_indicator_unit(c)) result["units"][c] = *unit;
    }
    result["coupled"] = std::move(coupled->settings);
  }
  return result;
}

JobKind gust_sweep_job_kind() {
  return {"gust_sweep", "Sinusoidal gust wavelength sweeps for resonance (Lockheed N-3C-70-2)",
          &run_gust_sweep_job, &plots::gust_sweep_plots, &figure_from_result<plots::gust_sweep_figure>, &csv::gust_sweep_tables,
          {"gust_sweep", "gust_sweep_coupled"}, &estimate_gust_sweep_job};
}

}  // namespace aeroresp::api
