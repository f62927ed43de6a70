#include "api/jobs/flutter/flutter_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "api/outputs/plots/plot_labels.hpp"

namespace aeroresp::api::plots {
namespace {

using nlohmann::json;

std::string unit_or(const json& result, std::string_view field, std::string fallback) {
  const json& units = member(result, "units");
  const auto it = units.find(field);
  return it != units.end() && it->is_string() ? it->get<std::string>() : fallback;
}

// The Mach numbers the branches ran at; one of them goes in the subtitle, several in the labels.
std::set<double> branch_machs(const json& result) {
  std::set<double> machs;
  for (const json& b : elements_of(member(result, "branches"))) {
    if (b.contains("mach") && b.at("mach").is_number()) machs.insert(b.at("mach").get<double>());
  }
  return machs;
}

std::string branch_label(const json& branch, std::size_t index, bool with_mach) {
  std::string label = "mode ";
  const json& mode = member(branch, "mode");
  if (mode.is_string()) {
    label += mode.get<std::string>();
  } else if (mode.is_number()) {
    label += std::to_string(mode.get<long long>());
  } else {
    label += std::to_string(index + 1);
  }
  if (branch.contains("dominant_coordinate") && branch.at("dominant_coordinate").is_string()) {
    label += " (" + branch.at("dominant_coordinate").get<std::string>() + ")";
  }
  if (with_mach && branch.contains("mach") && branch.at("mach").is_number()) {
    char mach[32];
    std::snprintf(mach, sizeof mach, ", M %g", branch.at("mach").get<double>());
    label += mach;
  }
  return label;
}

// The lowest crossing per Mach number: the result's "boundary" when it has one.
const json& boundary_points(const json& result) {
  return member(result, "boundary").is_array() ? member(result, "boundary") : member(result, "flutter");
}

std::size_t distinct_machs(const json& points) {
  std::set<double> machs;
  for (const json& f : elements_of(points)) {
    if (f.contains("mach") && f.at("mach").is_number()) machs.insert(f.at("mach").get<double>());
  }
  return machs.size();
}

std::string flutter_subtitle(const json& result) {
  std::string text;
  const auto add = [&text](const std::string& part) { text += (text.empty() ? "" : ", ") + part; };
  if (result.contains("catalog") && result.at("catalog").is_string()) add(result.at("catalog").get<std::string>());
  const json& model = member(result, "model");
  if (model.contains("type") && model.at("type").is_string()) add(model.at("type").get<std::string>());
  if (result.contains("aerodynamics") && result.at("aerodynamics").is_string()) {
    add(result.at("aerodynamics").get<std::string>() + " aerodynamics");
  }
  if (result.contains("method") && result.at("method").is_string()) add(result.at("method").get<std::string>() + " method");
  const std::set<double> machs = branch_machs(result);
  if (machs.size() == 1) {
    char mach[32];
    std::snprintf(mach, sizeof mach, "M %g", *machs.begin());
    add(mach);
  }
  return text + " (MIT/WADC flutter report Figs. 10-13)";
}

// A catalog surface's measured flutter point (MIT/WADC report App. II Table 4, the result's
// "measured.flutter"): a marker at its speed (g = 0 on the V-g diagram, its frequency on the V-f
// diagram), or a note of the runs that did not flutter. Only on dimensional axes (m/s, Hz).
void add_measured_flutter(const json& result, bool damping, Figure& figure) {
  const json& measured = member(result, "measured");
  if (!measured.is_object() || unit_or(result, "speed", "") != "m/s" || unit_or(result, "frequency", "") != "Hz") return;
  const json& point = member(measured, "flutter");
  if (point.is_object()) {
    const double speed = number_or_nan(point, "speed_mps"), frequency = number_or_nan(point, "frequency_hz");
    if (!std::isfinite(speed) || (!damping && !std::isfinite(frequency))) return;
    char label[96];
    std::snprintf(label, sizeof label, "measured flutter, M %g (MIT Table 4)", number_or_nan(point, "mach"));
    Series m;
    m.label = label;
    m.style = SeriesStyle::Markers;
    m.marker = Marker::Square;
    m.color = "#d55e00";
    m.x = {speed};
    m.y = {damping ? 0.0 : frequency};
    figure.series.push_back(std::move(m));
    return;
  }
  for (const json& run : elements_of(member(measured, "runs_without_flutter"))) {
    const std::vector<double> machs = numbers(member(run, "mach")), speeds = numbers(member(run, "speed_mps"));
    for (std::size_t i = 0; i < std::min(machs.size(), speeds.size()); ++i) {
      char note[96];
      std::snprintf(note, sizeof note, "measured (MIT Table 4): no flutter at M %g, %g m/s", machs[i], speeds[i]);
      figure.notes.push_back(note);
    }
  }
}

// `field` of every branch point against speed; the flutter points marked at their crossing.
Figure branch_figure(const json& result, bool damping) {
  Figure figure;
  figure.title = damping ? "V-g diagram" : "V-f diagram";
  figure.subtitle = flutter_subtitle(result);
  figure.x = {"speed", unit_or(result, "speed", "m/s")};
  figure.y = damping ? Axis{"structural damping required g", unit_or(result, "damping", "")}
                     : Axis{"frequency", unit_or(result, "frequency", "Hz")};
  const bool with_mach = branch_machs(result).size() > 1;
  std::size_t index = 0;
  for (const json& branch : elements_of(member(result, "branches"))) {
    Series s;
    s.label = branch_label(branch, index, with_mach);
    s.color = palette()[index % palette().size()];
    ++index;
    for (const json& p : elements_of(member(branch, "points"))) {
      s.x.push_back(p.value("speed", std::nan("")));
      s.y.push_back(p.value(damping ? "damping" : "frequency", std::nan("")));
    }
    figure.series.push_back(std::move(s));
  }
  Series flutter;
  flutter.label = "g = 0 crossings";
  flutter.style = SeriesStyle::Markers;
  flutter.marker = Marker::Diamond;
  flutter.color = "#000000";
  for (const json& f : elements_of(member(result, "flutter"))) {
    flutter.x.push_back(f.value("speed", std::nan("")));
    flutter.y.push_back(damping ? 0.0 : f.value("frequency", std::nan("")));
  }
  add_measured_flutter(result, damping, figure);
  if (!flutter.x.empty()) figure.series.push_back(std::move(flutter));
  if (damping) {
    figure.reference_lines.push_back({ReferenceLine::Orientation::Horizontal, 0.0, "g = 0"});
  }
  return figure;
}

Figure boundary_figure(const json& result) {
  Figure figure;
  figure.title = "Flutter speed vs. Mach number";
  figure.subtitle = "the lowest crossing of each Mach number forms the boundary (MIT/WADC report Figs. 9, 12)";
  figure.x = {"Mach number", ""};
  figure.y = {"flutter speed", unit_or(result, "speed", "m/s")};
  figure.y.include_zero = true;
  // A boundary (one point per Mach number) is a line in Mach order; bare crossings are points.
  const bool boundary = member(result, "boundary").is_array();
  std::vector<std::pair<double, double>> points;
  for (const json& f : elements_of(boundary_points(result))) points.emplace_back(f.value("mach", std::nan("")), f.value("speed", std::nan("")));
  std::sort(points.begin(), points.end());
  Series s;
  s.label = boundary ? "flutter boundary" : "g = 0 crossings";
  s.style = boundary ? SeriesStyle::LineAndMarkers : SeriesStyle::Markers;
  s.color = "#0072b2";
  for (const auto& [mach, speed] : points) {
    s.x.push_back(mach);
    s.y.push_back(speed);
  }
  figure.series.push_back(std::move(s));
  return figure;
}

}  // namespace

std::vector<PlotInfo> flutter_plots(const json& result) {
  std::vector<PlotInfo> list;
  if (element_count(member(result, "branches")) > 0) {
    list.push_back({"v_g", "V-g diagram", "v_g"});
    list.push_back({"v_f", "V-f diagram", "v_f"});
  }
  if (distinct_machs(boundary_points(result)) >= 2) list.push_back({"flutter_boundary", "Flutter speed vs. Mach number", "boundary"});
  return list;
}

std::optional<Figure> flutter_figure(const json& result, std::string_view name) {
  const bool branches = element_count(member(result, "branches")) > 0;
  if (name == "v_g" && branches) return branch_figure(result, true);
  if (name == "v_f" && branches) return branch_figure(result, false);
  if (name == "flutter_boundary" && distinct_machs(boundary_points(result)) >= 2) return boundary_figure(result);
  return std::nullopt;
}

}  // namespace aeroresp::api::plots
