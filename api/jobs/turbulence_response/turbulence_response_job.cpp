#include "api/jobs/turbulence_response/turbulence_response_job.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "api/jobs/cached_kernels.hpp"
#include "api/inputs/field_reader.hpp"
#include "api/validation/problem.hpp"
#include "api/validation/problem_types.hpp"
#include "api/jobs/result_warnings.hpp"
#include "api/inputs/vehicle_json.hpp"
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

[[noreturn]] void invalid_turbulence(const std::string& detail, const std::string& pointer) {
  throw_problem(422, "invalid-value", "Invalid value", detail, pointer);
}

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

json json_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

// The check of H three ways (response::check_frequency_response) on the band's cached
// impulsive responses.
json check_json(JobContext& context, const json& job, const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
                const std::vector<Representation>& reps, const std::vector<std::string>& coordinates,
                const std::vector<double>& grid) {
  using response::FrequencyResponseCheck;
  dynamics::GustEntryOptions kernel;
  const auto kernels =
      cached_band_impulse_responses(context, job, vehicle, band, reps, FrequencyResponseCheck::kRecordS, kernel);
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

// The request read and checked before any response is computed, band by band: shared by the
// run and the estimate, so both refuse the same input at the same pointer.
struct TurbulenceBand {
  const vehicle::VehicleBand* band = nullptr;
  std::vector<std::string> coordinates;
  wind::TurbulenceSpectrum spectrum;
  std::size_t states = 0;
};

struct TurbulenceSetup {
  std::shared_ptr<const vehicle::Vehicle> vehicle;
  std::vector<Representation> reps;
  std::string reference_code;
  Representation reference{};
  wind::TurbulenceForm form{};
  double f_from = 0.0, f_to = 0.0;
  std::size_t count = 0;
  bool logarithmic = true;
  std::vector<double> grid;
  double duration_s = 0.0, probability = 0.0;
  bool with_spectra = true, verify = true;
  std::size_t stride = 1;
  std::vector<TurbulenceBand> bands;
};

TurbulenceSetup setup_turbulence_response(const json& job) {
  TurbulenceSetup t;
  t.vehicle = resolve_job_vehicle(job);
  for (const auto& code : job.value("aero", json::array({"II", "PP", "PWLG"}))) {
    t.reps.push_back(*aero::parse_representation(code.get<std::string>()));
  }
  t.reference_code = job.value("reference", std::string("PWLG"));
  t.reference = *aero::parse_representation(t.reference_code);
  if (std::find(t.reps.begin(), t.reps.end(), t.reference) == t.reps.end()) {
    invalid_turbulence("the reference representation '" + t.reference_code + "' is not among the representations run (aero)",
            "/reference");
  }
  const json& spec = job.at("spectrum");
  t.form = *wind::parse_turbulence_form(spec.value("form", std::string("von_karman")));
  const json& fq = job.at("frequency_hz");
  t.f_from = fq.at("from").get<double>();
  t.f_to = fq.at("to").get<double>();
  t.count = fq.value("count", std::size_t{2000});
  t.logarithmic = fq.value("spacing", std::string("log")) == "log";
  t.grid = with_parameter_pointer("/frequency_hz",
                                  [&] { return response::frequency_grid(t.f_from, t.f_to, t.count, t.logarithmic); });
  const json exceedance = job.value("exceedance", json::object());
  t.duration_s = exceedance.value("duration_s", 10.0);
  t.probability = exceedance.value("probability", 0.01);
  with_parameter_pointer("/exceedance", [&] { statistics::validate_exceedance(t.duration_s, t.probability); });
  t.with_spectra = job.value("include_spectra", true);
  t.stride = job.value("output_stride", std::size_t{1});
  t.verify = job.value("verify", true);
  const auto& times = job.at("flight_times_s");
  for (std::size_t b = 0; b < times.size(); ++b) {
    TurbulenceBand tb;
    tb.band = t.vehicle->band_at(times[b].get<double>());
    if (tb.band == nullptr) {
      throw_problem("unknown-band", "vehicle '" + t.vehicle->name + "' has no band at flight time " + times[b].dump() + " s",
                    "/flight_times_s/" + std::to_string(b));
    }
    tb.coordinates = job.contains("coordinates") ? job.at("coordinates").get<std::vector<std::string>>()
                                                 : default_coordinates(*tb.band);
    const auto model = dynamics::assemble_equations_of_motion(*tb.band, t.vehicle->body);
    tb.states = 2 * static_cast<std::size_t>(model.size());
    // Each coordinate on its own, so a missing one is named by its index, not found in a message.
    for (std::size_t i = 0; i < tb.coordinates.size(); ++i) {
      try {
        (void)response::output_map(model, *tb.band, {tb.coordinates[i]}, t.vehicle->stations);
      } catch (const std::invalid_argument& e) {
        invalid_turbulence(e.what(), "/coordinates/" + std::to_string(i));
      }
    }
    tb.spectrum = {t.form, spectrum_parameter(spec.at("sigma_mps"), tb.band->altitude_m, "/spectrum/sigma_mps"),
                   spectrum_parameter(spec.at("scale_m"), tb.band->altitude_m, "/spectrum/scale_m")};
    with_parameter_pointer("/spectrum", [&] { tb.spectrum.validate(); });
    t.bands.push_back(std::move(tb));
  }
  return t;
}

}  // namespace

JobEstimate estimate_turbulence_response_job(const json& job) {
  const TurbulenceSetup t = setup_turbulence_response(job);
  // Per band, representation and frequency: the forcing transform and a modal solve of the
  // band's states for the outputs (about 1.2 us); the check, a 60 s impulsive response per
  // representation and 16 frequencies three ways (about 0.17 s), dominates the example.
  // Calibrated on the example (3 bands, 2,000 frequencies: 1.57 s; 20,000: 1.77 s).
  JobEstimate e;
  e.result_bytes = 4000.0;
  const double reps = static_cast<double>(t.reps.size());
  const double kept = t.with_spectra ? std::ceil(static_cast<double>(t.count) / static_cast<double>(t.stride)) : 0.0;
  double segments = 0.0;
  for (const auto& seg : t.vehicle->body.segments()) segments += seg.carries_wind_force() ? 1.0 : 0.0;
  for (const TurbulenceBand& tb : t.bands) {
    const double n = static_cast<double>(tb.states);
    const double outputs = static_cast<double>(tb.coordinates.size());
    // The forcing transform sums the body's lifting regions at every frequency.
    e.work += reps * static_cast<double>(t.count) * (0.7 + 0.012 * n * outputs) * (1.0 + segments / 20.0) +
              n * n * n * 0.05 + 5000.0;
    if (t.verify) {
      // The check's 60 s impulsive responses (api/jobs/cached_kernels.hpp) and its 16 frequencies.
      const BandKernelSize kernel = band_kernel_size(*t.vehicle, *tb.band, response::FrequencyResponseCheck::kRecordS);
      e.work += reps * (kernel.work + 50000.0);
      e.memory_bytes = std::max(e.memory_bytes, reps * kernel.memory_bytes);
    }
    e.memory_bytes += reps * outputs * static_cast<double>(t.count) * 8.0 * 6.0;
    e.result_bytes += reps * outputs * 900.0 + kept * (2.0 + reps * outputs * 3.0) * 24.0;
  }
  e.work_pointer = "/frequency_hz/count";
  e.size_pointer = t.with_spectra ? "/output_stride" : "/frequency_hz/count";
  return e;
}

namespace {

// Per representation and output: rms, zero-crossing rate, exceedance level and the variance
// budget; with spectra, |H|, its phase and the output PSD at every stride-th frequency.
struct SpectralStatisticsJson {
  json rms = json::object(), zero_crossing_rate = json::object(), statistics = json::object(),
       levels = json::object(), abs_levels = json::object(), frequency_response = json::object(), psd = json::object();
};

SpectralStatisticsJson spectral_statistics_json(const response::BandTurbulenceResponse& r, const TurbulenceSetup& t) {
  SpectralStatisticsJson out;
  for (const auto& [rep, spectra] : r.representations) {
    const std::string code(aero::representation_code(rep));
    for (std::size_t i = 0; i < r.outputs.names.size(); ++i) {
      const auto& name = r.outputs.names[i];
      const auto& st = spectra.statistics[i];
      const double level = statistics::level_exceeded(st.rms, st.zero_crossing_rate_hz, t.duration_s, t.probability);
      out.rms[code][name] = json_or_null(st.rms);
      out.zero_crossing_rate[code][name] = json_or_null(st.zero_crossing_rate_hz);
      out.levels[code][name] = json_or_null(level);
      // |y|: a crossing of +y or of -y, twice the rate for the symmetric Gaussian response.
      out.abs_levels[code][name] = json_or_null(
          statistics::level_exceeded(st.rms, 2.0 * st.zero_crossing_rate_hz, t.duration_s, t.probability));
      out.statistics[code][name] = {{"rms", json_or_null(st.rms)},
                                    {"variance_in_grid", st.m0.in_grid},
                                    {"variance_below_grid", st.m0.below_grid},
                                    {"variance_above_grid", json_or_null(st.m0.above_grid)},
                                    {"variance_quadrature_error", st.m0.quadrature_error},
                                    {"tail_exponent", json_or_null(st.tail_exponent)},
                                    {"zero_crossing_rate_hz", json_or_null(st.zero_crossing_rate_hz)},
                                    {"zero_crossing_rate_in_grid_only", st.zero_crossing_rate_in_grid_only},
                                    {"level_exceeded", json_or_null(level)}};
      if (!t.with_spectra) continue;
      std::vector<double> mag, phase, psd;
      for (std::size_t k = 0; k < t.grid.size(); k += t.stride) {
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
json ratios_json(const response::BandTurbulenceResponse& r, const TurbulenceSetup& t) {
  json ratio_rms = json::object(), ratio_level = json::object();
  const auto& ref = r.representations.at(t.reference);
  for (const auto& [rep, spectra] : r.representations) {
    const std::string code(aero::representation_code(rep));
    for (std::size_t i = 0; i < r.outputs.names.size(); ++i) {
      const auto& name = r.outputs.names[i];
      const double a = spectra.statistics[i].rms, e = ref.statistics[i].rms;
      ratio_rms[code][name] = json_or_null(a / e);
      const double la = statistics::level_exceeded(a, spectra.statistics[i].zero_crossing_rate_hz, t.duration_s, t.probability);
      const double le = statistics::level_exceeded(e, ref.statistics[i].zero_crossing_rate_hz, t.duration_s, t.probability);
      ratio_level[code][name] = le > 0.0 ? json_or_null(la / le) : json(nullptr);
    }
  }
  return {{"reference", t.reference_code}, {"rms", std::move(ratio_rms)}, {"level_exceeded", std::move(ratio_level)}};
}

// Whether instantaneous immersion suffices, per coordinate and mode (response::immersion_adequacy).
json adequacy_json(const response::BandTurbulenceResponse& r, const TurbulenceSetup& t) {
  json table = json::array();
  for (const auto& row : response::immersion_adequacy(r, t.reference)) {
    json mode_rows = json::array();
    for (const auto& m : row.modes) {
      mode_rows.push_back({{"mode", m.mode},
                           {"frequency_hz", m.frequency_hz},
                           {"magnitude_ratio", json_or_null(m.magnitude_ratio)},
                           {"phase_difference_deg", json_or_null(m.phase_difference_deg)},
                           {"relative_difference", json_or_null(m.relative_difference)},
                           {"suffices", m.suffices}});
    }
    table.push_back({{"coordinate", row.coordinate},
                     {"rms_ratio", json_or_null(row.rms_ratio)},
                     {"first_difference_hz", row.first_difference_hz ? json(*row.first_difference_hz) : json(nullptr)},
                     {"suffices", row.suffices},
                     {"modes", std::move(mode_rows)}});
  }
  return {{"reference", t.reference_code}, {"tolerance", response::kImmersionTolerance}, {"rows", std::move(table)}};
}

json band_json(JobContext& context, const json& job, const TurbulenceSetup& t, const TurbulenceBand& tb,
               const response::BandTurbulenceResponse& r) {
  const vehicle::VehicleBand& band = *tb.band;
  SpectralStatisticsJson s = spectral_statistics_json(r, t);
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
              {"spectrum", {{"form", wind::turbulence_form_code(t.form)},
                            {"sigma_mps", tb.spectrum.sigma_mps},
                            {"scale_m", tb.spectrum.scale_m},
                            {"zero_frequency_psd", tb.spectrum.zero_frequency_psd(band.velocity_mps)}}},
              {"rms", std::move(s.rms)},
              {"zero_crossing_rate_hz", std::move(s.zero_crossing_rate)},
              {"exceedance", {{"duration_s", t.duration_s}, {"probability", t.probability}, {"level", std::move(s.levels)},
                              {"abs_level", std::move(s.abs_levels)}}},
              {"statistics", std::move(s.statistics)},
              {"ratios", ratios_json(r, t)},
              {"steady_state", std::move(steady)},
              {"modes", std::move(modes)}};
  if (t.reference != Representation::InstantaneousImmersion &&
      r.representations.count(Representation::InstantaneousImmersion) > 0) {
    out["adequacy"] = adequacy_json(r, t);
  }
  if (t.verify) out["check"] = check_json(context, job, *t.vehicle, band, t.reps, tb.coordinates, t.grid);
  if (t.with_spectra) {
    std::vector<double> f_out, s_out;
    for (std::size_t k = 0; k < t.grid.size(); k += t.stride) {
      f_out.push_back(t.grid[k]);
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

json run_turbulence_response_job(const json& job, JobContext& context) {
  const TurbulenceSetup t = setup_turbulence_response(job);
  json bands = json::array();
  json units = json::object();
  json warnings = json::array();
  std::vector<const vehicle::VehicleBand*> used;
  for (const TurbulenceBand& tb : t.bands) used.push_back(tb.band);
  add_vehicle_warnings(warnings, job, *t.vehicle, used);
  for (std::size_t b = 0; b < t.bands.size(); ++b) {
    const TurbulenceBand& tb = t.bands[b];
    const response::BandTurbulenceResponse r =
        response::band_turbulence_response(*t.vehicle, *tb.band, tb.spectrum, t.reps, tb.coordinates, t.grid);
    for (std::size_t i = 0; i < r.outputs.names.size(); ++i) units[r.outputs.names[i]] = r.outputs.units[i];
    json band = band_json(context, job, t, tb, r);
    const dynamics::Stability stability =
        band_stability(dynamics::assemble_equations_of_motion(*tb.band, t.vehicle->body));
    band["stability"] = stability_json(stability);
    if (!stability.stable) {
      const std::string pointer = "/flight_times_s/" + std::to_string(b);
      add_unstable_band_warning(warnings, stability, tb.band->flight_time_s, pointer);
      withhold_turbulence_statistics(band, unstable_reason(stability, tb.band->flight_time_s));
    }
    bands.push_back(std::move(band));
    context.progress(static_cast<double>(b + 1) / static_cast<double>(t.bands.size()));
  }
  json descriptions = json::object();
  if (job.contains("coordinates")) {
    add_bending_moment_notes(descriptions, warnings, job.at("coordinates").get<std::vector<std::string>>(),
                             "/coordinates");
  }
  json result = {{"kind", "turbulence_response"},
          {"warnings", std::move(warnings)},
          {"vehicle", t.vehicle->name},
          {"normalisation",
           "one-sided: int_0^inf S(f) df = sigma^2, S(f) = Phi(2 pi f / U) 2 pi / U (frozen turbulence at the band "
           "velocity U); PSDs in unit^2/Hz, H per (m/s) of lateral wind"},
          {"frequency_grid", {{"from_hz", t.f_from}, {"to_hz", t.f_to}, {"count", t.count},
                              {"spacing", t.logarithmic ? "log" : "linear"}, {"output_stride", t.stride}}},
          {"units", std::move(units)},
          {"bands", std::move(bands)}};
  if (!descriptions.empty()) result["descriptions"] = std::move(descriptions);
  return result;
}

}  // namespace aeroresp::api
