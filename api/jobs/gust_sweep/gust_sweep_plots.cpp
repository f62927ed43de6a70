#include "api/jobs/gust_sweep/gust_sweep_plots.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "api/outputs/plots/plot_labels.hpp"
#include "core/response/output_coordinates.hpp"

namespace aeroresp::api::plots {
namespace {

using nlohmann::json;

struct SweepQuantity {
  std::string_view name, field, title, axis;
};

constexpr SweepQuantity kQuantities[] = {
    {"sweep_force", "max_generalized_force", "Maximum gust-induced generalized force vs. gust wavelength",
     "maximum generalized force"},
    {"sweep_response", "max_response", "Maximum response vs. gust wavelength", "maximum response"},
};

std::string unit_of(const json& result, std::string_view field) {
  const json& units = member(result, "units");
  const auto it = units.find(field);
  return it != units.end() && it->is_string() ? it->get<std::string>() : "";
}

constexpr std::string_view kCoordinatePrefix = "coordinate_";

// The coordinates of a coupled sweep's rows ({"coordinates": {rep: {coordinate: max}}}).
std::vector<std::string> sweep_coordinates(const json& rows) {
  std::vector<std::string> names;
  if (element_count(rows) == 0) return names;
  json first;  // the first row alone, of rows left in a large stored result
  const json& per_rep = member(first_element(rows, first), "coordinates");
  for (const std::string& code : representation_order(per_rep)) {
    for (const auto& [name, v] : per_rep.at(code).items()) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  return names;
}

std::string coordinate_sweep_title(const std::string& coordinate) {
  return "Maximum " + coordinate_title(coordinate) + " vs. gust wavelength";
}

// A gust wavelength axis, logarithmic when the sweep spans more than a factor of 20.
Axis wavelength_axis(const std::vector<double>& wavelengths) {
  Axis axis{"gust wavelength L_g", "m"};
  double lo = INFINITY, hi = 0.0;
  for (const double lg : wavelengths) {
    if (std::isfinite(lg) && lg > 0.0) {
      lo = std::min(lo, lg);
      hi = std::max(hi, lg);
    }
  }
  if (hi > 0.0 && hi / lo > 20.0) axis.scale = Scale::Log10;
  return axis;
}

void mark_resonance(const json& result, Figure& figure) {
  const json& resonance = member(result, "resonance_wavelength_m");
  if (resonance.is_number()) {
    figure.reference_lines.push_back({ReferenceLine::Orientation::Vertical, resonance.get<double>(), "resonance"});
  }
}

// Every coordinate's maximum over the sweep, one line per representation (coupled sweeps).
std::optional<Figure> coordinate_figure(const json& result, const std::string& coordinate) {
  const json& rows = member(result, "rows");
  const std::vector<std::string> known = sweep_coordinates(rows);
  if (std::find(known.begin(), known.end(), coordinate) == known.end()) return std::nullopt;
  Figure figure;
  figure.title = coordinate_sweep_title(coordinate);
  figure.subtitle = result.value("vehicle", std::string("vehicle")) + ", coupled model (Lockheed N-3C-70-2 Fig. 11)";
  // The lines' numbers alone, read row by row (one row at a time of rows left in a large stored
  // result): each row's wavelength and the coordinate's maximum in each representation.
  json first;
  const std::vector<std::string> codes = representation_order(member(first_element(rows, first), "coordinates"));
  std::vector<double> sort_keys, row_wavelengths;
  std::vector<std::vector<double>> values(codes.size());
  for (const json& row : elements_of(rows)) {
    sort_keys.push_back(row.value("wavelength_m", 0.0));
    row_wavelengths.push_back(row.value("wavelength_m", std::nan("")));
    for (std::size_t c = 0; c < codes.size(); ++c) {
      const json& v = member(member(member(row, "coordinates"), codes[c]), coordinate);
      values[c].push_back(v.is_number() ? v.get<double>() : std::nan(""));
    }
  }
  // Rows in wavelength order, so the lines do not double back however the job listed them.
  std::vector<std::size_t> ordered(sort_keys.size());
  for (std::size_t k = 0; k < ordered.size(); ++k) ordered[k] = k;
  std::sort(ordered.begin(), ordered.end(), [&sort_keys](std::size_t a, std::size_t b) { return sort_keys[a] < sort_keys[b]; });
  std::vector<double> wavelengths;
  for (const std::size_t k : ordered) wavelengths.push_back(row_wavelengths[k]);
  figure.x = wavelength_axis(wavelengths);
  figure.y = {"maximum " + coordinate_title(coordinate), response::coordinate_unit_symbol(coordinate).value_or("")};
  figure.y.include_zero = true;
  std::size_t index = 0;
  for (std::size_t c = 0; c < codes.size(); ++c) {
    const std::string& code = codes[c];
    Series s;
    s.label = code;
    s.style = SeriesStyle::LineAndMarkers;
    s.marker = representation_marker(code);
    s.color = representation_color(code, index++);
    s.dashed = representation_dashed(code);
    s.x = wavelengths;
    for (const std::size_t k : ordered) s.y.push_back(values[c][k]);
    figure.series.push_back(std::move(s));
  }
  mark_resonance(result, figure);
  return figure;
}

}  // namespace

std::vector<PlotInfo> gust_sweep_plots(const json& result) {
  std::vector<PlotInfo> list;
  const json& rows = member(result, "rows");
  if (element_count(rows) == 0) return list;
  json first;  // the first row alone, of rows left in a large stored result
  for (const SweepQuantity& q : kQuantities) {
    if (first_element(rows, first).contains(q.field)) list.push_back({std::string(q.name), std::string(q.title), "gust_sweep"});
  }
  for (const std::string& c : sweep_coordinates(rows)) {
    list.push_back({std::string(kCoordinatePrefix) + c, coordinate_sweep_title(c), "gust_sweep_coordinates"});
  }
  return list;
}

std::optional<Figure> gust_sweep_figure(const json& result, std::string_view name) {
  if (name.substr(0, kCoordinatePrefix.size()) == kCoordinatePrefix) {
    return coordinate_figure(result, std::string(name.substr(kCoordinatePrefix.size())));
  }
  const SweepQuantity* quantity = nullptr;
  for (const SweepQuantity& q : kQuantities) {
    if (q.name == name) quantity = &q;
  }
  const json& rows = member(result, "rows");
  json first;  // the first row alone, of rows left in a large stored result
  if (quantity == nullptr || element_count(rows) == 0 || !first_element(rows, first).contains(quantity->field)) {
    return std::nullopt;
  }
  Figure figure;
  figure.title = std::string(quantity->title);
  figure.subtitle = result.value("vehicle", std::string("vehicle")) + " (Lockheed N-3C-70-2 Figs. 10-11)";
  figure.y = {std::string(quantity->axis), unit_of(result, quantity->field)};
  figure.y.include_zero = true;

  Series sweep, resonant;
  sweep.label = std::string(quantity->axis);
  sweep.style = SeriesStyle::LineAndMarkers;
  sweep.color = "#0072b2";
  resonant.label = "at resonance";
  resonant.style = SeriesStyle::Markers;
  resonant.marker = Marker::Diamond;
  resonant.color = "#d55e00";
  // Rows in wavelength order, so the line does not double back however the job listed them.
  std::vector<std::pair<double, double>> points;
  for (const json& row : elements_of(rows)) {
    const double lg = row.value("wavelength_m", std::nan("")), v = row.value(quantity->field, std::nan(""));
    points.emplace_back(lg, v);
    if (row.value("at_resonance", false)) {
      resonant.x.push_back(lg);
      resonant.y.push_back(v);
    }
  }
  std::sort(points.begin(), points.end());
  if (points.size() > 40) sweep.style = SeriesStyle::Line;  // dense sweeps: markers would merge
  for (const auto& [lg, v] : points) {
    sweep.x.push_back(lg);
    sweep.y.push_back(v);
  }
  figure.x = wavelength_axis(sweep.x);
  figure.series.push_back(std::move(sweep));
  if (!resonant.x.empty()) figure.series.push_back(std::move(resonant));
  mark_resonance(result, figure);
  return figure;
}

}  // namespace aeroresp::api::plots
