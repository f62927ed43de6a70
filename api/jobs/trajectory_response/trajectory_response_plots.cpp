#include "api/jobs/trajectory_response/trajectory_response_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "api/outputs/plots/plot_labels.hpp"

namespace aeroresp::api::plots {
namespace {

using nlohmann::json;

constexpr std::string_view kTimePrefix = "trajectory_time_";
constexpr std::string_view kAltitudePrefix = "trajectory_altitude_";
constexpr std::string_view kStabilityName = "trajectory_stability";

std::vector<std::string> trajectory_coordinates(const json& result) {
  std::vector<std::string> names;
  const json& responses = member(member(result, "history"), "responses");
  for (const std::string& code : representation_order(responses)) {
    for (const auto& [name, v] : responses.at(code).items()) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  return names;
}

std::string trajectory_words(const json& result) {
  const json& coefficients = member(result, "coefficients");
  std::string how = coefficients.is_object() ? "coefficients frozen at " + json(coefficients.value("frozen_at_s", 0.0)).dump() + " s"
                                             : "coefficients interpolated between the bands";
  return result.value("vehicle", "vehicle") + ", wind component " + member(result, "wind").value("component", std::string("?")) +
         ", " + how;
}

Figure history_figure(const json& result, const std::string& coordinate, bool against_altitude) {
  Figure figure;
  figure.title = "Response of " + coordinate_title(coordinate) + " along the flight" +
                 (against_altitude ? " vs. altitude" : " vs. flight time");
  figure.subtitle = trajectory_words(result);
  figure.x = against_altitude ? Axis{"altitude", "m"} : Axis{"flight time", "s"};
  figure.y = {coordinate_title(coordinate), coordinate_unit(member(result, "units"), coordinate)};
  const json& history = member(result, "history");
  const std::vector<double> x = numbers(member(history, against_altitude ? "altitude_m" : "time_s"));
  const json& responses = member(history, "responses");
  std::size_t index = 0;
  for (const std::string& code : representation_order(responses)) {
    const json& values = member(responses.at(code), coordinate);
    if (!values.is_array()) continue;
    Series s(code, x, numbers(values));
    s.color = representation_color(code, index++);
    s.dashed = representation_dashed(code);
    figure.series.push_back(std::move(s));
  }
  // Frozen bands over their windows, thin markers so the trajectory's lines stay readable.
  for (const json& band : elements_of(member(member(result, "frozen"), "bands"))) {
    const std::vector<double> bx = numbers(member(band, against_altitude ? "altitude_m" : "time_s"));
    const json& per_rep = member(band, "responses");
    std::size_t k = 0;
    for (const std::string& code : representation_order(per_rep)) {
      const json& values = member(per_rep.at(code), coordinate);
      if (!values.is_array()) continue;
      char label[64];
      std::snprintf(label, sizeof label, "%s frozen at %g s", code.c_str(), band.value("flight_time_s", 0.0));
      Series s(label, bx, numbers(values));
      s.color = representation_color(code, k++);
      s.dashed = true;
      figure.series.push_back(std::move(s));
    }
  }
  // The bands' times (or the altitudes flown at them).
  for (const json& b : elements_of(member(member(result, "stability"), "bands"))) {
    char label[48];
    std::snprintf(label, sizeof label, "%g s", b.value("flight_time_s", 0.0));
    figure.reference_lines.push_back({ReferenceLine::Orientation::Vertical,
                                      against_altitude ? b.value("altitude_m", 0.0) : b.value("flight_time_s", 0.0), label});
  }
  return figure;
}

Figure stability_figure(const json& result) {
  Figure figure;
  figure.title = "Largest real part of the frozen roots along the flight";
  figure.subtitle = trajectory_words(result) + " (the translation drift's root at 0 excepted)";
  figure.x = {"flight time", "s"};
  figure.y = {"largest real part", "1/s"};
  Series s;
  s.label = "frozen state matrix";
  s.style = SeriesStyle::LineAndMarkers;
  for (const json& b : elements_of(member(member(result, "stability"), "bands"))) {
    s.x.push_back(b.value("flight_time_s", std::nan("")));
    s.y.push_back(number_or_nan(b, "max_real_part_per_s"));
  }
  figure.series.push_back(std::move(s));
  figure.reference_lines.push_back({ReferenceLine::Orientation::Horizontal, 0.0, "neutral"});
  return figure;
}

}  // namespace

std::vector<PlotInfo> trajectory_response_plots(const json& result) {
  std::vector<PlotInfo> list;
  for (const std::string& c : trajectory_coordinates(result)) {
    list.push_back({std::string(kTimePrefix) + c, "Response of " + coordinate_title(c) + " along the flight vs. flight time",
                    "time_history"});
    list.push_back({std::string(kAltitudePrefix) + c, "Response of " + coordinate_title(c) + " along the flight vs. altitude",
                    "wind_response"});
  }
  if (element_count(member(member(result, "stability"), "bands")) > 0 ||
      !member(member(result, "stability"), "bands").empty()) {
    list.push_back({std::string(kStabilityName), "Largest real part of the frozen roots along the flight", "flight_time"});
  }
  return list;
}

std::optional<Figure> trajectory_response_figure(const json& result, std::string_view name) {
  if (name == kStabilityName) {
    if (element_count(member(member(result, "stability"), "bands")) == 0 &&
        member(member(result, "stability"), "bands").empty()) {
      return std::nullopt;
    }
    return stability_figure(result);
  }
  const auto starts = [&](std::string_view prefix) { return name.substr(0, prefix.size()) == prefix; };
  const bool time = starts(kTimePrefix);
  if (!time && !starts(kAltitudePrefix)) return std::nullopt;
  const std::string coordinate(name.substr((time ? kTimePrefix : kAltitudePrefix).size()));
  const auto known = trajectory_coordinates(result);
  if (std::find(known.begin(), known.end(), coordinate) == known.end()) return std::nullopt;
  return history_figure(result, coordinate, !time);
}

}  // namespace aeroresp::api::plots
