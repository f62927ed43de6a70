#include "api/jobs/wind_ensemble/wind_ensemble_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>

#include "api/outputs/plots/plot_labels.hpp"
#include "core/statistics/ensemble_statistics.hpp"

namespace aeroresp::api::plots {
namespace {

using nlohmann::json;

constexpr std::string_view kRatiosPrefix = "ratios_";
constexpr std::string_view kExceedancePrefix = "exceedance_";
const char* const kRatioNames[] = {"average_ratio", "observed_max_ratio", "expected_max_ratio"};
const char* const kRatioLegendWords[] = {"average", "observed max", "expected max"};

std::vector<double> sorted_finite(const json& array) {
  std::vector<double> v;
  for (double x : numbers(array)) {
    if (std::isfinite(x)) v.push_back(x);
  }
  std::sort(v.begin(), v.end());
  return v;
}

std::string band_words(double t) {
  char text[48];
  std::snprintf(text, sizeof text, "%g s F.T. band", t);
  return text;
}

// (A band of bands left in a large stored result is read into `storage`.)
const json* find_ensemble_band(const json& result, std::string_view rest, std::string& coordinate, json& storage) {
  for (const json& band : elements_of(member(result, "bands"))) {
    const std::string tag = flight_time_tag(band.value("flight_time_s", std::nan(""))) + "_";
    if (rest.substr(0, tag.size()) != tag) continue;
    coordinate = std::string(rest.substr(tag.size()));
    if (member(band, "coordinates").contains(coordinate)) return &kept_element(member(result, "bands"), band, storage);
  }
  return nullptr;
}

std::string subtitle(const json& result) {
  const json& profiles = member(result, "profiles");
  char text[160];
  std::snprintf(text, sizeof text, "%s, %d profiles (%s), reference %s", result.value("vehicle", "vehicle").c_str(),
                profiles.value("count", 0), profiles.value("source", std::string("?")).c_str(),
                result.value("reference", std::string("?")).c_str());
  return text;
}

Figure ratio_figure(const json& result, const json& band, const std::string& coordinate) {
  Figure f;
  const double t = band.value("flight_time_s", std::nan(""));
  f.title = "Ratio distributions, " + coordinate_title(coordinate) + ", " + band_words(t);
  f.subtitle = subtitle(result) + " (CR-326 Tables III-IV over an ensemble)";
  f.x = Axis("ratio to " + result.value("reference", std::string("reference")), "");
  f.y = Axis("cumulative probability m/(n+1)", "");
  f.y.min = 0.0;
  f.y.max = 1.0;
  const json& per_rep = member(member(band, "coordinates"), coordinate);
  std::size_t index = 0;
  for (const std::string& code : representation_order(per_rep)) {
    const json& entry = per_rep.at(code);
    if (!entry.contains("ratios")) continue;
    for (int k = 0; k < 3; ++k) {
      const std::vector<double> v = sorted_finite(member(entry, kRatioNames[k]));
      if (v.empty()) continue;
      Series s;
      s.label = code + " " + kRatioLegendWords[k] + " (n = " + std::to_string(v.size()) + ")";
      s.style = SeriesStyle::LineAndMarkers;
      s.marker = static_cast<Marker>(k);
      s.color = representation_color(code, index);
      s.dashed = k == 0;
      for (std::size_t m = 1; m <= v.size(); ++m) {
        s.x.push_back(v[m - 1]);
        s.y.push_back(static_cast<double>(m) / static_cast<double>(v.size() + 1));
      }
      const json& d = member(member(entry, "ratios"), kRatioNames[k]);
      const std::vector<double> ci = numbers(member(d, "ci"));
      if (ci.size() == 2) {
        // Digits enough for the interval's width and the mean's distance from 1 (two significant).
        const double mean = number_or_nan(d, "mean");
        const int decimals = significant_decimals({mean - 1.0, ci[1] - ci[0]}, 4);
        char note[200];
        std::snprintf(note, sizeof note, "%s %s: mean %.*f, CI %.*f-%.*f", code.c_str(), kRatioLegendWords[k],
                      decimals, mean, decimals, ci[0], decimals, ci[1]);
        f.notes.push_back(note);
      }
      f.series.push_back(std::move(s));
    }
    ++index;
  }
  f.reference_lines.push_back({ReferenceLine::Orientation::Vertical, 1.0, "1"});
  return f;
}

Figure exceedance_figure(const json& result, const json& band, const std::string& coordinate) {
  Figure f;
  const double t = band.value("flight_time_s", std::nan(""));
  f.title = "Exceedance of the observed maximum, " + coordinate_title(coordinate) + ", " + band_words(t);
  const double confidence = member(result, "settings").value("confidence", 0.95);
  char conf[32];
  std::snprintf(conf, sizeof conf, "%g", 100.0 * confidence);
  f.subtitle = subtitle(result) + "; dashed: " + conf + " % distribution-free band of the reference";
  f.x = Axis("observed maximum of " + coordinate_title(coordinate), coordinate_unit(member(result, "units"), coordinate));
  f.y = Axis("probability of exceedance 1 - m/(n+1)", "", Scale::Log10);
  const json& per_rep = member(member(band, "coordinates"), coordinate);
  const std::string reference = result.value("reference", std::string());
  std::size_t index = 0;
  for (const std::string& code : representation_order(per_rep)) {
    const std::vector<double> v = sorted_finite(member(per_rep.at(code), "observed_max"));
    if (v.empty()) continue;
    const std::string color = representation_color(code, index++);
    Series s;
    s.label = code + " (n = " + std::to_string(v.size()) + ")";
    s.style = SeriesStyle::LineAndMarkers;
    s.marker = Marker::Circle;
    s.color = color;
    for (std::size_t m = 1; m <= v.size(); ++m) {
      s.x.push_back(v[m - 1]);
      s.y.push_back(1.0 - static_cast<double>(m) / static_cast<double>(v.size() + 1));
    }
    f.series.push_back(std::move(s));
    if (code != reference || v.size() < 2) continue;
    Series lower, upper;
    lower.label = code + " lower bound";
    upper.label = code + " upper bound";
    lower.dashed = upper.dashed = true;
    lower.color = upper.color = color;
    const double n = static_cast<double>(v.size());
    for (std::size_t m = 1; m <= v.size(); ++m) {
      const double p = static_cast<double>(m) / (n + 1.0);
      const auto q = statistics::quantile_interval(v, p, confidence);
      lower.x.push_back(q.lower ? *q.lower : std::nan(""));
      lower.y.push_back(1.0 - p);
      upper.x.push_back(q.upper ? *q.upper : std::nan(""));
      upper.y.push_back(1.0 - p);
    }
    f.series.push_back(std::move(lower));
    f.series.push_back(std::move(upper));
  }
  return f;
}

constexpr std::string_view kEnvelopePrefix = "load_envelope_";

// The bending-moment rows of a representation's load envelope (a station without '@' and with
// a position), sorted by position.
// (Of rows left in a large stored result, only these are read into memory, one at a time.)
std::vector<json> moment_envelope_rows(const json& result, const std::string& code) {
  std::vector<json> rows;
  for (const json& row : elements_of(member(member(result, "load_envelope"), "rows"))) {
    const std::string station = row.value("station", std::string());
    if (row.value("representation", std::string()) != code || station.find('@') != std::string::npos) continue;
    if (!row.contains("x_m") || !row.at("x_m").is_number()) continue;
    rows.push_back(row);
  }
  std::stable_sort(rows.begin(), rows.end(),
                   [](const json& a, const json& b) { return a.at("x_m").get<double>() < b.at("x_m").get<double>(); });
  return rows;
}

// The design-load envelope: |M| at each named station against its distance from the nose, one
// line per percentile.
Figure load_envelope_figure(const json& result, const std::string& code) {
  Figure f;
  const json& traj = member(result, "trajectory");
  const json& flight = member(traj, "flight_time_s");
  char words[160];
  std::snprintf(words, sizeof words, "%g-%g s", number_or_nan(flight, "from"), number_or_nan(flight, "to"));
  f.title = "Design-load envelope |M|, " + code + ", flight " + words;
  const double confidence = member(result, "settings").value("confidence", 0.95);
  char conf[48];
  std::snprintf(conf, sizeof conf, "%g", 100.0 * confidence);
  f.subtitle = subtitle(result) + "; largest |M| of each flight, percentiles over the profiles";
  f.x = Axis("station x from the nose", "m");
  f.y = Axis("|bending moment|", "N m");
  f.y.min = 0.0;
  std::map<double, Series> lines;  // percentile -> its line
  std::set<double> unbounded;      // percentiles lacking an upper bound somewhere
  for (const json& envelope_row : moment_envelope_rows(result, code)) {
    const json* row = &envelope_row;
    const double pc = row->value("percentile", std::nan(""));
    Series& s = lines[pc];
    if (s.label.empty()) {
      char label[64];
      std::snprintf(label, sizeof label, "%g %%", pc);
      s.label = label;
      s.style = SeriesStyle::LineAndMarkers;
    }
    s.x.push_back(row->at("x_m").get<double>());
    s.y.push_back(number_or_nan(*row, "value"));
    if (!(row->contains("ci_high") && row->at("ci_high").is_number()) && unbounded.insert(pc).second) {
      f.notes.push_back(s.label + ": no upper " + conf + " % bound from this many profiles");
    }
  }
  for (auto& entry : lines) f.series.push_back(std::move(entry.second));
  f.notes.push_back("bounds of each percentile at " + std::string(conf) + " % confidence: load_envelope.rows ci_low, ci_high");
  return f;
}

}  // namespace

std::vector<PlotInfo> wind_ensemble_plots(const json& result) {
  std::vector<PlotInfo> list;
  for (const std::string& code : result.value("representations", std::vector<std::string>())) {
    if (moment_envelope_rows(result, code).empty()) continue;
    list.push_back({std::string(kEnvelopePrefix) + code, "Design-load envelope |M| along the vehicle, " + code, "envelope"});
  }
  for (const char* prefix : {kRatiosPrefix.data(), kExceedancePrefix.data()}) {
    const bool ratios = std::string_view(prefix) == kRatiosPrefix;
    for (const json& band : elements_of(member(result, "bands"))) {
      const double t = band.value("flight_time_s", std::nan(""));
      const std::string tag = flight_time_tag(t);
      for (const auto& [c, per_rep] : member(band, "coordinates").items()) {
        list.push_back({std::string(prefix) + tag + "_" + c,
                        (ratios ? "Ratio distributions, " : "Exceedance of the observed maximum, ") +
                            coordinate_title(c) + ", " + band_words(t),
                        ratios ? "distribution" : "probability"});
      }
    }
  }
  return list;
}

std::optional<Figure> wind_ensemble_figure(const json& result, std::string_view name) {
  if (name.substr(0, kEnvelopePrefix.size()) == kEnvelopePrefix) {
    const std::string code(name.substr(kEnvelopePrefix.size()));
    if (moment_envelope_rows(result, code).empty()) return std::nullopt;
    return load_envelope_figure(result, code);
  }
  for (std::string_view prefix : {kRatiosPrefix, kExceedancePrefix}) {
    if (name.substr(0, prefix.size()) != prefix) continue;
    std::string coordinate;
    json band_storage;
    const json* band = find_ensemble_band(result, name.substr(prefix.size()), coordinate, band_storage);
    if (band == nullptr) return std::nullopt;
    return prefix == kRatiosPrefix ? ratio_figure(result, *band, coordinate)
                                   : exceedance_figure(result, *band, coordinate);
  }
  return std::nullopt;
}

}  // namespace aeroresp::api::plots
