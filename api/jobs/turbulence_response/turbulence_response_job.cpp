#include "api/jobs/turbulence_response/turbulence_response_job.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "api/jobs/cached_kernels.hpp"
#include "api/inputs/extremes_json.hpp"
#include "api/inputs/field_reader.hpp"
#include "api/inputs/representations_json.hpp"
#include "api/validation/problem.hpp"
#include "api/validation/problem_types.hpp"
#include "api/jobs/result_warnings.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "api/jobs/job_kinds.hpp"
#include "api/jobs/turbulence_response/turbulence_response_plots.hpp"
#include "api/jobs/turbulence_response/turbulence_response_tables.hpp"
#include "core/dynamics/gust_entry_response.hpp"
#include "core/frequency_domain/frequency_response.hpp"
#include "core/frequency_domain/frequency_response_check.hpp"
#include "core/frequency_domain/immersion_adequacy.hpp"
#include "core/frequency_domain/impulse_response_transform.hpp"
#include "core/frequency_domain/turbulence_response.hpp"
#include "core/statistics/spectral_statistics.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;
using aero::Representation;

// sigma_mps or scale_m: a number, or {"altitude_m": [...], "values": [...]} read at the band's
// altitude by the core's rules (wind::AltitudeTable).
double spectrum_parameter(const json& value, double altitude_m, const std::string& pointer) {
  if (value.is_number()) return value.get<double>();
  const wind::AltitudeTable table{value.at("altitude_m").get<std::vector<double>>(),
                                  value.at("values").get<std::vector<double>>()};
  return with_parameter_pointer(pointer, [&] { return table.at(altitude_m); });
}

std::vector<std::string> default_coordinates(const vehicle::VehicleBand& band) {
  std::vector<std::string> c{"phi"};
  for (std::size_t i = 0; i < band.bending_modes.size(); ++i) c.push_back("eta" + std::to_string(i + 1));
  c.push_back("beta_c");
  c.push_back("alpha");
  c.push_back("q_alpha");
  return c;
}

// The check of H three ways (response::check_frequency_response) on the band's cached
// impulsive responses.
json check_json(JobContext& context, const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
                const std::vector<Representation>& reps, const std::vector<std::string>& coordinates,
                const std::vector<double>& grid) {
  using response::FrequencyResponseCheck;
  dynamics::GustEntryOptions kernel;
  const auto kernels =
      cached_band_impulse_responses(context, vehicle, band, reps, FrequencyResponseCheck::kRecordS, kernel);
  const FrequencyResponseCheck check = response::check_frequency_response(vehicle, band, reps, coordinates, grid, kernels);
  json time_domain = json::object(), resolvent = json::object();
  for (const auto rep : reps) {
    const std::string code(aero::representation_code(rep));
    time_domain[code] = check.impulsive_response_transform.at(rep);
    resolvent[code] = check.lu_resolvent.at(rep);
  }
  return {{"frequencies_hz", check.frequency_hz},
          {"tolerance", FrequencyResponseCheck::kTolerance},
          {"impulsive_response_transform", std::move(time_domain)},
          {"lu_resolvent", std::move(resolvent)},
          {"record_s", check.record_s},
          {"agrees", check.agrees}};
}

}  // namespace

TurbulenceSetup setup_turbulence_response(const json& job) {
  TurbulenceSetup setup;
  setup.vehicle = resolve_job_vehicle(job, "flight_times_s");
  setup.inline_vehicle = job.at("vehicle").is_object();
  const JobRepresentations representations = read_job_representations_and_reference(job);
  setup.reps = representations.reps;
  setup.reference_code = representations.reference;
  setup.reference = *aero::parse_representation(setup.reference_code);
  const json& spec = job.at("spectrum");
  setup.form = *wind::parse_turbulence_form(spec.value("form", std::string("von_karman")));
  const json& fq = job.at("frequency_hz");
  setup.f_from = fq.at("from").get<double>();
  setup.f_to = fq.at("to").get<double>();
  setup.count = fq.value("count", std::size_t{2000});
  setup.logarithmic = fq.value("spacing", std::string("log")) == "log";
  setup.grid = with_parameter_pointer("/frequency_hz", [&] {
    return response::frequency_grid(setup.f_from, setup.f_to, setup.count, setup.logarithmic);
  });
  const json exceedance = job.value("exceedance", json::object());
  setup.duration_s = exceedance.value("duration_s", 10.0);
  setup.probability = exceedance.value("probability", 0.01);
  with_parameter_pointer("/exceedance", [&] { statistics::validate_exceedance(setup.duration_s, setup.probability); });
  setup.with_spectra = job.value("include_spectra", true);
  setup.stride = job.value("output_stride", std::size_t{1});
  setup.verify = job.value("verify", true);
  if (job.contains("coordinates")) setup.asked_coordinates = job.at("coordinates").get<std::vector<std::string>>();
  const auto& times = job.at("flight_times_s");
  for (std::size_t b = 0; b < times.size(); ++b) {
    TurbulenceBand tb;
    tb.band = &resolve_band_at(*setup.vehicle, times[b].get<double>(), "/flight_times_s/" + std::to_string(b));
    tb.coordinates = setup.asked_coordinates ? *setup.asked_coordinates : default_coordinates(*tb.band);
    const auto model = dynamics::model_outline(*tb.band);  // naming an output reads no matrix
    tb.states = 2 * static_cast<std::size_t>(model.size());
    // Each coordinate on its own, so a missing one is named by its index, not found in a message.
    for (std::size_t i = 0; i < tb.coordinates.size(); ++i) {
      try {
        (void)response::output_map(model, *tb.band, {tb.coordinates[i]}, setup.vehicle->stations);
      } catch (const std::invalid_argument& e) {
        invalid_value("/coordinates/" + std::to_string(i), e.what());
      }
    }
    tb.spectrum = {setup.form, spectrum_parameter(spec.at("sigma_mps"), tb.band->altitude_m, "/spectrum/sigma_mps"),
                   spectrum_parameter(spec.at("scale_m"), tb.band->altitude_m, "/spectrum/scale_m")};
    with_parameter_pointer("/spectrum", [&] { tb.spectrum.validate(); });
    setup.bands.push_back(std::move(tb));
  }
  return setup;
}

JobEstimate estimate_turbulence_response(const TurbulenceSetup& setup) {
  // Per band, representation and frequency: the forcing transform and a modal solve of the
  // band's states for the outputs (about 1.2 us); the check, a 60 s impulsive response per
  // representation and 16 frequencies three ways (about 0.17 s), dominates the example.
  // Calibrated on the example (3 bands, 2,000 frequencies: 1.57 s; 20,000: 1.77 s).
  JobEstimate estimate;
  estimate.result_bytes = 4000.0;
  const double reps = static_cast<double>(setup.reps.size());
  const double kept = setup.with_spectra ? std::ceil(static_cast<double>(setup.count) / static_cast<double>(setup.stride)) : 0.0;
  double segments = 0.0;
  for (const auto& seg : setup.vehicle->body.segments()) segments += seg.carries_wind_force() ? 1.0 : 0.0;
  for (const TurbulenceBand& tb : setup.bands) {
    const double n = static_cast<double>(tb.states);
    const double outputs = static_cast<double>(tb.coordinates.size());
    // The forcing transform sums the body's lifting regions at every frequency.
    estimate.work += reps * static_cast<double>(setup.count) * (0.7 + 0.012 * n * outputs) * (1.0 + segments / 20.0) +
              n * n * n * 0.05 + 5000.0;
    if (setup.verify) {
      // The check's 60 s impulsive responses (api/jobs/cached_kernels.hpp) and its 16 frequencies.
      const BandKernelSize kernel = band_kernel_size(*setup.vehicle, *tb.band, response::FrequencyResponseCheck::kRecordS);
      estimate.work += reps * (kernel.work + 50000.0);
      estimate.memory_bytes = std::max(estimate.memory_bytes, reps * kernel.memory_bytes);
    }
    estimate.memory_bytes += reps * outputs * static_cast<double>(setup.count) * 8.0 * 6.0;
    estimate.result_bytes += reps * outputs * 900.0 + kept * (2.0 + reps * outputs * 3.0) * 24.0;
  }
  estimate.work_pointer = "/frequency_hz/count";
  estimate.size_pointer = setup.with_spectra ? "/output_stride" : "/frequency_hz/count";
  return estimate;
}

namespace {

// Per representation and output: rms, zero-crossing rate, exceedance level and the variance
// budget; with spectra, |H|, its phase and the output PSD at every stride-th frequency.
struct SpectralStatisticsJson {
  json rms = json::object(), zero_crossing_rate = json::object(), statistics = json::object(),
       levels = json::object(), abs_levels = json::object(), frequency_response = json::object(), psd = json::object();
};

SpectralStatisticsJson spectral_statistics_json(const response::BandTurbulenceResponse& r, const TurbulenceSetup& setup) {
  SpectralStatisticsJson out;
  for (const auto& [rep, spectra] : r.representations) {
    const std::string code(aero::representation_code(rep));
    for (std::size_t i = 0; i < r.outputs.names.size(); ++i) {
      const auto& name = r.outputs.names[i];
      const auto& st = spectra.statistics[i];
      const double level = statistics::level_exceeded(st.rms, st.zero_crossing_rate_hz, setup.duration_s, setup.probability);
      out.rms[code][name] = finite_or_null(st.rms);
      out.zero_crossing_rate[code][name] = finite_or_null(st.zero_crossing_rate_hz);
      out.levels[code][name] = finite_or_null(level);
      // |y|: a crossing of +y or of -y, twice the rate for the symmetric Gaussian response.
      out.abs_levels[code][name] = finite_or_null(
          statistics::level_exceeded(st.rms, 2.0 * st.zero_crossing_rate_hz, setup.duration_s, setup.probability));
      out.statistics[code][name] = {{"rms", finite_or_null(st.rms)},
                                    {"variance_in_grid", st.m0.in_grid},
                                    {"variance_below_grid", st.m0.below_grid},
                                    {"variance_above_grid", finite_or_null(st.m0.above_grid)},
                                    {"variance_quadrature_error", st.m0.quadrature_error},
                                    {"tail_exponent", finite_or_null(st.tail_exponent)},
                                    {"zero_crossing_rate_hz", finite_or_null(st.zero_crossing_rate_hz)},
                                    {"zero_crossing_rate_in_grid_only", st.zero_crossing_rate_in_grid_only},
                                    {"level_exceeded", finite_or_null(level)}};
      if (!setup.with_spectra) continue;
      std::vector<double> mag, phase, psd;
      for (std::size_t k = 0; k < setup.grid.size(); k += setup.stride) {
        const auto h = spectra.frequency_response(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
        mag.push_back(std::abs(h));
        phase.push_back(std::arg(h) * 180.0 / std::numbers::pi);
        psd.push_back(spectra.psd[i][k]);
      }
      out.frequency_response[code][name] = {{"magnitude", std::move(mag)}, {"phase_deg", std::move(phase)}};
      out.psd[code][name] = std::move(psd);
    }
  }
  return out;
}

// The rms and exceedance-level ratios against the reference representation.
json ratios_json(const response::BandTurbulenceResponse& r, const TurbulenceSetup& setup) {
  json ratio_rms = json::object(), ratio_level = json::object();
  const auto& ref = r.representations.at(setup.reference);
  for (const auto& [rep, spectra] : r.representations) {
    const std::string code(aero::representation_code(rep));
    for (std::size_t i = 0; i < r.outputs.names.size(); ++i) {
      const auto& name = r.outputs.names[i];
      const double a = spectra.statistics[i].rms, e = ref.statistics[i].rms;
      ratio_rms[code][name] = finite_or_null(a / e);
      const double la = statistics::level_exceeded(a, spectra.statistics[i].zero_crossing_rate_hz, setup.duration_s, setup.probability);
      const double le = statistics::level_exceeded(e, ref.statistics[i].zero_crossing_rate_hz, setup.duration_s, setup.probability);
      ratio_level[code][name] = le > 0.0 ? finite_or_null(la / le) : json(nullptr);
    }
  }
  return {{"reference", setup.reference_code}, {"rms", std::move(ratio_rms)}, {"level_exceeded", std::move(ratio_level)}};
}

// Whether instantaneous immersion suffices, per coordinate and mode (response::immersion_adequacy).
json adequacy_json(const response::BandTurbulenceResponse& r, const TurbulenceSetup& setup) {
  json table = json::array();
  for (const auto& row : response::immersion_adequacy(r, setup.reference)) {
    json mode_rows = json::array();
    for (const auto& m : row.modes) {
      mode_rows.push_back({{"mode", m.mode},
                           {"frequency_hz", m.frequency_hz},
                           {"magnitude_ratio", finite_or_null(m.magnitude_ratio)},
                           {"phase_difference_deg", finite_or_null(m.phase_difference_deg)},
                           {"relative_difference", finite_or_null(m.relative_difference)},
                           {"suffices", m.suffices}});
    }
    table.push_back({{"coordinate", row.coordinate},
                     {"rms_ratio", finite_or_null(row.rms_ratio)},
                     {"first_difference_hz", row.first_difference_hz ? json(*row.first_difference_hz) : json(nullptr)},
                     {"suffices", row.suffices},
                     {"modes", std::move(mode_rows)}});
  }
  return {{"reference", setup.reference_code}, {"tolerance", response::kImmersionTolerance}, {"rows", std::move(table)}};
}

json band_json(JobContext& context, const TurbulenceSetup& setup, const TurbulenceBand& tb,
               const response::BandTurbulenceResponse& r) {
  const vehicle::VehicleBand& band = *tb.band;
  SpectralStatisticsJson s = spectral_statistics_json(r, setup);
  json steady = json::object();
  for (std::size_t i = 0; i < r.outputs.names.size(); ++i) {
    steady[r.outputs.names[i]] = r.steady_state[i] ? json(*r.steady_state[i]) : json(nullptr);
  }
  json modes = json::array();
  for (const auto& m : r.modes) modes.push_back({{"mode", m.label}, {"frequency_hz", m.frequency_hz}, {"damping_ratio", m.damping_ratio}});
  json out = {{"flight_time_s", band.flight_time_s},
              {"altitude_m", band.altitude_m},
              {"velocity_mps", band.velocity_mps},
              {"mach", band.mach},
              {"dynamic_pressure_pa", band.dynamic_pressure_pa},
              {"spectrum", {{"form", wind::turbulence_form_code(setup.form)},
                            {"sigma_mps", tb.spectrum.sigma_mps},
                            {"scale_m", tb.spectrum.scale_m},
                            {"zero_frequency_psd", tb.spectrum.zero_frequency_psd(band.velocity_mps)}}},
              {"rms", std::move(s.rms)},
              {"zero_crossing_rate_hz", std::move(s.zero_crossing_rate)},
              {"exceedance", {{"duration_s", setup.duration_s}, {"probability", setup.probability}, {"level", std::move(s.levels)},
                              {"abs_level", std::move(s.abs_levels)}}},
              {"statistics", std::move(s.statistics)},
              {"ratios", ratios_json(r, setup)},
              {"steady_state", std::move(steady)},
              {"modes", std::move(modes)}};
  if (setup.reference != Representation::InstantaneousImmersion &&
      r.representations.count(Representation::InstantaneousImmersion) > 0) {
    out["adequacy"] = adequacy_json(r, setup);
  }
  if (setup.verify) out["check"] = check_json(context, *setup.vehicle, band, setup.reps, tb.coordinates, setup.grid);
  if (setup.with_spectra) {
    std::vector<double> f_out, s_out;
    for (std::size_t k = 0; k < setup.grid.size(); k += setup.stride) {
      f_out.push_back(setup.grid[k]);
      s_out.push_back(r.input_psd[k]);
    }
    out["frequency_hz"] = std::move(f_out);
    out["input_psd"] = std::move(s_out);
    out["frequency_response"] = std::move(s.frequency_response);
    out["psd"] = std::move(s.psd);
  }
  return out;
}

}  // namespace

namespace {

// An unstable band has no stationary response: every statistic of it is null, and `reason` says why.
void withhold_turbulence_statistics(json& band, const std::string& reason) {
  const auto null_leaves = [](json& per_rep) {
    for (auto& [rep, per_coordinate] : per_rep.items()) {
      for (auto& [name, value] : per_coordinate.items()) value = nullptr;
    }
  };
  null_leaves(band["rms"]);
  null_leaves(band["zero_crossing_rate_hz"]);
  null_leaves(band["exceedance"]["level"]);
  null_leaves(band["exceedance"]["abs_level"]);
  null_leaves(band["ratios"]["rms"]);
  null_leaves(band["ratios"]["level_exceeded"]);
  for (auto& [rep, per_coordinate] : band["statistics"].items()) {
    for (auto& [name, entry] : per_coordinate.items()) {
      for (const char* key : {"rms", "zero_crossing_rate_hz", "level_exceeded"}) entry[key] = nullptr;
    }
  }
  band.erase("adequacy");
  band["reason"] = reason;
}

}  // namespace

json run_turbulence_response(const TurbulenceSetup& setup, JobContext& context) {
  json bands = json::array();
  json units = json::object();
  json warnings = json::array();
  std::vector<const vehicle::VehicleBand*> used;
  for (const TurbulenceBand& tb : setup.bands) used.push_back(tb.band);
  add_vehicle_warnings(warnings, setup.inline_vehicle, *setup.vehicle, used);
  for (std::size_t b = 0; b < setup.bands.size(); ++b) {
    const TurbulenceBand& tb = setup.bands[b];
    const response::BandTurbulenceResponse r =
        response::band_turbulence_response(*setup.vehicle, *tb.band, tb.spectrum, setup.reps, tb.coordinates, setup.grid);
    for (std::size_t i = 0; i < r.outputs.names.size(); ++i) units[r.outputs.names[i]] = r.outputs.units[i];
    json band = band_json(context, setup, tb, r);
    const dynamics::Stability stability =
        band_stability(dynamics::assemble_equations_of_motion(*tb.band, setup.vehicle->body));
    band["stability"] = stability_json(stability);
    if (!stability.stable) {
      const std::string pointer = "/flight_times_s/" + std::to_string(b);
      add_unstable_band_warning(warnings, stability, tb.band->flight_time_s, pointer);
      withhold_turbulence_statistics(band, unstable_reason(stability, tb.band->flight_time_s));
    }
    bands.push_back(std::move(band));
    context.progress(static_cast<double>(b + 1) / static_cast<double>(setup.bands.size()));
  }
  json descriptions = json::object();
  if (setup.asked_coordinates) add_bending_moment_notes(descriptions, warnings, *setup.asked_coordinates, "/coordinates");
  json result = {{"kind", "turbulence_response"},
          {"warnings", std::move(warnings)},
          {"vehicle", setup.vehicle->name},
          {"normalisation",
           "one-sided: int_0^inf S(f) df = sigma^2, S(f) = Phi(2 pi f / U) 2 pi / U (frozen turbulence at the band "
           "velocity U); PSDs in unit^2/Hz, H per (m/s) of lateral wind"},
          {"frequency_grid", {{"from_hz", setup.f_from}, {"to_hz", setup.f_to}, {"count", setup.count},
                              {"spacing", setup.logarithmic ? "log" : "linear"}, {"output_stride", setup.stride}}},
          {"units", std::move(units)},
          {"bands", std::move(bands)}};
  if (!descriptions.empty()) result["descriptions"] = std::move(descriptions);
  return result;
}

JobEstimate estimate_turbulence_response_job(const json& job) {
  return estimate_turbulence_response(setup_turbulence_response(job));
}

json run_turbulence_response_job(const json& job, JobContext& context) {
  return run_turbulence_response(setup_turbulence_response(job), context);
}

JobKind turbulence_response_job_kind() {
  return {"turbulence_response", "Continuous turbulence (von Karman, Dryden) with penetration: |H|, PSDs, rms, N0, exceedance",
          &run_turbulence_response_job, &plots::turbulence_response_plots, &figure_from_result<plots::turbulence_response_figure>, &csv::turbulence_response_tables,
          {"turbulence_response"}, &estimate_turbulence_response_job};
}

}  // namespace aeroresp::api
