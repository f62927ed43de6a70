#include "api/jobs/wind_ensemble/wind_ensemble_job.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "api/jobs/cached_kernels.hpp"
#include "api/inputs/extremes_json.hpp"
#include "api/inputs/field_reader.hpp"
#include "api/inputs/representations_json.hpp"
#include "api/jobs/wind_ensemble/ensemble_winds.hpp"
#include "api/jobs/wind_ensemble/trajectory_ensemble.hpp"
#include "api/outputs/plots/plot_labels.hpp"
#include "api/validation/problem.hpp"
#include "api/validation/problem_types.hpp"
#include "api/jobs/result_warnings.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "api/jobs/job_kinds.hpp"
#include "api/jobs/wind_ensemble/wind_ensemble_plots.hpp"
#include "api/jobs/wind_ensemble/wind_ensemble_tables.hpp"
#include "core/response/output_coordinates.hpp"
#include "core/dynamics/equations_of_motion.hpp"
#include "core/response/band_kernel_bank.hpp"
#include "core/statistics/ensemble_statistics.hpp"
#include "core/statistics/paired_extremes.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

// The units object of the wind results, with each load indicator's under its name.
json coordinate_units(const std::vector<std::string>& coordinates) {
  json units = {{"altitude_m", "m"}};
  for (const auto& [group, unit] : response::model_coordinate_unit_groups()) units[group] = unit;
  for (const auto& c : coordinates) {
    if (const auto unit = response::load_indicator_unit(c)) units[c] = *unit;
  }
  return units;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A profile's convolution (FFT) and paired statistics, per response sample of each coordinate
// and representation: calibrated on the example at 40 and 200 profiles of the 70 s band
// (about 16 ms per profile of 3 x 4 channels of about 7,700 samples; 1000 profiles: 16.5 s).
constexpr double kPerProfileSampleUs = 0.18;

// The per-profile values kept for each (band, coordinate, representation), in this order.
const char* const kValues[] = {"local_average", "observed_max", "expected_max", "matched_points", "observed_abs_max"};
const char* const kRatios[] = {"average_ratio", "observed_max_ratio", "expected_max_ratio"};
const char* const kRatioWords[] = {"average", "observed maximum", "expected maximum"};
const char* const kMaxima[] = {"observed_max", "expected_max", "observed_abs_max"};

double number_or_nan(const json& x) { return x.is_number() ? x.get<double>() : kNaN; }

BandEnsemblePlan make_band_plan(const json& job) {
  BandEnsemblePlan plan;
  read_plan_vehicle_and_representations(job, plan, "flight_times_s");
  for (const char* field : {"flight_time_s", "coefficients", "output_dt_s"}) {
    if (job.contains(field)) {
      invalid_value(std::string("/") + field, std::string(field) + " belongs to \"dynamics\": \"trajectory\"; the bands' ensemble runs flight_times_s");
    }
  }
  const auto& times = job.at("flight_times_s");
  for (std::size_t b = 0; b < times.size(); ++b) {
    plan.bands.push_back(&resolve_band_at(*plan.vehicle, times[b].get<double>(), "/flight_times_s/" + std::to_string(b)));
  }
  for (const auto& c : job.value("coordinates", json::array({"eta1", "eta2", "xi1", "beta_c"}))) {
    plan.coordinates.push_back(c.get<std::string>());
  }
  // A coordinate the band's model lacks (eta7 of a 4-mode band) is the request's fault.
  for (const auto* band : plan.bands) {
    const auto model = dynamics::assemble_equations_of_motion(*band, plan.vehicle->body);
    plan.stability.push_back(band_stability(model));
    for (std::size_t c = 0; c < plan.coordinates.size(); ++c) {
      if (const auto problem = response::coordinate_problem(model, *band, plan.vehicle->stations, plan.coordinates[c])) {
        invalid_value("/coordinates/" + std::to_string(c), *problem + " (band " + std::to_string(band->flight_time_s) + " s)");
      }
    }
  }
  plan.pairing = wind_pairing_settings_from_job(job);
  return plan;
}

// Every profile must cover every band's window: checked before any work, naming the profile.
void check_coverage(const EnsembleWinds& winds, const BandEnsemblePlan& plan) {
  for (const auto* band : plan.bands) {
    const auto w = response::band_window(*band);
    const auto fail = [&](std::size_t i, std::pair<double, double> covered) {
      invalid_value(winds.pointer_of(i), "profile " + std::to_string(i) + " ('" + winds.id(i) + "') covers " +
                                       std::to_string(covered.first) + "-" + std::to_string(covered.second) +
                                       " m but band " + std::to_string(band->flight_time_s) + " s needs " +
                                       std::to_string(w.from_m) + "-" + std::to_string(w.to_m) + " m");
    };
    for (std::size_t i = 0; i < winds.count(); ++i) {
      const std::pair<double, double> covered = winds.extent(i);
      if (covered.first > w.from_m || covered.second < w.to_m) fail(i, covered);
      if (winds.source() == "generator") break;  // every profile on the one grid
    }
  }
}

std::set<std::string> kept_ids(const json& job, const EnsembleWinds& winds) {
  std::set<std::string> keep;
  const json list = job.value("keep_histories", json::array());
  const std::set<std::string> known(winds.ids().begin(), winds.ids().end());
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string id = list[k].get<std::string>();
    if (!known.contains(id)) {
      invalid_value("/keep_histories/" + std::to_string(k), "no profile with id '" + id + "' in the ensemble (ids are " +
                                                           winds.id(0) + ", ...)");
    }
    keep.insert(id);
  }
  return keep;
}

// Channels of one band: (coordinate, representation) -> value name -> per-profile values.
using Channels = std::map<std::string, std::map<std::string, std::map<std::string, std::vector<double>>>>;

}  // namespace

namespace {

// The first reason each ratio was missing, per band, coordinate and representation.
using Reasons = std::map<std::string, std::map<std::string, std::map<std::string, std::string>>>;

// The kernels, one set per band for the longest record any profile needs (so every shard of a
// job uses the same kernels).
std::vector<response::ImpulseResponses> ensemble_kernels(const BandEnsemblePlan& plan, const EnsembleWinds& winds,
                                                         const response::WindResponseOptions& options,
                                                         JobContext& context) {
  const std::vector<double> starts = winds.start_altitudes_m();
  std::vector<response::ImpulseResponses> kernels;
  for (std::size_t b = 0; b < plan.bands.size(); ++b) {
    const auto* band = plan.bands[b];
    const auto grid = response::convolution_grid(*band, response::band_window(*band), starts.front(), options.max_step_s);
    const double needed_s = static_cast<double>(grid.samples - 1) * grid.step_s;
    kernels.push_back(cached_band_impulse_responses(context, *plan.vehicle, *band, plan.reps, needed_s,
                                                    options.kernel));
    context.progress(0.2 * static_cast<double>(b + 1) / static_cast<double>(plan.bands.size()));
  }
  return kernels;
}

// A bank of the kernels' transforms per band and distinct start altitude; a profile set with
// many starts keeps a few (memory stays bounded).
class EnsembleBanks {
 public:
  EnsembleBanks(const BandEnsemblePlan& plan, const response::WindResponseOptions& options,
                const std::vector<response::ImpulseResponses>& kernels)
      : plan_(plan), options_(options), kernels_(kernels), banks_(plan.bands.size()) {}

  response::BandKernelBank& bank_for(std::size_t b, double start) {
    auto& m = banks_[b];
    auto it = m.find(start);
    if (it != m.end()) return it->second;
    if (m.size() >= 8) m.clear();
    return m.try_emplace(start, *plan_.vehicle, *plan_.bands[b], plan_.reps, plan_.coordinates, options_, kernels_[b], start)
        .first->second;
  }

 private:
  const BandEnsemblePlan& plan_;
  const response::WindResponseOptions& options_;
  const std::vector<response::ImpulseResponses>& kernels_;
  std::vector<std::map<double, response::BandKernelBank>> banks_;
};

// One profile's summaries and ratios appended to the band's channels.
void record_profile(const statistics::BandAnalysis& analysis, const std::string& id, Channels& channels, Reasons& reasons) {
  for (const auto& row : analysis.rows) {
    auto& ch = channels[row.coordinate][row.representation];
    const auto& s = analysis.coordinates.at(row.coordinate).summaries.at(row.representation);
    ch["local_average"].push_back(s.local_average);
    ch["observed_max"].push_back(s.observed_max);
    ch["expected_max"].push_back(s.expected_max);
    ch["matched_points"].push_back(static_cast<double>(row.matched_points));
    ch["observed_abs_max"].push_back(s.observed_abs_max);
    if (row.is_reference) continue;
    const double values[] = {row.average_ratio, row.observed_max_ratio, row.expected_max_ratio};
    const std::string* why[] = {&row.average_reason, &row.observed_max_reason, &row.expected_max_reason};
    for (int k = 0; k < 3; ++k) {
      ch[kRatios[k]].push_back(values[k]);
      auto& first_reason = reasons[row.coordinate][row.representation][kRatios[k]];
      if (std::isnan(values[k]) && first_reason.empty()) first_reason = "profile '" + id + "': " + *why[k];
    }
  }
}

// What a part saw of a band's convergence: the earliest window opening over its profiles and the
// kernels' settle times (all coordinates but y0, and each coordinate's).
struct PartConvergence {
  double window_opens_after_s = std::numeric_limits<double>::infinity();
  double settle_time_s = 0.0;
  std::map<std::string, double> coordinate_settle_time_s;
  void add(const response::BandWindResponse& r) {
    window_opens_after_s = std::min(window_opens_after_s, r.window_opens_after_s);
    settle_time_s = std::max(settle_time_s, r.settle_time_s);
    for (const auto& [name, t] : r.coordinate_settle_time_s) {
      double& own = coordinate_settle_time_s[name];
      own = std::max(own, t);
    }
  }
};

// A part's band: the channels' per-profile values in profile order, the first reasons and what
// the part saw of the band's convergence.
json part_band_json(const BandEnsemblePlan& plan, std::size_t b, Channels& channels, const Reasons& reasons, bool converged,
                    std::size_t count, const PartConvergence& convergence) {
  const auto* band = plan.bands[b];
  const auto w = response::band_window(*band);
  json coords = json::object();
  for (const auto& c : plan.coordinates) {
    for (const auto& rep : plan.codes) {
      json values = json::object();
      for (const auto& [name, v] : channels[c][rep]) {
        json a = json::array();
        for (double x : v) a.push_back(finite_or_null(x));
        values[name] = std::move(a);
      }
      json first_reasons = json::object();
      const auto found_c = reasons.find(c);
      if (found_c != reasons.end()) {
        const auto found_rep = found_c->second.find(rep);
        if (found_rep != found_c->second.end()) {
          for (const auto& [name, text] : found_rep->second) {
            if (!text.empty()) first_reasons[name] = text;
          }
        }
      }
      if (!first_reasons.empty()) values["reasons"] = std::move(first_reasons);
      coords[c][rep] = std::move(values);
    }
  }
  return {{"flight_time_s", band->flight_time_s},
          {"window_m", {w.from_m, w.to_m}},
          {"response_increment_m", w.response_increment_m},
          {"velocity_mps", band->velocity_mps},
          {"converged", count == 0 ? json(nullptr) : json(converged)},
          {"window_opens_after_s", count == 0 ? json(nullptr) : json(convergence.window_opens_after_s)},
          {"settle_time_s", count == 0 ? json(nullptr) : json(convergence.settle_time_s)},
          {"coordinate_settle_time_s", count == 0 ? json(nullptr) : json(convergence.coordinate_settle_time_s)},
          {"coordinates", std::move(coords)}};
}

}  // namespace

json run_wind_ensemble_profiles(const WindEnsembleSetup& setup, std::size_t first, std::size_t count,
                                JobContext& context) {
  if (setup.trajectory) return run_trajectory_ensemble_profiles(setup, first, count, context);
  const BandEnsemblePlan& plan = *setup.bands;
  const EnsembleWinds& winds = setup.profiles();
  if (first > winds.count() || count > winds.count() - first) {
    throw std::invalid_argument("profile range beyond the ensemble");
  }
  const std::set<std::string>& keep = setup.keep;
  const response::WindResponseOptions options;
  const std::vector<response::ImpulseResponses> kernels = ensemble_kernels(plan, winds, options, context);
  EnsembleBanks banks(plan, options, kernels);

  std::vector<Channels> channels(plan.bands.size());
  std::vector<Reasons> reasons(plan.bands.size());
  std::vector<bool> converged(plan.bands.size(), true);
  std::vector<PartConvergence> convergence(plan.bands.size());
  std::vector<std::string> withheld(plan.bands.size());  // an unstable band's reason
  for (std::size_t b = 0; b < plan.bands.size(); ++b) {
    if (!plan.stability[b].stable) withheld[b] = unstable_reason(plan.stability[b], plan.bands[b]->flight_time_s);
  }
  json histories = json::array();
  for (std::size_t i = first; i < first + count; ++i) {
    const auto profile = winds.profile(i);
    const bool kept = keep.contains(winds.id(i));
    json kept_bands = json::array();
    for (std::size_t b = 0; b < plan.bands.size(); ++b) {
      const response::BandWindResponse r = banks.bank_for(b, profile->min_altitude_m()).respond(*profile);
      converged[b] = converged[b] && r.converged;
      convergence[b].add(r);
      const auto analysis =
          withheld[b].empty()
              ? statistics::analyze_band(r.altitude_m, r.responses, plan.codes, plan.coordinates, plan.reference,
                                         plan.bands[b]->flight_time_s, plan.pairing)
              : statistics::withheld_band_analysis(plan.codes, plan.coordinates, plan.reference,
                                                   plan.bands[b]->flight_time_s, withheld[b]);
      record_profile(analysis, winds.id(i), channels[b], reasons[b]);
      if (kept) {
        kept_bands.push_back({{"flight_time_s", plan.bands[b]->flight_time_s},
                              {"altitude_m", r.altitude_m},
                              {"responses", r.responses},
                              {"extremes", paired_extremes_json(analysis)}});
      }
    }
    if (kept) histories.push_back({{"id", winds.id(i)}, {"bands", std::move(kept_bands)}});
    context.progress(0.2 + 0.75 * static_cast<double>(i - first + 1) / static_cast<double>(std::max<std::size_t>(count, 1)));
  }

  json bands = json::array();
  for (std::size_t b = 0; b < plan.bands.size(); ++b) {
    bands.push_back(part_band_json(plan, b, channels[b], reasons[b], converged[b], count, convergence[b]));
  }
  json ids = json::array();
  for (std::size_t i = first; i < first + count; ++i) ids.push_back(winds.id(i));
  return {{"first", first}, {"count", count}, {"ids", std::move(ids)}, {"bands", std::move(bands)},
          {"histories", std::move(histories)}, {"cache", {{"hits", context.cache_usage().hits},
                                                         {"misses", context.cache_usage().misses}}}};
}

namespace {

// A number as %g prints it (a flight time, a percentage).
std::string short_time(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", t);
  return text;
}

std::string confidence_words(double confidence) { return short_time(100.0 * confidence); }

json maxima_json(const std::vector<double>& values, const std::vector<double>& percents, double confidence) {
  std::vector<double> finite;
  for (double x : values) {
    if (std::isfinite(x)) finite.push_back(x);
  }
  std::sort(finite.begin(), finite.end());
  json out = {{"count", finite.size()}, {"missing", values.size() - finite.size()}};
  json list = json::array();
  for (double pc : percents) {
    json row = {{"percent", pc}};
    if (finite.empty()) {
      row.update({{"value", nullptr}, {"lower", nullptr}, {"upper", nullptr}, {"coverage", nullptr},
                  {"reason", "no profile gave this maximum"}});
    } else {
      const auto q = statistics::quantile_interval(finite, pc / 100.0, confidence);
      row.update({{"value", q.estimate},
                  {"lower", q.lower ? json(*q.lower) : json(nullptr)},
                  {"upper", q.upper ? json(*q.upper) : json(nullptr)},
                  {"lower_rank", q.lower_rank},
                  {"upper_rank", q.upper_rank},
                  {"coverage", q.coverage}});
      if (!q.reason.empty()) row["reason"] = q.reason;
    }
    list.push_back(std::move(row));
  }
  out["percentiles"] = std::move(list);
  return out;
}

}  // namespace

json ensemble_percentiles_json(const std::vector<double>& values, const std::vector<double>& percents, double confidence) {
  return maxima_json(values, percents, confidence);
}

namespace {

// The parts in profile order, with what they hold besides the bands.
struct ConcatenatedParts {
  std::vector<json> ordered;
  json ids = json::array(), histories = json::array();
  std::size_t count = 0;
  std::int64_t hits = 0, misses = 0;
};

ConcatenatedParts concatenate_parts(const std::vector<json>& parts) {
  ConcatenatedParts c;
  c.ordered = parts;
  std::sort(c.ordered.begin(), c.ordered.end(),
            [](const json& a, const json& b) { return a.at("first").get<std::size_t>() < b.at("first").get<std::size_t>(); });
  for (const json& part : c.ordered) {
    if (part.at("first").get<std::size_t>() != c.count) throw std::invalid_argument("ensemble parts leave a gap or overlap");
    c.count += part.at("count").get<std::size_t>();
    for (const auto& id : part.at("ids")) c.ids.push_back(id);
    for (const auto& h : part.at("histories")) c.histories.push_back(h);
  }
  for (const json& part : c.ordered) {
    c.hits += part.at("cache").at("hits").get<std::int64_t>();
    c.misses += part.at("cache").at("misses").get<std::int64_t>();
  }
  return c;
}

// One channel's per-profile values across the parts (NaN where a part gave null), and the
// first reason each ratio was missing.
struct ChannelValues {
  std::map<std::string, std::vector<double>> values;
  json reasons = json::object();
};

ChannelValues channel_values(const ConcatenatedParts& parts, std::size_t b, const std::string& c, const std::string& rep) {
  ChannelValues out;
  for (const json& part : parts.ordered) {
    const json& ch = part.at("bands").at(b).at("coordinates").at(c).at(rep);
    for (const auto& [name, arr] : ch.items()) {
      if (name == "reasons") {
        for (const auto& [k, text] : arr.items()) {
          if (!out.reasons.contains(k)) out.reasons[k] = text;
        }
        continue;
      }
      auto& v = out.values[name];
      for (const auto& x : arr) v.push_back(number_or_nan(x));
    }
  }
  return out;
}

// The distribution of one ratio across the profiles and its line of the summary table.
struct RatioAggregate {
  json distribution, summary_line;
};

RatioAggregate ratio_aggregate(const BandEnsemblePlan& plan, const EnsembleAggregateOptions& options, std::size_t b,
                               const std::string& c, const std::string& rep, int k, const ChannelValues& channel) {
  const double t = plan.bands[b]->flight_time_s;
  static const std::vector<double> kNone;
  const auto found = channel.values.find(kRatios[k]);
  const std::vector<double>& v = found == channel.values.end() ? kNone : found->second;
  std::vector<double> finite;
  for (double x : v) {
    if (std::isfinite(x)) finite.push_back(x);
  }
  json d = {{"count", finite.size()}, {"missing", v.size() - finite.size()}};
  const std::string what = rep + "/" + plan.reference + " " + kRatioWords[k] + ", " + c + ", " + short_time(t) + " s";
  json line = {{"flight_time_s", t}, {"coordinate", c}, {"representation", rep}, {"statistic", kRatios[k]}};
  const json& reasons = channel.reasons;
  if (finite.empty()) {
    d.update({{"mean", nullptr}, {"median", nullptr}, {"p05", nullptr}, {"p95", nullptr}, {"ci", {nullptr, nullptr}}});
    const std::string why = reasons.contains(kRatios[k]) ? reasons[kRatios[k]].get<std::string>() : "";
    d["reason"] = "no profile gave this ratio" + (why.empty() ? "" : " (" + why + ")");
    line.update({{"mean_change_percent", nullptr}, {"ci_percent", {nullptr, nullptr}},
                 {"text", what + ": no ratio in any profile"}});
    return {std::move(d), std::move(line)};
  }
  const auto s = statistics::summarize_sample(
      finite, options.confidence, options.resamples,
      statistics::statistic_seed(options.bootstrap_seed, std::to_string(b) + "/" + c + "/" + rep + "/" + kRatios[k]));
  d.update({{"mean", s.mean}, {"median", s.median}, {"p05", s.p05}, {"p95", s.p95}, {"min", s.min},
            {"max", s.max}, {"ci", {s.ci_lower, s.ci_upper}}});
  if (reasons.contains(kRatios[k])) d["first_missing_reason"] = reasons[kRatios[k]];
  // Decimals for two significant digits of the change and of the interval's width, so a small
  // change reads as what it is ("-0.0031 % (95 % CI -0.0036 ... -0.0026 %)"), never "-0.0 %".
  const int decimals = plots::significant_decimals({100.0 * (s.mean - 1.0), 100.0 * (s.ci_upper - s.ci_lower)}, 1);
  std::string text = what + ": " + plots::signed_percent_change(s.mean, decimals) + " % (" +
                     confidence_words(options.confidence) + " % CI " + plots::signed_percent_change(s.ci_lower, decimals) +
                     " \u2026 " + plots::signed_percent_change(s.ci_upper, decimals) + " %)";
  if (d["missing"].get<std::size_t>() > 0) {
    text += ", " + std::to_string(finite.size()) + " of " + std::to_string(v.size()) + " profiles";
  }
  line.update({{"mean_change_percent", 100.0 * (s.mean - 1.0)},
               {"ci_percent", {100.0 * (s.ci_lower - 1.0), 100.0 * (s.ci_upper - 1.0)}},
               {"text", std::move(text)}});
  return {std::move(d), std::move(line)};
}

// One band of the aggregate; its summary lines are appended to `summary`.
json band_aggregate(const BandEnsemblePlan& plan, const EnsembleAggregateOptions& options, const ConcatenatedParts& parts,
                    std::size_t b, json& summary) {
  const json& head = parts.ordered.front().at("bands").at(b);
  bool converged = true;
  // The earliest window opening and the latest settle times over the parts (a part without
  // profiles has none).
  std::optional<double> opens;
  double settle = 0.0;
  std::map<std::string, double> coordinate_settle;
  for (const json& part : parts.ordered) {
    const json& band = part.at("bands").at(b);
    const json& c = band.at("converged");
    converged = converged && (c.is_null() || c.get<bool>());
    if (!band.contains("window_opens_after_s") || band.at("window_opens_after_s").is_null()) continue;
    const double o = band.at("window_opens_after_s").get<double>();
    opens = opens ? std::min(*opens, o) : o;
    settle = std::max(settle, band.at("settle_time_s").get<double>());
    for (const auto& [name, t] : band.at("coordinate_settle_time_s").items()) {
      double& own = coordinate_settle[name];
      own = std::max(own, t.get<double>());
    }
  }
  json coords = json::object();
  for (const auto& c : plan.coordinates) {
    for (const auto& rep : plan.codes) {
      ChannelValues channel = channel_values(parts, b, c, rep);
      json entry = json::object();
      for (const char* name : kValues) {
        json values = json::array();
        for (double x : channel.values[name]) values.push_back(finite_or_null(x));
        entry[name] = std::move(values);
      }
      json maxima = json::object();
      for (const char* name : kMaxima) maxima[name] = maxima_json(channel.values[name], options.percents, options.confidence);
      entry["maxima"] = std::move(maxima);
      if (rep != plan.reference) {
        json ratios = json::object();
        for (int k = 0; k < 3; ++k) {
          json values = json::array();
          for (double x : channel.values[kRatios[k]]) values.push_back(finite_or_null(x));
          entry[kRatios[k]] = std::move(values);
          RatioAggregate r = ratio_aggregate(plan, options, b, c, rep, k, channel);
          ratios[kRatios[k]] = std::move(r.distribution);
          summary.push_back(std::move(r.summary_line));
        }
        entry["ratios"] = std::move(ratios);
      }
      coords[c][rep] = std::move(entry);
    }
  }
  json band = {{"flight_time_s", plan.bands[b]->flight_time_s},
               {"window_m", head.at("window_m")},
               {"response_increment_m", head.at("response_increment_m")},
               {"velocity_mps", head.at("velocity_mps")},
               {"converged", converged},
               {"stability", stability_json(plan.stability[b])},
               {"coordinates", std::move(coords)}};
  if (opens) {
    band["window_opens_after_s"] = *opens;
    band["settle_time_s"] = settle;
    band["convergence"] = convergence_json(*opens, coordinate_settle);
  }
  return band;
}

}  // namespace

json aggregate_wind_ensemble(const WindEnsembleSetup& setup, const std::vector<json>& parts) {
  if (setup.trajectory) return aggregate_trajectory_ensemble(setup, parts);
  const BandEnsemblePlan& plan = *setup.bands;
  const EnsembleAggregateOptions& options = setup.aggregate;
  ConcatenatedParts concatenated = concatenate_parts(parts);
  json bands = json::array(), summary = json::array();
  for (std::size_t b = 0; b < plan.bands.size(); ++b) bands.push_back(band_aggregate(plan, options, concatenated, b, summary));
  const EnsembleWinds& winds = setup.profiles();
  json warnings = json::array();
  add_vehicle_warnings(warnings, setup.inline_vehicle, *plan.vehicle, plan.bands);
  for (std::size_t b = 0; b < plan.bands.size(); ++b) {
    add_unstable_band_warning(warnings, plan.stability[b], plan.bands[b]->flight_time_s,
                              "/flight_times_s/" + std::to_string(b));
  }
  json descriptions = json::object();
  add_bending_moment_notes(descriptions, warnings, plan.coordinates, "/coordinates");
  json result = {{"kind", "wind_ensemble"},
          {"warnings", std::move(warnings)},
          {"vehicle", plan.vehicle->name},
          {"reference", plan.reference},
          {"representations", plan.codes},
          {"coordinates", plan.coordinates},
          {"profiles", {{"count", concatenated.count}, {"source", winds.source()}, {"ids", std::move(concatenated.ids)}}},
          {"settings", {{"percentiles", options.percents}, {"confidence", options.confidence},
                        {"bootstrap", {{"resamples", options.resamples}, {"seed", options.bootstrap_seed}}}}},
          {"units", coordinate_units(plan.coordinates)},
          {"bands", std::move(bands)},
          {"summary", std::move(summary)},
          {"histories", std::move(concatenated.histories)},
          {"cache", {{"hits", concatenated.hits}, {"misses", concatenated.misses}}}};
  if (!descriptions.empty()) result["descriptions"] = std::move(descriptions);
  return result;
}

JobEstimate estimate_wind_ensemble(const WindEnsembleSetup& setup) {
  if (setup.trajectory) return estimate_trajectory_ensemble(setup);
  const BandEnsemblePlan& plan = *setup.bands;
  const EnsembleWinds& winds = setup.profiles();
  const std::set<std::string>& keep = setup.keep;
  const response::WindResponseOptions settings;
  const double profiles = static_cast<double>(winds.count());
  const double reps = static_cast<double>(plan.reps.size());
  const double coordinates = static_cast<double>(plan.coordinates.size());
  JobEstimate estimate;
  estimate.result_bytes = 12000.0;
  estimate.work = winds.generation_work();
  estimate.memory_bytes = winds.generation_memory_bytes();
  for (const auto* band : plan.bands) {
    const auto grid = response::convolution_grid(*band, response::band_window(*band), winds.start_altitudes_m().front(),
                                                 settings.max_step_s);
    const double samples = static_cast<double>(grid.samples);
    // The kernels once per band (as wind_response's, api/jobs/cached_kernels.hpp), then per profile a
    // convolution per coordinate and representation and the paired statistics of its window.
    const BandKernelSize kernel =
        band_kernel_size(*plan.vehicle, *band, static_cast<double>(grid.samples - 1) * grid.step_s);
    estimate.work += reps * kernel.work;
    estimate.work += profiles * reps * coordinates * samples * kPerProfileSampleUs;
    // Memory: a band's kernels, a profile's records per coordinate, every profile's figures.
    estimate.memory_bytes = std::max(estimate.memory_bytes, reps * (kernel.memory_bytes + coordinates * samples * 8.0 * 6.0)) +
                     profiles * reps * coordinates * 7.0 * 8.0 * 4.0;
    // Per profile, band, coordinate and representation: 5 values (the |y| maximum among them) and
    // 3 ratios; per band and coordinate the percentiles, convergence and settle time; the kept
    // profiles' histories in full.
    estimate.result_bytes += profiles * reps * coordinates * 8.0 * 24.0 + coordinates * reps * 4800.0 + profiles * 40.0;
    estimate.result_bytes += static_cast<double>(keep.size()) * static_cast<double>(grid.window_samples().size()) *
                      (reps * coordinates + 1.0) * 22.0;
  }
  estimate.work_pointer = winds.source() == "generator" ? "/winds/generator/count" : "/winds";
  estimate.size_pointer = keep.empty() ? estimate.work_pointer : "/keep_histories";
  return estimate;
}

namespace {

EnsembleAggregateOptions aggregate_options(const json& job) {
  EnsembleAggregateOptions options;
  options.confidence = job.value("confidence", 0.95);
  options.percents = job.value("percentiles", std::vector<double>{50.0, 95.0, 99.0, 99.865});
  const json bootstrap = job.value("bootstrap", json::object());
  options.resamples = bootstrap.value("resamples", std::size_t{1000});
  options.bootstrap_seed = bootstrap.value("seed", std::uint64_t{1});
  return options;
}

}  // namespace

WindEnsembleSetup setup_wind_ensemble(const json& job) {
  WindEnsembleSetup setup;
  setup.inline_vehicle = job.at("vehicle").is_object();
  if (is_trajectory_ensemble(job)) {
    setup.trajectory = make_envelope_plan(job);
    setup.winds.emplace(job.at("winds"), "/winds");
    check_flight_coverage(*setup.winds, *setup.trajectory);
  } else {
    setup.bands = make_band_plan(job);
    setup.winds.emplace(job.at("winds"), "/winds");
    check_coverage(*setup.winds, *setup.bands);
    setup.keep = kept_ids(job, *setup.winds);
  }
  setup.aggregate = aggregate_options(job);
  return setup;
}

JobEstimate estimate_wind_ensemble_job(const json& job) {
  const WindEnsembleSetup setup = setup_wind_ensemble(job);
  JobEstimate estimate = estimate_wind_ensemble(setup);
  estimate.shard_units = setup.profiles().count();  // a shard is a range of profiles
  return estimate;
}

json run_wind_ensemble_job(const json& request, JobContext& context) {
  json job = request;
  job.erase("shard");
  job.erase("shard_results");
  const WindEnsembleSetup setup = setup_wind_ensemble(job);
  if (request.contains("shard")) {
    const auto& shard = request.at("shard");
    return run_wind_ensemble_profiles(setup, shard.at("first").get<std::size_t>(), shard.at("count").get<std::size_t>(),
                                      context);
  }
  std::vector<json> parts;
  if (request.contains("shard_results")) {
    const auto& shard_results = request.at("shard_results");
    parts.assign(shard_results.begin(), shard_results.end());
  } else {
    parts.push_back(run_wind_ensemble_profiles(setup, 0, setup.profiles().count(), context));
  }
  json result = aggregate_wind_ensemble(setup, parts);
  context.progress(1.0);
  return result;
}

JobKind wind_ensemble_job_kind() {
  return {"wind_ensemble", "Penetration statistics over many wind profiles: summaries, percentiles, ratio distributions",
          &run_wind_ensemble_job, &plots::wind_ensemble_plots, &figure_from_result<plots::wind_ensemble_figure>, &csv::wind_ensemble_tables,
          {"wind_ensemble", "wind_ensemble_trajectory"}, &estimate_wind_ensemble_job};
}

}  // namespace aeroresp::api
