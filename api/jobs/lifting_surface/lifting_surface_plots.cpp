#include "api/jobs/lifting_surface/lifting_surface_plots.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "api/outputs/deferred_result.hpp"
#include "api/outputs/plots/plot_labels.hpp"

namespace aeroresp::api::plots {
namespace {

using nlohmann::json;

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

std::string lifting_surface_subtitle(const json& result) {
  std::string text = "Mach box method";
  if (result.contains("mach") && result.at("mach").is_number()) text += ", M " + format("%g", result.at("mach").get<double>());
  if (result.contains("source") && result.at("source").is_string()) text += ", " + result.at("source").get<std::string>();
  return text;
}

// The first reduced frequency's pressure jump of `motion` (read into `storage` from a list left
// in a large stored result).
const json* pressure_of(const json& result, const std::string& motion, json& storage) {
  const json& list = member(result, "pressure_jump");
  if (element_count(list) == 0) return nullptr;
  json first;
  const double first_k = first_element(list, first).value("reduced_frequency", 0.0);
  for (const json& p : elements_of(list)) {
    if (p.value("reduced_frequency", -1.0) == first_k && p.value("motion", std::string()) == motion) {
      return &kept_element(list, p, storage);
    }
  }
  return nullptr;
}

Figure pressure_figure(const json& result, const json& p) {
  Figure f;
  const std::string motion = p.value("motion", std::string());
  const double k = p.value("reduced_frequency", 0.0);
  f.title = "Pressure jump, " + motion + (k == 0.0 ? ", steady" : ", k = " + format("%g", k));
  f.subtitle = lifting_surface_subtitle(result) + "; per unit motion, lower minus upper surface";
  f.x = {"chordwise position (x - x_le)/c", ""};
  f.y = {"Delta p / q", ""};
  std::size_t index = 0;
  for (const json& strip : elements_of(member(p, "strips"))) {
    const double le = strip.value("leading_edge_x_m", 0.0), te = strip.value("trailing_edge_x_m", 1.0);
    const double chord = te - le;
    const std::string at = "y = " + format("%.3g", strip.value("y_m", 0.0)) + " m";
    Series re, im;
    re.label = at + (k == 0.0 ? "" : ", real");
    im.label = at + ", imaginary";
    re.color = im.color = palette()[index++ % palette().size()];
    re.style = im.style = SeriesStyle::LineAndMarkers;
    im.dashed = true;
    json x_storage, real_storage, imag_storage;  // arrays left in a large stored result
    const json& x = whole_array(member(strip, "x_m"), x_storage);
    const json& dcp_real = whole_array(member(strip, "dcp_real"), real_storage);
    const json& dcp_imag = whole_array(member(strip, "dcp_imag"), imag_storage);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double xi = chord > 0.0 ? (x.at(i).get<double>() - le) / chord : std::nan("");
      re.x.push_back(xi);
      im.x.push_back(xi);
      re.y.push_back(dcp_real.at(i).get<double>());
      im.y.push_back(dcp_imag.at(i).get<double>());
    }
    f.series.push_back(std::move(re));
    if (k != 0.0) f.series.push_back(std::move(im));
  }
  f.notes.push_back("box centres; slope of the potential by central differences");
  return f;
}

Figure span_load_figure(const json& result) {
  Figure f;
  f.title = "Span load, steady pitch";
  f.subtitle = lifting_surface_subtitle(result);
  f.x = {"span station y", "m"};
  f.y = {"c c_l per rad", "m"};
  f.y.include_zero = true;
  Series s;
  s.label = "c c_l / alpha";
  s.style = SeriesStyle::LineAndMarkers;
  for (const json& p : elements_of(member(result, "span_load"))) {
    s.x.push_back(p.value("y_m", std::nan("")));
    s.y.push_back(p.value("ccl_per_rad", std::nan("")));
  }
  f.series.push_back(std::move(s));
  return f;
}

Figure forces_figure(const json& result) {
  Figure f;
  f.title = "Generalized aerodynamic forces Q_ij(k)";
  f.subtitle = lifting_surface_subtitle(result) + "; half wing, F_i = q Sum Q_ij q_j";
  f.x = {"reduced frequency k", ""};
  f.y = {"Q_ij", "m^2 per unit motions"};
  const json& forces = member(result, "generalized_forces");
  const json& names = member(result, "modes");
  const std::size_t n = element_count(names);
  std::size_t index = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const std::string label = "Q(" + names.at(i).get<std::string>() + ", " + names.at(j).get<std::string>() + ")";
      Series re, im;
      re.label = label + " real";
      im.label = label + " imaginary";
      re.color = im.color = palette()[index++ % palette().size()];
      re.style = im.style = SeriesStyle::LineAndMarkers;
      im.dashed = true;
      for (const json& q : elements_of(forces)) {
        re.x.push_back(q.value("reduced_frequency", std::nan("")));
        im.x.push_back(re.x.back());
        json real_storage, imag_storage;  // rows left in a large stored result
        re.y.push_back(whole_array(q.at("Q_real").at(i), real_storage).at(j).get<double>());
        im.y.push_back(whole_array(q.at("Q_imag").at(i), imag_storage).at(j).get<double>());
      }
      f.series.push_back(std::move(re));
      f.series.push_back(std::move(im));
    }
  }
  return f;
}

}  // namespace

std::vector<PlotInfo> lifting_surface_plots(const json& result) {
  std::vector<PlotInfo> list;
  for (const json& m : elements_of(member(result, "modes"))) {
    json pressure;
    if (!m.is_string() || pressure_of(result, m.get<std::string>(), pressure) == nullptr) continue;
    list.push_back({"pressure_jump_" + m.get<std::string>(), "Pressure jump, " + m.get<std::string>(), "pressure_jump"});
  }
  if (element_count(member(result, "span_load")) > 0) list.push_back({"span_load", "Span load, steady pitch", "span_load"});
  if (element_count(member(result, "generalized_forces")) >= 2 && element_count(member(result, "modes")) <= 4) {
    list.push_back({"generalized_forces", "Generalized aerodynamic forces Q_ij(k)", "generalized_forces"});
  }
  return list;
}

std::optional<Figure> lifting_surface_figure(const json& result, std::string_view name) {
  for (const PlotInfo& info : lifting_surface_plots(result)) {
    if (info.name != name) continue;
    if (info.kind == "pressure_jump") {
      const std::string motion(name.substr(std::string_view("pressure_jump_").size()));
      json pressure;
      return pressure_figure(result, *pressure_of(result, motion, pressure));
    }
    if (info.kind == "span_load") return span_load_figure(result);
    return forces_figure(result);
  }
  return std::nullopt;
}

}  // namespace aeroresp::api::plots
