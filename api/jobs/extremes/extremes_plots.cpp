#include "api/jobs/extremes/extremes_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "api/outputs/plots/plot_labels.hpp"

namespace aeroresp::api::plots {
namespace {

using nlohmann::json;

constexpr std::string_view kExcursionsPrefix = "excursions_";
constexpr std::string_view kPointsPrefix = "points_";

// CR-326 §IV: plotting position m/(n+1) and its reduced variate.
double reduced_variate(std::size_t m, std::size_t n) {
  const double phi = static_cast<double>(m) / static_cast<double>(n + 1);
  return -std::log(-std::log(phi));
}

std::string short_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

// Coordinates with statistics in any representation, in first-seen order.
std::vector<std::string> coordinates(const json& extremes) {
  std::vector<std::string> names;
  for (const std::string& code : representation_order(extremes)) {
    for (const auto& [name, stats] : extremes.at(code).items()) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  return names;
}

std::string subtitle_of(const json& result) {
  if (result.contains("flight_time_s") && result.at("flight_time_s").is_number()) {
    char text[96];
    std::snprintf(text, sizeof text, "%g s flight time", result.at("flight_time_s").get<double>());
    return text;
  }
  return "user-supplied records";
}

}  // namespace

Figure excursion_probability_figure(std::string title, std::string subtitle, std::string unit,
                                    const std::vector<LabelledStatistics>& sets) {
  Figure figure;
  figure.title = std::move(title);
  figure.subtitle = std::move(subtitle);
  figure.x = {"reduced variate y = \u2212ln(\u2212ln \u03a6)", ""};
  figure.y = {"extreme excursion", std::move(unit)};
  figure.y.include_zero = true;
  figure.top_label = "cumulative probability \u03a6 = m/(n+1)";
  for (const double phi : {0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.8, 0.9, 0.95, 0.98, 0.99}) {
    const bool two_decimals = std::abs(phi * 10.0 - std::round(phi * 10.0)) > 1e-9;
    figure.top_ticks.emplace_back(-std::log(-std::log(phi)), format_tick(phi, two_decimals ? 0.01 : 0.1));
  }
  std::size_t index = 0;
  for (const LabelledStatistics& set : sets) {
    const json& stats = *set.statistics;
    const std::vector<double> x = numbers(member(stats, "excursions"));
    if (x.empty()) continue;
    const std::size_t n = x.size();
    const std::string color = representation_color(set.code, index++);
    Series points;
    points.label = set.code + " excursions (n = " + std::to_string(n) + ")";
    points.style = SeriesStyle::Markers;
    points.marker = representation_marker(set.code);
    points.color = color;
    for (std::size_t m = 1; m <= n; ++m) {
      points.x.push_back(reduced_variate(m, n));
      points.y.push_back(x[m - 1]);
    }
    const json& gumbel = member(stats, "gumbel");
    const double a = number_or_nan(gumbel, "a"), b = number_or_nan(gumbel, "b");
    figure.series.push_back(std::move(points));
    if (std::isfinite(a) && std::isfinite(b)) {
      Series line;
      line.label = set.code + " fit x = a + b\u00b7y";
      line.color = color;
      const double y1 = reduced_variate(1, n), yn = reduced_variate(n, n);
      line.x = {y1, yn};
      line.y = {a + b * y1, a + b * yn};
      figure.series.push_back(std::move(line));
      figure.notes.push_back(set.code + ": a = " + short_number(a) + ", b = " + short_number(b) +
                             ", expected maximum excursion " + short_number(a + b * yn) + " at y_n = " +
                             short_number(yn));
    }
  }
  return figure;
}

Figure envelope_figure(std::string title, std::string subtitle, std::string y_label, std::string unit,
                       const std::vector<LabelledRecord>& records) {
  Figure figure;
  figure.title = std::move(title);
  figure.subtitle = std::move(subtitle);
  figure.x = {"altitude", "m"};
  figure.y = {std::move(y_label), std::move(unit)};
  std::size_t index = 0;
  for (const LabelledRecord& record : records) {
    const std::string color = representation_color(record.code, index++);
    if (!record.altitude_m.empty() && record.altitude_m.size() == record.values.size()) {
      Series line;
      line.label = record.code;
      line.color = color;
      line.dashed = representation_dashed(record.code);
      line.x = record.altitude_m;
      line.y = record.values;
      figure.series.push_back(std::move(line));
    }
    if (record.statistics == nullptr) continue;
    Series points;
    points.style = SeriesStyle::Markers;
    points.marker = representation_marker(record.code);
    points.color = color;
    for (const json& p : elements_of(member(*record.statistics, "points"))) {
      points.x.push_back(p.value("altitude_m", std::nan("")));
      points.y.push_back(p.value("value", std::nan("")));
    }
    points.label = record.code + " selected extremes (" + std::to_string(points.x.size()) + ")";
    figure.series.push_back(std::move(points));
  }
  return figure;
}

std::vector<PlotInfo> extremes_plots(const json& result) {
  std::vector<PlotInfo> list;
  const json& extremes = member(result, "extremes");
  for (const std::string& c : coordinates(extremes)) {
    list.push_back({std::string(kPointsPrefix) + c, "Selected envelope extremes of " + coordinate_title(c),
                    "envelope"});
    list.push_back({std::string(kExcursionsPrefix) + c,
                    "Extreme excursion of " + coordinate_title(c) + " vs. reduced cumulative probability",
                    "probability"});
  }
  return list;
}

std::optional<Figure> extremes_figure(const json& job_request, const json& result, std::string_view name) {
  const json& extremes = member(result, "extremes");
  const bool probability = name.substr(0, kExcursionsPrefix.size()) == kExcursionsPrefix;
  const bool envelope = name.substr(0, kPointsPrefix.size()) == kPointsPrefix;
  if (!probability && !envelope) return std::nullopt;
  const std::string coordinate(name.substr(probability ? kExcursionsPrefix.size() : kPointsPrefix.size()));
  const std::vector<std::string> known = coordinates(extremes);
  if (std::find(known.begin(), known.end(), coordinate) == known.end()) return std::nullopt;

  if (probability) {
    std::vector<LabelledStatistics> sets;
    for (const std::string& code : representation_order(extremes)) {
      const json& stats = member(extremes.at(code), coordinate);
      if (stats.contains("excursions")) sets.push_back({code, &stats});
    }
    return excursion_probability_figure(
        "Extreme excursion of " + coordinate_title(coordinate) + " vs. reduced cumulative probability",
        subtitle_of(result) + " (CR-326 Figs. 35, 42-89)", "", sets);
  }
  std::vector<LabelledRecord> records;
  const json& sets = member(job_request, "sets");
  for (const std::string& code : representation_order(extremes)) {
    const json& stats = member(extremes.at(code), coordinate);
    if (!stats.contains("points")) continue;
    LabelledRecord record{code, {}, {}, &stats};
    // A sampled record in the request is drawn under its selected points.
    const json& entry = member(member(sets, code), coordinate);
    if (entry.contains("altitude_m") && entry.contains("values")) {
      record.altitude_m = numbers(entry.at("altitude_m"));
      record.values = numbers(entry.at("values"));
    }
    records.push_back(std::move(record));
  }
  return envelope_figure("Selected envelope extremes of " + coordinate_title(coordinate),
                         subtitle_of(result) + " (CR-326 Figs. 25-33)", coordinate_title(coordinate), "", records);
}

}  // namespace aeroresp::api::plots
