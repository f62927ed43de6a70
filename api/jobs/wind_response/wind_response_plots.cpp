#include "api/jobs/wind_response/wind_response_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "api/jobs/extremes/extremes_plots.hpp"
#include "api/outputs/deferred_result.hpp"
#include "api/outputs/plots/plot_labels.hpp"

namespace aeroresp::api::plots {
namespace {

using nlohmann::json;

constexpr std::string_view kWindPrefix = "wind_";
constexpr std::string_view kResponseExcursionsPrefix = "excursions_";
constexpr std::string_view kAveragesPrefix = "averages_";
constexpr std::string_view kMaximaPrefix = "maxima_";

// Coordinates of a band's per-representation object, in first-seen order.
std::vector<std::string> representation_coordinates(const json& per_representation) {
  std::vector<std::string> names;
  for (const std::string& code : representation_order(per_representation)) {
    for (const auto& [name, v] : per_representation.at(code).items()) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  return names;
}

bool has_statistics(const json& stats) {
  return stats.is_object() && stats.contains("excursions") &&
         (!stats.at("excursions").empty() || presented_deferred(stats.at("excursions")) != nullptr);
}

std::string band_title(const json& band) {
  char text[64];
  std::snprintf(text, sizeof text, "%g s F.T. band", band.value("flight_time_s", 0.0));
  return text;
}

std::string wind_words(const json& result) {
  const json& wind = member(result, "wind");
  return result.value("vehicle", "vehicle") + ", wind component " + wind.value("component", std::string("?"));
}

std::string wind_title(const std::string& coordinate, const json& band) {
  return "Wind-induced response of " + coordinate_title(coordinate) + " - " + band_title(band);
}

std::string excursion_title(const std::string& coordinate, const json& band) {
  return "Extreme excursion of " + coordinate_title(coordinate) + " vs. reduced cumulative probability - " +
         band_title(band);
}

// Splits "<prefix><tag>_<coordinate>" into the band with that tag and the coordinate.
// (A band of bands left in a large stored result is read into `storage`.)
const json* find_response_band(const json& result, std::string_view rest, std::string& coordinate, json& storage) {
  const std::size_t cut = rest.find('_');
  if (cut == std::string_view::npos) return nullptr;
  const std::string_view tag = rest.substr(0, cut);
  coordinate = std::string(rest.substr(cut + 1));
  for (const json& band : elements_of(member(result, "bands"))) {
    if (flight_time_tag(band.value("flight_time_s", std::nan(""))) == tag) {
      return &kept_element(member(result, "bands"), band, storage);
    }
  }
  return nullptr;
}

// Coordinates with statistics in at least one band, in first-seen order.
std::vector<std::string> statistics_coordinates(const json& result) {
  std::vector<std::string> names;
  for (const json& band : elements_of(member(result, "bands"))) {
    const json& extremes = member(band, "extremes");
    for (const std::string& name : representation_coordinates(extremes)) {
      bool any = false;
      for (const std::string& code : representation_order(extremes)) {
        any = any || has_statistics(member(extremes.at(code), name));
      }
      if (any && std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  return names;
}

// One line per representation over the bands: `field` of each band's statistics (Figs. 90-99).
Figure over_flight_time(const json& result, const std::string& coordinate, bool maxima) {
  Figure figure;
  figure.title = std::string(maxima ? "Maximum response of " : "Average response of ") +
                 coordinate_title(coordinate) + " vs. flight time";
  figure.subtitle = wind_words(result) + (maxima ? " (expected: lines; observed: markers)" : " (CR-326 Figs. 90-99)");
  figure.x = {"flight time", "s"};
  figure.y = {std::string(maxima ? "maximum " : "local average ") + coordinate_title(coordinate),
              coordinate_unit(member(result, "units"), coordinate)};
  std::vector<std::string> codes;
  for (const json& band : elements_of(member(result, "bands"))) {
    for (const std::string& code : representation_order(member(band, "extremes"))) {
      if (std::find(codes.begin(), codes.end(), code) == codes.end()) codes.push_back(code);
    }
  }
  std::size_t index = 0;
  for (const std::string& code : codes) {
    const std::string color = representation_color(code, index++);
    Series line, observed;
    line.label = maxima ? code + " expected maximum" : code;
    line.style = SeriesStyle::LineAndMarkers;
    line.marker = representation_marker(code);
    line.color = color;
    line.dashed = representation_dashed(code);
    observed.label = code + " observed maximum";
    observed.style = SeriesStyle::Markers;
    observed.marker = Marker::Diamond;
    observed.color = color;
    for (const json& band : elements_of(member(result, "bands"))) {
      const json& stats = member(member(member(band, "extremes"), code), coordinate);
      if (!has_statistics(stats)) continue;
      const double t = band.value("flight_time_s", std::nan(""));
      line.x.push_back(t);
      line.y.push_back(number_or_nan(stats, maxima ? "expected_max" : "local_average"));
      observed.x.push_back(t);
      observed.y.push_back(number_or_nan(stats, "observed_max"));
    }
    if (line.x.empty()) continue;
    figure.series.push_back(std::move(line));
    if (maxima) figure.series.push_back(std::move(observed));
  }
  return figure;
}

}  // namespace

std::vector<PlotInfo> wind_response_plots(const json& result) {
  std::vector<PlotInfo> list;
  for (const json& band : elements_of(member(result, "bands"))) {
    const std::string tag = flight_time_tag(band.value("flight_time_s", std::nan("")));
    for (const std::string& c : representation_coordinates(member(band, "responses"))) {
      list.push_back({std::string(kWindPrefix) + tag + "_" + c, wind_title(c, band), "wind_response"});
    }
  }
  for (const json& band : elements_of(member(result, "bands"))) {
    const std::string tag = flight_time_tag(band.value("flight_time_s", std::nan("")));
    const json& extremes = member(band, "extremes");
    for (const std::string& c : representation_coordinates(extremes)) {
      bool any = false;
      for (const std::string& code : representation_order(extremes)) {
        any = any || has_statistics(member(extremes.at(code), c));
      }
      if (any) list.push_back({std::string(kResponseExcursionsPrefix) + tag + "_" + c, excursion_title(c, band), "probability"});
    }
  }
  for (const std::string& c : statistics_coordinates(result)) {
    list.push_back({std::string(kAveragesPrefix) + c, "Average response of " + coordinate_title(c) + " vs. flight time",
                    "flight_time"});
    list.push_back({std::string(kMaximaPrefix) + c, "Maximum response of " + coordinate_title(c) + " vs. flight time",
                    "flight_time"});
  }
  return list;
}

// The coordinate's own convergence flag (bands[i].convergence), else the band's.
static bool wind_band_coordinate_converged(const json& band, const std::string& coordinate) {
  const auto found = band.find("convergence");
  if (found != band.end() && found->is_object() && found->contains(coordinate)) {
    return found->at(coordinate).value("converged", true);
  }
  return band.value("converged", true);
}

std::optional<Figure> wind_response_figure(const json& result, std::string_view name) {
  const auto starts = [&](std::string_view prefix) { return name.substr(0, prefix.size()) == prefix; };
  const json& units = member(result, "units");
  if (starts(kAveragesPrefix) || starts(kMaximaPrefix)) {
    const bool maxima = starts(kMaximaPrefix);
    const std::string coordinate(name.substr((maxima ? kMaximaPrefix : kAveragesPrefix).size()));
    const std::vector<std::string> known = statistics_coordinates(result);
    if (std::find(known.begin(), known.end(), coordinate) == known.end()) return std::nullopt;
    return over_flight_time(result, coordinate, maxima);
  }
  const bool wind = starts(kWindPrefix);
  if (!wind && !starts(kResponseExcursionsPrefix)) return std::nullopt;
  std::string coordinate;
  json band_storage;
  const json* band = find_response_band(result, name.substr((wind ? kWindPrefix : kResponseExcursionsPrefix).size()),
                                        coordinate, band_storage);
  if (band == nullptr) return std::nullopt;
  const json& extremes = member(*band, "extremes");
  const std::string unit = coordinate_unit(units, coordinate);
  const std::vector<double> window = numbers(member(*band, "window_m"));
  char subtitle[200];
  std::snprintf(subtitle, sizeof subtitle, "%s, window %g-%g m, every %g m%s", wind_words(result).c_str(),
                window.size() > 0 ? window[0] : std::nan(""), window.size() > 1 ? window[1] : std::nan(""),
                band->value("response_increment_m", std::nan("")),
                wind_band_coordinate_converged(*band, coordinate) ? "" : ", not converged when the window opens");
  if (wind) {
    const json& responses = member(*band, "responses");
    const std::vector<double> altitude = numbers(member(*band, "altitude_m"));
    std::vector<LabelledRecord> records;
    for (const std::string& code : representation_order(responses)) {
      const json& values = member(responses.at(code), coordinate);
      if (!values.is_array()) continue;
      const json& stats = member(member(extremes, code), coordinate);
      records.push_back({code, altitude, numbers(values), has_statistics(stats) ? &stats : nullptr});
    }
    if (records.empty()) return std::nullopt;
    return envelope_figure(wind_title(coordinate, *band), std::string(subtitle) + " (CR-326 Figs. 25-33)",
                           coordinate_title(coordinate), unit, records);
  }
  std::vector<LabelledStatistics> sets;
  for (const std::string& code : representation_order(extremes)) {
    const json& stats = member(extremes.at(code), coordinate);
    if (has_statistics(stats)) sets.push_back({code, &stats});
  }
  if (sets.empty()) return std::nullopt;
  return excursion_probability_figure(excursion_title(coordinate, *band),
                                      std::string(subtitle) + " (CR-326 Figs. 35, 42-89)", unit, sets);
}

}  // namespace aeroresp::api::plots
