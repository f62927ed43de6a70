#include "api/jobs/growth_functions/growth_functions_plots.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "api/outputs/deferred_result.hpp"
#include "api/outputs/plots/plot_labels.hpp"

namespace aeroresp::api::plots {
namespace {

using nlohmann::json;

// Which force a plot shows: "N", "M" or "Q" with its mode number.
struct ForcePick {
  std::string key;
  int mode = 0;  // 1-based for "Q"
};

std::size_t modal_count(const json& result) {
  const json& steady = member(result, "steady_state");
  json storage;  // an array left in a large stored result
  if (steady.contains("Q") && steady.at("Q").is_array()) return whole_array(steady.at("Q"), storage).size();
  for (const auto& [code, forces] : member(result, "series").items()) {
    if (forces.contains("Q") && forces.at("Q").is_array()) return forces.at("Q").size();
  }
  return 0;
}

std::string input_words(const json& result) {
  return result.value("input", "step") == "impulse" ? "a unit impulse wind" : "a unit step wind";
}

std::string force_title(const ForcePick& pick) {
  if (pick.key == "N") return "Normal force N";
  if (pick.key == "M") return "Moment M about the c.g.";
  return "Generalized force Q" + std::to_string(pick.mode) + " of the " + ordinal(pick.mode) +
         " bending mode";
}

std::optional<ForcePick> parse_name(std::string_view name, std::size_t modes) {
  if (name == "normal_force") return ForcePick{"N", 0};
  if (name == "moment") return ForcePick{"M", 0};
  constexpr std::string_view kModal = "modal_force_";
  if (name.substr(0, kModal.size()) == kModal) {
    const std::string digits(name.substr(kModal.size()));
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return {};
    const int m = std::stoi(digits);
    if (m >= 1 && static_cast<std::size_t>(m) <= modes) return ForcePick{"Q", m};
  }
  return std::nullopt;
}

// The force's values; Q's element `pick.mode` is read through `storage` when Q is an array of
// numbers left in a large stored result (the pointer is then into `storage`).
const json* force_values(const json& forces, const ForcePick& pick, json& storage) {
  if (!forces.contains(pick.key)) return nullptr;
  if (pick.key != "Q") return &forces.at(pick.key);
  const json& v = whole_array(forces.at(pick.key), storage);
  if (!v.is_array() || v.size() < static_cast<std::size_t>(pick.mode)) return nullptr;
  return &v.at(static_cast<std::size_t>(pick.mode - 1));
}

std::string engineering(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

}  // namespace

std::vector<PlotInfo> growth_function_plots(const json& result) {
  std::vector<PlotInfo> list;
  const std::string per = " for " + input_words(result);
  list.push_back({"normal_force", force_title({"N", 0}) + per, "time_history"});
  list.push_back({"moment", force_title({"M", 0}) + per, "time_history"});
  for (std::size_t m = 1; m <= modal_count(result); ++m) {
    const ForcePick pick{"Q", static_cast<int>(m)};
    list.push_back({"modal_force_" + std::to_string(m), force_title(pick) + per, "time_history"});
  }
  return list;
}

std::optional<Figure> growth_function_figure(const json& result, std::string_view name) {
  const std::optional<ForcePick> pick = parse_name(name, modal_count(result));
  if (!pick) return std::nullopt;
  const json& units = member(result, "units");
  const json& flow = member(result, "flow");

  Figure figure;
  figure.title = force_title(*pick) + " for " + input_words(result);
  char subtitle[160];
  std::snprintf(subtitle, sizeof subtitle, "%s, %g s flight time, M %.3g, U %.0f m/s (CR-326 Figs. 1-6)",
                result.value("vehicle", "vehicle").c_str(), result.value("flight_time_s", 0.0),
                flow.value("mach", 0.0), flow.value("velocity_mps", 0.0));
  figure.subtitle = subtitle;
  figure.x = {"time after the nose meets the gust", "s"};
  figure.y = {force_title(*pick), units.value(pick->key, std::string())};

  const std::vector<double> time = numbers(member(result, "time_s"));
  const json& series = member(result, "series");
  std::size_t index = 0;
  for (const std::string& code : representation_order(series)) {
    const json& forces = series.at(code);
    if (forces.contains("delta")) {
      // II for an impulse is a delta at tau = 0: it has a weight, not a history to draw.
      json storage;
      if (const json* weight = force_values(forces.at("delta"), *pick, storage); weight && weight->is_number()) {
        figure.notes.push_back(code + ": a delta at t = 0 of weight " + engineering(weight->get<double>()) + " (" +
                               units.value("delta", std::string("N*s per (m/s)*s")) + ")");
      }
      continue;
    }
    json storage;
    const json* values = force_values(forces, *pick, storage);
    if (values == nullptr) continue;
    Series s;
    s.label = code;
    s.x = time;
    s.y = numbers(*values);
    s.y.resize(s.x.size(), std::nan(""));
    s.color = representation_color(code, index++);
    s.dashed = representation_dashed(code);
    figure.series.push_back(std::move(s));
  }
  const json& events = member(result, "events");
  if (events.contains("total_immersion_s") && events.at("total_immersion_s").is_number()) {
    figure.reference_lines.push_back({ReferenceLine::Orientation::Vertical,
                                      events.at("total_immersion_s").get<double>(), "total immersion"});
  }
  if (result.value("input", "step") == "step") {
    json storage;
    if (const json* steady = force_values(member(result, "steady_state"), *pick, storage);
        steady && steady->is_number()) {
      figure.reference_lines.push_back(
          {ReferenceLine::Orientation::Horizontal, steady->get<double>(), "steady state"});
    }
  }
  figure.y.include_zero = true;
  return figure;
}

}  // namespace aeroresp::api::plots
