#include "api/inputs/extremes_json.hpp"

#include <cmath>

#include "api/inputs/field_reader.hpp"

namespace aeroresp::api {
nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

namespace {

// job["selection"] read over `options` by `read`, then checked with the problem under
// /selection; `options` as given when the job has no selection.
template <typename Options, typename Read>
Options read_over_job_selection(const nlohmann::json& job, Options options, Read read) {
  if (!job.contains("selection")) return options;
  read(job.at("selection"), options);
  with_parameter_pointer("/selection", [&] { options.validate(); });
  return options;
}

}  // namespace

statistics::EnvelopeSelection envelope_selection_from_job(const nlohmann::json& job) {
  return read_over_job_selection(job, statistics::EnvelopeSelection{},
                                 [](const nlohmann::json& j, statistics::EnvelopeSelection& s) {
                                   s.min_excursion_fraction = j.value("min_excursion_fraction", s.min_excursion_fraction);
                                   s.min_range_fraction = j.value("min_range_fraction", s.min_range_fraction);
                                   s.min_separation_m = j.value("min_separation_m", s.min_separation_m);
                                   s.include_record_ends = j.value("include_record_ends", s.include_record_ends);
                                 });
}

nlohmann::json extreme_point_json(const statistics::ExtremePoint& p) {
  return {{"altitude_m", p.altitude_m}, {"value", p.value}, {"type", statistics::type_name(p.type)}};
}

nlohmann::json excursion_statistics_json(const statistics::ExcursionStatistics& s) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : s.points) points.push_back(extreme_point_json(p));
  return {{"points", std::move(points)},
          {"excursions", s.excursions},
          {"gumbel", {{"a", s.gumbel_a}, {"b", s.gumbel_b}}},
          {"local_average", s.local_average},
          {"expected_max_excursion", s.expected_max_excursion},
          {"expected_max", s.expected_max},
          {"observed_max", s.observed_max},
          {"count", s.count}};
}

nlohmann::json ratio_table_json(const std::string& reference, const std::vector<statistics::RatioRow>& rows) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : rows) {
    list.push_back({{"flight_time_s", finite_or_null(r.flight_time_s)},
                    {"coordinate", r.coordinate},
                    {"representation", r.representation},
                    {"average_ratio", finite_or_null(r.average_ratio)},
                    {"observed_max_ratio", finite_or_null(r.observed_max_ratio)},
                    {"expected_max_ratio", finite_or_null(r.expected_max_ratio)}});
  }
  return {{"reference", reference}, {"rows", std::move(list)}};
}

statistics::PairingOptions wind_pairing_settings_from_job(const nlohmann::json& job) {
  statistics::PairingOptions defaults;
  defaults.selection = envelope_selection_from_job(job);
  if (!job.contains("selection") || !job.at("selection").contains("min_range_fraction")) {
    defaults.selection.min_range_fraction = 0.0;
  }
  return read_over_job_selection(job, defaults, [](const nlohmann::json& j, statistics::PairingOptions& p) {
    p.match_tolerance_m = j.value("match_tolerance_m", p.match_tolerance_m);
    p.min_fit_excursions = j.value("min_fit_excursions", p.min_fit_excursions);
    p.min_reference_swing_fraction = j.value("min_reference_swing_fraction", p.min_reference_swing_fraction);
  });
}

nlohmann::json extreme_summary_json(const statistics::ExtremeSummary& s) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : s.points) points.push_back(extreme_point_json(p));
  nlohmann::json j = {{"points", std::move(points)},
                      {"matched_points", s.points.size()},
                      {"excursions", s.excursions},
                      {"gumbel", {{"a", finite_or_null(s.gumbel_a)}, {"b", finite_or_null(s.gumbel_b)}}},
                      {"local_average", finite_or_null(s.local_average)},
                      {"expected_max_excursion", finite_or_null(s.expected_max_excursion)},
                      {"expected_max", finite_or_null(s.expected_max)},
                      {"observed_max", finite_or_null(s.observed_max)},
                      {"observed_abs_max", finite_or_null(s.observed_abs_max)},
                      {"count", s.count},
                      {"selected_by", "paired"}};
  if (!s.reason.empty()) j["reason"] = s.reason;
  return j;
}

nlohmann::json paired_extremes_json(const statistics::BandAnalysis& analysis) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [coordinate, a] : analysis.coordinates) {
    for (const auto& [rep, summary] : a.summaries) out[rep][coordinate] = extreme_summary_json(summary);
  }
  return out;
}

nlohmann::json pairing_json(const statistics::BandAnalysis& analysis, const statistics::PairingOptions& settings) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [coordinate, a] : analysis.coordinates) {
    nlohmann::json dropped = nlohmann::json::array();
    for (const auto& d : a.selection.dropped) {
      nlohmann::json p = extreme_point_json(d.reference_point);
      p["reason"] = d.reason;
      dropped.push_back(std::move(p));
    }
    out[coordinate] = {{"reference", a.selection.reference},
                       {"tolerance_m", settings.match_tolerance_m},
                       {"reference_candidates", a.selection.reference_candidates},
                       {"matched_points", a.selection.points.at(a.selection.reference).size()},
                       {"dropped", std::move(dropped)},
                       {"max_difference", a.selection.max_difference}};
  }
  return out;
}

nlohmann::json paired_ratio_row_json(const statistics::PairedRatioRow& r) {
  nlohmann::json j = {{"flight_time_s", finite_or_null(r.flight_time_s)},
                      {"coordinate", r.coordinate},
                      {"representation", r.representation},
                      {"is_reference", r.is_reference},
                      {"matched_points", r.matched_points},
                      {"average_ratio", finite_or_null(r.average_ratio)},
                      {"observed_max_ratio", finite_or_null(r.observed_max_ratio)},
                      {"expected_max_ratio", finite_or_null(r.expected_max_ratio)}};
  nlohmann::json reasons = nlohmann::json::object();
  if (!r.average_reason.empty()) reasons["average_ratio"] = r.average_reason;
  if (!r.observed_max_reason.empty()) reasons["observed_max_ratio"] = r.observed_max_reason;
  if (!r.expected_max_reason.empty()) reasons["expected_max_ratio"] = r.expected_max_reason;
  if (!reasons.empty()) {
    j["reason"] = reasons.begin().value();
    j["reasons"] = std::move(reasons);
  }
  return j;
}

nlohmann::json convergence_json(double window_opens_after_s, const std::map<std::string, double>& settle_time_s) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [coordinate, settle] : settle_time_s) {
    out[coordinate] = {{"converged", window_opens_after_s >= settle}, {"settle_time_s", settle}};
  }
  return out;
}

}  // namespace aeroresp::api
