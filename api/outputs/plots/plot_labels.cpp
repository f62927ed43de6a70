#include "api/outputs/plots/plot_labels.hpp"

#include "api/outputs/deferred_result.hpp"

#include <utility>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace aeroresp::api::plots {
namespace {

// The mode number of "eta12" / "xi3", 0 when the name has another form.
int mode_number(std::string_view coordinate, std::string_view prefix) {
  if (coordinate.substr(0, prefix.size()) != prefix || coordinate.size() == prefix.size()) return 0;
  int n = 0;
  for (const char c : coordinate.substr(prefix.size())) {
    if (c < '0' || c > '9') return 0;
    n = 10 * n + (c - '0');
  }
  return n;
}

}  // namespace

std::string ordinal(int n) {
  const int tens = n % 100, ones = n % 10;
  const char* suffix = "th";
  if (tens < 11 || tens > 13) {
    if (ones == 1) suffix = "st";
    if (ones == 2) suffix = "nd";
    if (ones == 3) suffix = "rd";
  }
  return std::to_string(n) + suffix;
}

std::string coordinate_title(std::string_view coordinate) {
  if (coordinate == "y0") return "translation y0";
  if (coordinate == "phi") return "rotation \u03c6";
  if (coordinate == "beta_c") return "control deflection \u03b2_C";
  if (coordinate == "beta_e") return "engine deflection \u03b2_E";
  if (const int m = mode_number(coordinate, "eta")) {
    return ordinal(m) + " bending \u03b7" + std::to_string(m);
  }
  if (const int m = mode_number(coordinate, "xi")) {
    return ordinal(m) + " sloshing \u03be" + std::to_string(m);
  }
  for (const auto& [prefix, title] : {std::pair<std::string_view, std::string_view>{"lateral_displacement@", "lateral displacement at "},
                                      {"lateral_acceleration@", "lateral acceleration at "},
                                      {"bending_moment@", "bending moment at "}}) {
    if (coordinate.starts_with(prefix)) return std::string(title) + std::string(coordinate.substr(prefix.size()));
  }
  if (coordinate == "q_alpha") return "q\u00b7\u03b1";
  return std::string(coordinate);
}

std::string coordinate_unit(const nlohmann::json& units, std::string_view coordinate) {
  if (!units.is_object()) return "";
  std::string key;
  if (coordinate == "y0") {
    key = "y0";
  } else if (coordinate == "phi" || coordinate == "beta_c" || coordinate == "beta_e") {
    key = "angles";
  } else if (mode_number(coordinate, "eta") > 0) {
    key = "eta";
  } else if (mode_number(coordinate, "xi") > 0) {
    key = "xi";
  } else {
    key = std::string(coordinate);  // a load indicator's unit is given by its name
  }
  const auto it = units.find(key);
  return it != units.end() && it->is_string() ? it->get<std::string>() : "";
}

std::string representation_color(std::string_view code, std::size_t fallback_index) {
  if (code == "PWLG") return "#0072b2";
  if (code == "PP") return "#009e73";
  if (code == "II") return "#d55e00";
  return palette()[(fallback_index + 3) % palette().size()];
}

Marker representation_marker(std::string_view code) {
  if (code == "PWLG") return Marker::Circle;
  if (code == "PP") return Marker::Square;
  if (code == "II") return Marker::Triangle;
  return Marker::Diamond;
}

bool representation_dashed(std::string_view code) { return code == "PP"; }

std::vector<std::string> representation_order(const nlohmann::json& per_representation) {
  std::vector<std::string> order;
  if (!per_representation.is_object()) return order;
  for (const char* code : {"PWLG", "PP", "II"}) {
    if (per_representation.contains(code)) order.emplace_back(code);
  }
  for (const auto& [code, value] : per_representation.items()) {
    if (std::find(order.begin(), order.end(), code) == order.end()) order.push_back(code);
  }
  return order;
}

std::vector<std::string> representation_coordinates(const nlohmann::json& per_representation) {
  std::vector<std::string> names;
  for (const std::string& code : representation_order(per_representation)) {
    for (const auto& [name, v] : per_representation.at(code).items()) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  return names;
}

const nlohmann::json& member(const nlohmann::json& object, std::string_view key) {
  static const nlohmann::json kEmpty = nlohmann::json::object();
  if (!object.is_object()) return kEmpty;
  const auto it = object.find(key);
  return it != object.end() ? *it : kEmpty;
}

double number_or_nan(const nlohmann::json& object, std::string_view key) {
  const nlohmann::json& x = member(object, key);
  return x.is_number() ? x.get<double>() : std::nan("");
}

std::vector<double> numbers(const nlohmann::json& array) {
  std::vector<double> out;
  if (!array.is_array()) return out;
  // A long array left out of a large result is read again from its text.
  if (const DeferredArray* deferred = presented_deferred(array)) return presented_result()->doubles(*deferred);
  out.reserve(array.size());
  for (const auto& v : array) {
    out.push_back(v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

std::string flight_time_tag(double flight_time_s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", flight_time_s);
  return std::string(buffer) + "s";
}

int significant_decimals(std::initializer_list<double> sizes, int at_least) {
  double smallest = 0.0;
  for (const double s : sizes) {
    const double a = std::abs(s);
    if (std::isfinite(a) && a > 0.0 && (smallest == 0.0 || a < smallest)) smallest = a;
  }
  if (smallest == 0.0) return at_least;
  const int decimals = 1 - static_cast<int>(std::floor(std::log10(smallest)));
  return std::clamp(decimals, at_least, 12);
}

std::string signed_percent_change(double ratio, int decimals) {
  const double change = 100.0 * (ratio - 1.0);
  char text[48];
  std::snprintf(text, sizeof text, "%+.*f", decimals, change);
  // A change that rounds to zero has no sign ("-0.0" would read as a small loss).
  const std::string s = text;
  if (s.find_first_of("123456789") == std::string::npos) return s.substr(1);
  return s;
}

}  // namespace aeroresp::api::plots
