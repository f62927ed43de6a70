// Figures and summaries read right: a long subtitle (a band's window and the not-converged note)
// is never cut at the figure's edges; the mode labels of a PSD figure do not print over each
// other; ratio summaries and notes carry the digits their interval needs (never "-0.0 %" or
// "CI 1.0000-1.0000"); the V-g and V-f diagrams of a catalog surface mark its measured flutter
// point (MIT/WADC report App. II Table 4).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/jobs/job_runner.hpp"
#include "api/outputs/plots/plot_catalog.hpp"
#include "api/resources.hpp"
#include "tests/api/outputs/plots/xml_testing.hpp"

namespace aeroresp::api::plots {
namespace {

using nlohmann::json;
using aeroresp::testing::parse_xml;
using aeroresp::testing::XmlElement;

json example_job(const std::string& name) {
  const auto text = api::resource("api/examples/" + name + ".json");
  if (!text) throw std::runtime_error("no embedded example " + name);
  return json::parse(*text);
}

std::unique_ptr<XmlElement> figure_of(const json& job, const json& result, const std::string& name) {
  const std::optional<std::string> svg = render_plot(job, result, name);
  if (!svg) throw std::runtime_error("no figure " + name);
  return parse_xml(*svg);
}

std::size_t glyphs(const std::string& text) {
  std::size_t n = 0;
  for (const unsigned char c : text) n += (c & 0xC0) != 0x80;
  return n;
}

// A text element's horizontal extent in px, for a sans-serif face of average glyph width
// 0.62 em (a conservative width for DejaVu Sans and Helvetica at these sizes).
struct TextBox {
  double x0, x1, y;
  std::string text;
};
TextBox box_of(const XmlElement& t) {
  const double x = std::atof(t.attribute("x").c_str()), y = std::atof(t.attribute("y").c_str());
  const double size = std::atof(t.attribute("font-size").c_str());
  const std::string text = t.all_text();
  const double w = 0.62 * size * static_cast<double>(glyphs(text));
  const std::string anchor = t.attribute("text-anchor");
  const double x0 = anchor == "middle" ? x - w / 2 : anchor == "end" ? x - w : x;
  return {x0, x0 + w, y, text};
}

TEST(PlotReadability, ALongSubtitleWithTheNotConvergedNoteIsWrappedNotCut) {
  json job = {{"kind", "wind_response"}, {"vehicle", "saturn-c5-like"}, {"flight_times_s", {70}},
              {"aero", {"PWLG"}}, {"wind", "profile-1-like"}, {"coordinates", {"eta1"}}};
  json result = api::run_job(job);
  // The band as one that has not settled when its window opens (its flag, and the coordinate's).
  for (json& band : result.at("bands")) {
    band["converged"] = false;
    if (band.contains("convergence") && band.at("convergence").is_object()) {
      for (auto& [c, entry] : band.at("convergence").items()) entry["converged"] = false;
    }
  }
  for (const std::string name : {"wind_70s_eta1", "excursions_70s_eta1"}) {
    SCOPED_TRACE(name);
    const auto svg = figure_of(job, result, name);
    const double width = std::atof(svg->attribute("width").c_str());
    std::string joined;
    for (const XmlElement* line : svg->with_class("subtitle")) {
      const TextBox b = box_of(*line);
      EXPECT_GE(b.x0, 0.0) << b.text;
      EXPECT_LE(b.x1, width) << b.text;
      joined += (joined.empty() ? "" : " ") + b.text;
    }
    EXPECT_NE(joined.find("not converged when the window opens"), std::string::npos) << joined;
    EXPECT_NE(joined.find("window "), std::string::npos) << joined;
  }
}

TEST(PlotReadability, ModeLabelsOnPsdFiguresDoNotOverlap) {
  const json job = example_job("turbulence_response");
  const json result = api::run_job(job);
  std::size_t figures = 0;
  for (const PlotInfo& info : plots_for(job, result)) {
    if (info.kind != "frequency_response") continue;
    SCOPED_TRACE(info.name);
    const auto svg = figure_of(job, result, info.name);
    std::vector<TextBox> labels;
    for (const XmlElement* g : svg->with_class("reference-line")) {
      for (const XmlElement* t : g->named("text")) labels.push_back(box_of(*t));
    }
    if (labels.size() < 2) continue;
    ++figures;
    const double width = std::atof(svg->attribute("width").c_str());
    for (std::size_t i = 0; i < labels.size(); ++i) {
      EXPECT_GE(labels[i].x0, 0.0) << labels[i].text;
      EXPECT_LE(labels[i].x1, width) << labels[i].text;
      for (std::size_t j = i + 1; j < labels.size(); ++j) {
        const bool same_row = std::abs(labels[i].y - labels[j].y) < 11.0;
        const bool overlap = labels[i].x0 < labels[j].x1 && labels[j].x0 < labels[i].x1;
        EXPECT_FALSE(same_row && overlap) << "'" << labels[i].text << "' and '" << labels[j].text << "' overlap";
      }
    }
  }
  EXPECT_GT(figures, 0u) << "no PSD figure with mode labels";
}

// The numbers of a summary line "...: +0.0031 % (95 % CI +0.0026 … +0.0036 %)".
struct PrintedChange {
  std::string mean, lower, upper;
};
std::optional<PrintedChange> printed_change(const std::string& text) {
  static const std::regex pattern(R"(: ([+-]?[0-9.]+) % \([0-9.]+ % CI ([+-]?[0-9.]+) \S+ ([+-]?[0-9.]+) %\))");
  std::smatch m;
  if (!std::regex_search(text, m, pattern)) return std::nullopt;
  return PrintedChange{m[1], m[2], m[3]};
}

std::size_t significant_digits(const std::string& number) {
  const std::size_t first = number.find_first_of("123456789");
  if (first == std::string::npos) return 0;
  std::size_t n = 0;
  for (std::size_t i = first; i < number.size(); ++i) n += std::isdigit(static_cast<unsigned char>(number[i])) != 0;
  return n;
}

TEST(PlotReadability, EnsembleRatiosCarryTheDigitsTheirIntervalNeeds) {
  // PP against PWLG: PP often lies on PWLG, so some ratios differ from 1 by far less than 0.1 %.
  const json job = {{"kind", "wind_ensemble"}, {"vehicle", "saturn-c5-like"}, {"flight_times_s", {50, 70, 90}},
                    {"aero", {"PP", "PWLG"}}, {"reference", "PWLG"},
                    {"coordinates", {"eta1", "eta2", "xi1", "xi2", "beta_c", "phi"}},
                    {"winds", {{"generator", {{"model", "profile-1-like"}, {"count", 12}, {"seed", 1}}}}}};
  const json result = api::run_job(job);
  std::size_t small = 0;
  for (const json& line : result.at("summary")) {
    if (!line.at("mean_change_percent").is_number()) continue;
    const std::string text = line.at("text");
    const auto printed = printed_change(text);
    ASSERT_TRUE(printed) << text;
    const double mean = line.at("mean_change_percent"), lo = line.at("ci_percent")[0], hi = line.at("ci_percent")[1];
    if (std::abs(mean) < 0.05) ++small;
    // A change that is not zero shows two significant digits, and an interval that has a width
    // shows two distinct bounds.
    if (mean != 0.0) {
      EXPECT_GE(significant_digits(printed->mean), 2u) << text;
    }
    if (hi > lo) {
      EXPECT_NE(printed->lower, printed->upper) << text;
    }
    if (significant_digits(printed->mean) == 0) {
      EXPECT_EQ(mean, 0.0) << "a zero printed for a change: " << text;
    }
    // And the printed numbers are the result's, to their digits.
    EXPECT_NEAR(std::atof(printed->mean.c_str()), mean, 0.051 * std::max(std::abs(mean), 1e-300) + 1e-12) << text;
  }
  EXPECT_GT(small, 0u) << "the job must have ratios within 0.05 % of 1 to test";

  // The ratio figures' notes: "PP observed max: mean 1.0000123, CI 1.0000098-1.0000149". Each
  // interval that has a width prints as two bounds.
  static const std::regex note_pattern(R"(^(\S+) (average|observed max|expected max): mean ([0-9.]+), CI ([0-9.]+)-([0-9.]+)$)");
  static const std::map<std::string, std::string> field = {
      {"average", "average_ratio"}, {"observed max", "observed_max_ratio"}, {"expected max", "expected_max_ratio"}};
  std::size_t notes = 0, wide = 0;
  for (const json& band : result.at("bands")) {
    char tag[32];
    std::snprintf(tag, sizeof tag, "%gs", band.at("flight_time_s").get<double>());
    for (const auto& [c, per_rep] : band.at("coordinates").items()) {
      const auto svg = figure_of(job, result, "ratios_" + std::string(tag) + "_" + c);
      for (const XmlElement* t : svg->named("text")) {
        std::smatch m;
        const std::string text = t->all_text();
        if (!std::regex_search(text, m, note_pattern)) continue;
        ++notes;
        const json& ci = per_rep.at(m[1].str()).at("ratios").at(field.at(m[2].str())).at("ci");
        if (ci[1].get<double>() > ci[0].get<double>()) {
          ++wide;
          EXPECT_NE(m[4].str(), m[5].str()) << c << " " << tag << ": " << text;
        }
      }
    }
  }
  EXPECT_GT(notes, 0u);
  EXPECT_GT(wide, 0u);
}

TEST(PlotReadability, VgAndVfOfACatalogSurfaceMarkItsMeasuredFlutterPoint) {  // MIT/WADC App. II Table 4
  const json job = example_job("flutter_surface");  // sws-3d-87: fluttered at M 1.935, 502.92 m/s, 122.2 Hz
  const json result = api::run_job(job);
  ASSERT_TRUE(result.at("measured").at("flutter").is_object());
  for (const std::string name : {"v_g", "v_f"}) {
    SCOPED_TRACE(name);
    const auto svg = figure_of(job, result, name);
    bool marked = false;
    for (const XmlElement* g : svg->with_class("series")) {
      if (g->attribute("data-label").find("measured flutter") == std::string::npos) continue;
      marked = true;
      EXPECT_NE(g->attribute("data-label").find("M 1.935"), std::string::npos);
    }
    EXPECT_TRUE(marked);
  }
  // A surface that did not flutter in its runs says so in a note.
  const json quiet = {{"kind", "flutter"}, {"model", {{"catalog", "sws-1-105"}}}, {"aerodynamics", "supersonic"},
                      {"method", "pk"}, {"mach", {1.98}}, {"density_kgpm3", 0.5},
                      {"speed", {{"from", 200}, {"to", 900}, {"count", 15}}}};
  const json quiet_result = api::run_job(quiet);
  const auto svg = figure_of(quiet, quiet_result, "v_g");
  EXPECT_NE(svg->all_text().find("no flutter at M 1.98, 505.1 m/s"), std::string::npos);
}

}  // namespace
}  // namespace aeroresp::api::plots
