#include "api/jobs/impulse_response/impulse_response_plots.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "api/outputs/plots/plot_labels.hpp"

namespace aeroresp::api::plots {
namespace {

using nlohmann::json;

constexpr std::string_view kResponsePrefix = "response_";

// The coordinates in the order the result lists them for its first representation.
std::vector<std::string> impulse_coordinates(const json& result) {
  std::vector<std::string> names;
  const json& responses = member(result, "responses");
  const std::vector<std::string> reps = representation_order(responses);
  if (reps.empty()) return names;
  for (const auto& [name, values] : responses.at(reps.front()).items()) names.push_back(name);
  return names;
}

std::string response_title(const json& result, const std::string& coordinate) {
  const bool impulse = result.value("input", "impulse") == "impulse";
  return std::string(impulse ? "Impulsive" : "Indicial") + " response of " + coordinate_title(coordinate);
}

std::string band_subtitle(const json& result, const char* figures) {
  char text[200];
  std::snprintf(text, sizeof text, "%s, %g s flight time, integrator %s (%s)",
                result.value("vehicle", "vehicle").c_str(), result.value("flight_time_s", 0.0),
                result.value("integrator", "exact").c_str(), figures);
  return text;
}

}  // namespace

std::vector<PlotInfo> response_plots(const json& result) {
  std::vector<PlotInfo> list;
  for (const std::string& c : impulse_coordinates(result)) {
    list.push_back({std::string(kResponsePrefix) + c, response_title(result, c), "time_history"});
  }
  return list;
}

std::optional<Figure> response_figure(const json& result, std::string_view name) {
  if (name.substr(0, kResponsePrefix.size()) != kResponsePrefix) return std::nullopt;
  const std::string coordinate(name.substr(kResponsePrefix.size()));
  const json& responses = member(result, "responses");
  Figure figure;
  figure.title = response_title(result, coordinate);
  figure.subtitle = band_subtitle(result, "CR-326 Figs. 7-24");
  const json& units = member(result, "units");
  figure.x = {"time after the nose meets the gust", units.value("time_s", std::string("s"))};
  figure.y = {coordinate_title(coordinate), coordinate_unit(units, coordinate)};
  const std::vector<double> time = numbers(member(result, "time_s"));
  std::size_t index = 0;
  for (const std::string& code : representation_order(responses)) {
    const json& values = member(responses.at(code), coordinate);
    if (!values.is_array()) continue;
    Series s;
    s.label = code;
    s.x = time;
    s.y = numbers(values);
    s.y.resize(s.x.size(), std::nan(""));
    s.color = representation_color(code, index++);
    s.dashed = representation_dashed(code);
    figure.series.push_back(std::move(s));
  }
  if (figure.series.empty()) return std::nullopt;
  const json& steady = member(result, "steady_state");
  if (result.value("input", "impulse") == "step" && steady.contains(coordinate) && steady.at(coordinate).is_number()) {
    figure.reference_lines.push_back(
        {ReferenceLine::Orientation::Horizontal, steady.at(coordinate).get<double>(), "steady state (s \u2192 0)"});
  }
  figure.y.include_zero = true;
  return figure;
}

}  // namespace aeroresp::api::plots
