#include "api/inputs/extremes_json.hpp"
#include "api/jobs/extremes/extremes_job.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "api/inputs/field_reader.hpp"
#include "api/validation/problem.hpp"
#include "api/jobs/job_kinds.hpp"
#include "api/jobs/extremes/extremes_plots.hpp"
#include "api/jobs/extremes/extremes_tables.hpp"
#include "core/statistics/extreme_excursions.hpp"
#include "core/statistics/ratio_table.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;
using statistics::ExtremePoint;

// A point's type from its neighbours: above every neighbour is a MAX, below every one a MIN.
std::optional<ExtremePoint::Type> type_from_neighbours(const std::vector<double>& values, std::size_t k) {
  bool above = true, below = true;
  for (const std::size_t j : {k - 1, k + 1}) {
    if (j >= values.size()) continue;  // k - 1 wraps for k = 0
    above = above && values[k] > values[j];
    below = below && values[k] < values[j];
  }
  if (above == below) return std::nullopt;  // between its neighbours, or equal to one
  return above ? ExtremePoint::Type::Max : ExtremePoint::Type::Min;
}

std::vector<ExtremePoint> parse_user_points(const json& list, const std::string& pointer) {
  std::vector<double> values;
  for (const json& p : list) values.push_back(p.at("value").get<double>());
  std::vector<ExtremePoint> points;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const json& p = list[k];
    const std::string at = append_json_pointer(pointer, std::to_string(k));
    ExtremePoint point{p.at("altitude_m").get<double>(), values[k], ExtremePoint::Type::Max};
    if (p.contains("type")) {
      point.type = p.at("type").get<std::string>() == "MAX" ? ExtremePoint::Type::Max : ExtremePoint::Type::Min;
    } else if (list.size() >= 2) {
      const auto inferred = type_from_neighbours(values, k);
      if (!inferred) {
        invalid_value(at, "cannot tell whether point " + std::to_string(k) +
                    " is a MAX or a MIN: it is not above or below all its neighbours; give \"type\"");
      }
      point.type = *inferred;
    }
    points.push_back(point);
  }
  return points;
}

// The points a user selected, read and checked as a selection (the pointer names the point
// and field at fault).
std::vector<ExtremePoint> read_selected_points(const json& list, const std::string& pointer) {
  std::vector<ExtremePoint> points = parse_user_points(list, pointer);
  if (const auto issue = statistics::find_selection_issue(points)) {
    std::string at = pointer;
    if (issue->index != statistics::SelectionIssue::npos) {
      at = append_json_pointer(at, std::to_string(issue->index));
      if (!issue->field.empty()) at = append_json_pointer(at, issue->field);
    }
    invalid_value(at, issue->what);
  }
  return points;
}

std::vector<double> finite_numbers(const json& list) {
  std::vector<double> out;
  out.reserve(list.size());
  for (const json& x : list) out.push_back(x.get<double>());
  return out;
}

// Checks the sampled record field by field, so the problem points at the sample.
void check_record(const std::vector<double>& altitude, const std::vector<double>& values, const std::string& pointer) {
  if (altitude.size() != values.size()) {
    invalid_value(pointer + "/values", "values has " + std::to_string(values.size()) + " samples but altitude_m has " +
                std::to_string(altitude.size()));
  }
  if (values.size() < 3) invalid_value(pointer + "/values", "a sampled response needs at least 3 samples");
  for (std::size_t k = 0; k < values.size(); ++k) {
    const std::string index = std::to_string(k);
    if (!std::isfinite(altitude[k])) invalid_value(pointer + "/altitude_m/" + index, "altitude_m " + index + " is not finite");
    if (!std::isfinite(values[k])) invalid_value(pointer + "/values/" + index, "value " + index + " is not finite");
    if (k > 0 && !(altitude[k] > altitude[k - 1])) {
      invalid_value(pointer + "/altitude_m/" + index, "altitude_m must increase strictly; sample " + index + " does not");
    }
  }
}


}  // namespace

json run_extremes_job(const json& job, JobContext& /*context*/) {
  const statistics::EnvelopeSelection selection = envelope_selection_from_job(job);
  const bool reference_given = job.contains("reference");
  const std::string reference = job.value("reference", std::string("PWLG"));
  const json& sets = job.at("sets");
  if (reference_given && !sets.contains(reference)) {
    invalid_value("/reference", "reference '" + reference + "' is not one of the sets");
  }

  statistics::BandStatistics per_band;
  json extremes = json::object();
  for (const auto& [rep, coordinates] : sets.items()) {
    for (const auto& [coordinate, entry] : coordinates.items()) {
      const std::string pointer = append_json_pointer(append_json_pointer("/sets", rep), coordinate);
      std::vector<ExtremePoint> points;
      json provenance;
      // Loads are designed to |y|: the largest magnitude, of the record where one is given (every
      // sample), else of the given points.
      double abs_max = 0.0;
      if (entry.contains("points")) {
        points = read_selected_points(entry.at("points"), pointer + "/points");
        for (const auto& p : points) abs_max = std::max(abs_max, std::abs(p.value));
        provenance = {{"selected_by", "user"}};
      } else {
        const std::vector<double> altitude = finite_numbers(entry.at("altitude_m")), values = finite_numbers(entry.at("values"));
        check_record(altitude, values, pointer);
        for (const double v : values) abs_max = std::max(abs_max, std::abs(v));
        const auto candidates = statistics::local_extremes(altitude, values, selection.include_record_ends);
        points = statistics::filter_envelope_extremes(candidates, selection);
        if (points.size() < 3) {
          invalid_value(pointer, "the response has " + std::to_string(candidates.size()) +
                      " turning points; the line fit needs at least 3 envelope extremes (2 excursions): "
                      "give a longer window or choose the points");
        }
        provenance = {{"selected_by", "automatic"}, {"candidate_count", candidates.size()}};
      }
      const statistics::ExcursionStatistics stats = statistics::analyze_extremes(std::move(points));
      json out = excursion_statistics_json(stats);
      out.update(provenance);
      out["observed_abs_max"] = abs_max;
      extremes[rep][coordinate] = std::move(out);
      per_band[rep][coordinate] = stats;
    }
  }

  json result = {{"kind", "extremes"},
                 {"selection",
                  {{"min_excursion_fraction", selection.min_excursion_fraction},
                   {"min_range_fraction", selection.min_range_fraction},
                   {"min_separation_m", selection.min_separation_m},
                   {"include_record_ends", selection.include_record_ends}}},
                 {"extremes", std::move(extremes)}};
  const double flight_time_s = job.value("flight_time_s", std::nan(""));
  if (job.contains("flight_time_s")) result["flight_time_s"] = flight_time_s;

  // A defaulted reference that is not there means: no ratios asked for.
  if (!per_band.contains(reference)) return result;
  const auto& base = per_band.at(reference);
  for (const auto& [rep, coordinates] : per_band) {
    for (const auto& [coordinate, stats] : coordinates) {
      if (!base.contains(coordinate)) {
        invalid_value(append_json_pointer(append_json_pointer("/sets", rep), coordinate), "'" + coordinate + "' of " + rep + " has no counterpart in the reference '" + reference +
                    "' to take ratios to");
      }
    }
  }
  result["ratios"] = ratio_table_json(reference, statistics::ratio_table(per_band, flight_time_s, reference));
  return result;
}

JobEstimate estimate_extremes_job(const json& job) {
  // From the sizes only, with the checks that are linear in them (a record's order and
  // finiteness, the user's points): the automatic selection is O(n^2) in a record's turning
  // points and runs in the worker. Calibrated on records of 20,000 samples (0.68 s each, every
  // sample a turning point): about 1.7e-3 us per pair, taken as 4e-3 to bound it.
  const std::string reference = job.value("reference", std::string("PWLG"));
  const json& sets = job.at("sets");
  if (job.contains("reference") && !sets.contains(reference)) {
    invalid_value("/reference", "reference '" + reference + "' is not one of the sets");
  }
  JobEstimate estimate;
  estimate.work = 10.0;
  estimate.result_bytes = 600.0;
  for (const auto& [rep, coordinates] : sets.items()) {
    for (const auto& [coordinate, entry] : coordinates.items()) {
      const std::string pointer = append_json_pointer(append_json_pointer("/sets", rep), coordinate);
      double n = 0.0;
      if (entry.contains("points")) {
        const std::vector<ExtremePoint> points = read_selected_points(entry.at("points"), pointer + "/points");
        n = static_cast<double>(points.size());
        estimate.work += 2.0 * n;
      } else {
        const std::vector<double> altitude = finite_numbers(entry.at("altitude_m")), values = finite_numbers(entry.at("values"));
        check_record(altitude, values, pointer);
        n = static_cast<double>(values.size());
        estimate.work += 1.0 * n + 4.0e-3 * n * n;
      }
      // Its points (~80 bytes), excursions (~20) and statistics; a ratio row.
      estimate.result_bytes += 600.0 + 110.0 * n + 250.0;
      estimate.memory_bytes += 200.0 * n;  // the record's vectors, the candidates and the kept points
    }
  }
  estimate.work_pointer = estimate.size_pointer = "/sets";
  return estimate;
}

JobKind extremes_job_kind() {
  return {"extremes", "Envelope extremes and ratios of given response points (CR-326 §IV)",
          &run_extremes_job, &plots::extremes_plots, &plots::extremes_figure, &csv::extremes_tables,
          {"extremes"}, &estimate_extremes_job};
}

}  // namespace aeroresp::api
