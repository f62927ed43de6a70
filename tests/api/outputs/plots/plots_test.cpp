// The SVG figures: the chart primitives (ticks, escaping, thinning, layout tags), and every
// figure of every example result parsed as XML and checked for the series it must show and for
// values taken from the result (fitted lines at CR-326 §IV's reduced variates, averages against
// flight time, the growth functions' histories).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/jobs/job_runner.hpp"
#include "api/jobs/extremes/extremes_plots.hpp"
#include "api/jobs/growth_functions/growth_functions_plots.hpp"
#include "api/outputs/plots/plot_catalog.hpp"
#include "api/outputs/plots/plot_labels.hpp"
#include "api/outputs/plots/svg_plot.hpp"
#include "api/jobs/wind_response/wind_response_plots.hpp"
#include "api/resources.hpp"
#include "tests/api/outputs/plots/xml_testing.hpp"

namespace aeroresp::api::plots {
namespace {

using nlohmann::json;
using aeroresp::testing::parse_xml;
using aeroresp::testing::XmlElement;

// Each example job, run once per test process. The wind-response example runs on fewer bands
// and coordinates to stay quick, chosen so that some records have too few swings for statistics
// (phi at 60 and 90 s, xi1 at 90 s): the figures must cope with those.
struct Example {
  json job, result;
};
const Example& example(const std::string& name) {
  static std::map<std::string, Example> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    const auto text = api::resource("api/examples/" + name + ".json");
    if (!text) throw std::runtime_error("no embedded example " + name);
    Example e{json::parse(*text), json()};
    if (name == "wind_response") {
      e.job.merge_patch({{"flight_times_s", {60, 70, 80, 90}}, {"coordinates", {"eta1", "xi1", "phi"}}});
    }
    e.result = api::run_job(e.job);
    it = cache.emplace(name, std::move(e)).first;
  }
  return it->second;
}

std::vector<std::string> series_labels(const XmlElement& svg) {
  std::vector<std::string> labels;
  for (const XmlElement* g : svg.with_class("series")) labels.push_back(g->attribute("data-label"));
  return labels;
}

std::vector<std::string> legend_labels(const XmlElement& svg) {
  std::vector<std::string> labels;
  for (const XmlElement* g : svg.with_class("legend-entry")) labels.push_back(g->all_text());
  return labels;
}

// Renders every listed plot of a result, checks each is well-formed SVG of 800x500 with a title
// and at least one series, and returns them by name.
std::map<std::string, std::unique_ptr<XmlElement>> render_all(const json& job, const json& result) {
  std::map<std::string, std::unique_ptr<XmlElement>> out;
  const std::vector<PlotInfo> list = plots_for(job, result);
  EXPECT_FALSE(list.empty());
  for (const PlotInfo& info : list) {
    SCOPED_TRACE(info.name);
    EXPECT_EQ(info.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-"),
              std::string::npos);
    const std::optional<std::string> svg = render_plot(job, result, info.name);
    if (!svg) {
      ADD_FAILURE() << "listed plot does not render";
      continue;
    }
    std::unique_ptr<XmlElement> root;
    try {
      root = parse_xml(*svg);
    } catch (const std::runtime_error& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    EXPECT_EQ(root->name, "svg");
    EXPECT_EQ(root->attribute("xmlns"), "http://www.w3.org/2000/svg");
    EXPECT_EQ(root->attribute("width"), "800.0");
    EXPECT_EQ(root->attribute("height"), "500.0");
    const auto titles = root->with_class("title");
    EXPECT_EQ(titles.size(), 1u);
    if (!titles.empty()) {
      EXPECT_EQ(titles.front()->all_text(), info.title);
    }
    EXPECT_GE(root->with_class("series").size(), 1u);
    EXPECT_EQ(root->with_class("axis-label").size() >= 2, true);
    out.emplace(info.name, std::move(root));
  }
  EXPECT_FALSE(render_plot(job, result, "no_such_plot").has_value());
  return out;
}

std::string axis_label(const XmlElement& svg, const std::string& group) {
  for (const XmlElement* g : svg.with_class(group)) {
    for (const XmlElement* label : g->with_class("axis-label")) return label->all_text();
  }
  return "";
}

TEST(SvgPlot, LinearTicksAreOneTwoOrFiveTimesAPowerOfTenAndEncloseTheRange) {
  const LinearTicks a = nice_linear_ticks(0.0013, 0.0178, 6);
  EXPECT_DOUBLE_EQ(a.step, 0.005);
  EXPECT_DOUBLE_EQ(a.lo, 0.0);
  EXPECT_DOUBLE_EQ(a.hi, 0.02);
  EXPECT_EQ(a.values.size(), 5u);
  const LinearTicks b = nice_linear_ticks(-37.0, 112.0, 6);
  EXPECT_DOUBLE_EQ(b.step, 50.0);
  EXPECT_DOUBLE_EQ(b.lo, -50.0);
  EXPECT_DOUBLE_EQ(b.hi, 150.0);
  const LinearTicks c = nice_linear_ticks(3.0, 3.0, 6);  // a flat series still gets a range
  EXPECT_LT(c.lo, 3.0);
  EXPECT_GT(c.hi, 3.0);
  for (const LinearTicks& t : {a, b, c}) {
    const double mantissa = t.step / std::pow(10.0, std::floor(std::log10(t.step) + 1e-12));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9)
        << t.step;
  }
  EXPECT_THROW(nice_linear_ticks(0.0, INFINITY), std::invalid_argument);
}

TEST(SvgPlot, LogTicksAreDecadesWithMinorMultiples) {
  const LogTicks t = log_decade_ticks(35.0, 4200.0);
  EXPECT_EQ(t.major, (std::vector<double>{10.0, 100.0, 1000.0, 10000.0}));
  EXPECT_DOUBLE_EQ(t.lo, 10.0);
  EXPECT_DOUBLE_EQ(t.hi, 10000.0);
  EXPECT_EQ(t.minor.size(), 3u * 8u);
  EXPECT_THROW(log_decade_ticks(0.0, 10.0), std::invalid_argument);
}

TEST(SvgPlot, TickLabelsUseTheDecimalsOfTheStep) {
  EXPECT_EQ(format_tick(0.015, 0.005), "0.015");
  EXPECT_EQ(format_tick(150.0, 50.0), "150");
  EXPECT_EQ(format_tick(-1e-17, 0.2), "0.0");
  EXPECT_EQ(format_tick(2.5, 0.5), "2.5");
}

TEST(SvgPlot, TextIsEscapedAndControlCharactersDropped) {
  EXPECT_EQ(xml_escape("a<b & \"c\" > 'd'"), "a&lt;b &amp; &quot;c&quot; &gt; &apos;d&apos;");
  EXPECT_EQ(xml_escape(std::string("x\x01y\tz", 5)), "xy\tz");
}

TEST(SvgPlot, FigureIsWellFormedWithTaggedSeriesLegendAndEscapedText) {
  Figure f;
  f.title = "Response <eta1> & \"friends\"";
  f.subtitle = "R&D";
  f.x = {"time", "s"};
  f.y = {"deflection", "m per (m/s)*s"};
  f.series.push_back({"PWLG", {0, 1, 2, 3}, {0, 1, 0, -1}});
  f.series.push_back({"II <delta>", {0, 1, 2, 3}, {0, 0.5, NAN, -0.5}, SeriesStyle::LineAndMarkers});
  f.series.push_back({"", {1.5}, {0.25}, SeriesStyle::Markers});  // no legend entry
  f.reference_lines.push_back({ReferenceLine::Orientation::Vertical, 1.5, "entry & exit"});
  f.notes = {"a note with <markup>"};
  const auto svg = parse_xml(render_svg(f));
  EXPECT_EQ(svg->with_class("title").front()->all_text(), f.title);
  EXPECT_EQ(series_labels(*svg), (std::vector<std::string>{"PWLG", "II <delta>", ""}));
  EXPECT_EQ(legend_labels(*svg), (std::vector<std::string>{"PWLG", "II <delta>"}));
  EXPECT_EQ(axis_label(*svg, "x-axis"), "time [s]");
  EXPECT_EQ(axis_label(*svg, "y-axis"), "deflection [m per (m/s)*s]");
  // The NaN breaks the second series into two pieces of two points and one of ... none.
  const auto second = svg->with_class("series")[1];
  EXPECT_EQ(second->named("polyline").size(), 1u);  // [0,1] then [3] alone: one line
  EXPECT_EQ(second->named("circle").size(), 3u);    // markers at the three finite points
  EXPECT_EQ(svg->with_class("reference-line").size(), 1u);
  EXPECT_NE(svg->with_class("notes").front()->all_text().find("a note with <markup>"), std::string::npos);

  f.series.push_back({"bad", {0, 1}, {0}});
  EXPECT_THROW(render_svg(f), std::invalid_argument);
}

TEST(SvgPlot, LongHistoriesAreThinnedToPixelColumnsKeepingThePeak) {
  Figure f;
  f.title = "spike";
  f.y.min = 0.0;
  f.y.max = 1.0;
  Series s{"record", {}, {}};
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    s.x.push_back(k * 1e-3);
    s.y.push_back(k == 123457 ? 1.0 : 0.0);  // one sample at the top of the range
  }
  f.series.push_back(std::move(s));
  const std::string text = render_svg(f);
  EXPECT_LT(text.size(), 60000u);
  const auto svg = parse_xml(text);
  const auto frame = svg->with_class("frame");
  ASSERT_EQ(frame.size(), 1u);
  const double top = std::stod(frame.front()->attribute("y"));
  const std::string points = svg->with_class("series").front()->named("polyline").front()->attribute("points");
  double highest = 1e9;
  std::size_t count = 0;
  for (std::size_t at = 0; at < points.size();) {
    const std::size_t comma = points.find(',', at);
    const std::size_t space = points.find(' ', comma);
    highest = std::min(highest, std::stod(points.substr(comma + 1, space - comma - 1)));
    ++count;
    at = space == std::string::npos ? points.size() : space + 1;
  }
  EXPECT_DOUBLE_EQ(highest, top);
  EXPECT_LT(count, 4u * 800u);
}

TEST(SvgPlot, LogAxisDropsNonPositiveValues) {
  Figure f;
  f.title = "log";
  f.x = {"wavelength", "m", Scale::Log10};
  f.series.push_back({"sweep", {-1, 0, 10, 100, 1000}, {1, 2, 3, 4, 5}});
  const auto svg = parse_xml(render_svg(f));
  const std::string points = svg->with_class("series").front()->named("polyline").front()->attribute("points");
  EXPECT_EQ(std::count(points.begin(), points.end(), ','), 3);
}

TEST(Plots, GrowthFunctionsShowTheThreeRepresentationsPerForce) {  // CR-326 Figs. 1-6
  const Example& e = example("growth_functions");
  const auto svgs = render_all(e.job, e.result);
  // N, M and one generalized force per bending mode of the band.
  ASSERT_EQ(svgs.size(), 2u + e.result["steady_state"]["Q"].size());
  for (const auto& [name, svg] : svgs) {
    EXPECT_EQ(series_labels(*svg), (std::vector<std::string>{"PWLG", "PP", "II"})) << name;
    EXPECT_EQ(axis_label(*svg, "x-axis"), "time after the nose meets the gust [s]");
  }
  EXPECT_EQ(axis_label(*svgs.at("normal_force"), "y-axis"), "Normal force N [N/(m/s)]");
  // The figure's data are the result's histories.
  const std::optional<Figure> moment = growth_function_figure(e.result, "modal_force_2");
  ASSERT_TRUE(moment);
  EXPECT_EQ(moment->series[0].y, e.result["series"]["PWLG"]["Q"][1].get<std::vector<double>>());
  EXPECT_EQ(moment->series[0].x, e.result["time_s"].get<std::vector<double>>());
  EXPECT_FALSE(growth_function_figure(e.result, "modal_force_3"));
}

TEST(Plots, ImpulsiveGrowthFunctionsNoteTheImmersionDeltaInsteadOfDrawingIt) {
  const Example& e = example("growth_functions_impulse");
  const auto svgs = render_all(e.job, e.result);
  const XmlElement& n = *svgs.at("normal_force");
  EXPECT_EQ(series_labels(n), (std::vector<std::string>{"PWLG", "PP"}));
  const std::string notes = n.with_class("notes").front()->all_text();
  EXPECT_NE(notes.find("II: a delta at t = 0"), std::string::npos) << notes;
}

TEST(Plots, ImpulseResponsesOverlayTheRepresentationsPerCoordinate) {  // CR-326 Figs. 7-24
  const Example& e = example("impulse_response");
  const auto svgs = render_all(e.job, e.result);
  const json& pwlg = e.result["responses"]["PWLG"];
  ASSERT_EQ(svgs.size(), pwlg.size());  // every coordinate
  for (const auto& [coordinate, values] : pwlg.items()) {
    const XmlElement& svg = *svgs.at("response_" + coordinate);
    EXPECT_EQ(series_labels(svg), (std::vector<std::string>{"PWLG", "PP", "II"})) << coordinate;
  }
  // Responses of order 1e-3 carry the power of ten in the label, not in every tick.
  EXPECT_EQ(axis_label(*svgs.at("response_eta1"), "y-axis"),
            "1st bending \u03b71 [m at the gimbal per (m/s)*s of wind]  (\u00d710-3)");
  EXPECT_NE(svgs.at("response_eta1")->with_class("title").front()->all_text().find("Impulsive response"),
            std::string::npos);
}

TEST(Plots, WindResponsesMarkTheSelectedEnvelopePoints) {  // CR-326 Figs. 25-33
  const Example& e = example("wind_response");
  const auto svgs = render_all(e.job, e.result);
  const json& band = e.result["bands"][1];
  ASSERT_EQ(band["flight_time_s"], 70.0);
  const XmlElement& svg = *svgs.at("wind_70s_eta1");
  std::vector<std::string> expected;
  for (const char* code : {"PWLG", "PP", "II"}) {
    expected.push_back(code);
    expected.push_back(std::string(code) + " selected extremes (" +
                       std::to_string(band["extremes"][code]["eta1"]["points"].size()) + ")");
  }
  EXPECT_EQ(series_labels(svg), expected);
  EXPECT_EQ(axis_label(svg, "x-axis"), "altitude [m]");
  const XmlElement& points = *svg.with_class("series")[1];
  EXPECT_EQ(points.named("circle").size(), band["extremes"]["PWLG"]["eta1"]["points"].size());
  // Per band and coordinate a response plot, and a probability plot where some representation
  // has statistics (a record without swings has an error instead); per coordinate two over time.
  const std::size_t coordinates = e.job["coordinates"].size(), bands = e.result["bands"].size();
  std::size_t with_statistics = 0;
  for (const json& b : e.result["bands"]) {
    for (const auto& c : e.job["coordinates"]) {
      bool any = false;
      for (const auto& [code, per] : b["extremes"].items()) any = any || !per[c.get<std::string>()]["excursions"].empty();
      with_statistics += any;
    }
  }
  EXPECT_LT(with_statistics, bands * coordinates);  // the example has records without a swing
  EXPECT_EQ(svgs.size(), bands * coordinates + with_statistics + 2 * coordinates);
}

TEST(Plots, ProbabilityPlotsPutTheExcursionsAtTheirReducedVariatesAndTheFitAtYn) {  // CR-326 §IV, Fig. 35
  const Example& e = example("extremes");
  const auto svgs = render_all(e.job, e.result);
  const XmlElement& svg = *svgs.at("excursions_eta1");
  EXPECT_EQ(series_labels(svg), (std::vector<std::string>{"PWLG excursions (n = 19)", "PWLG fit x = a + b\u00b7y",
                                                          "II excursions (n = 19)", "II fit x = a + b\u00b7y"}));
  // The cumulative probability along the top, each label once.
  ASSERT_EQ(svg.with_class("top-axis").size(), 1u);
  std::vector<std::string> top;
  for (const XmlElement* t : svg.with_class("top-axis").front()->named("text")) top.push_back(t->all_text());
  EXPECT_EQ(std::set<std::string>(top.begin(), top.end()).size(), top.size());
  EXPECT_NE(std::find(top.begin(), top.end(), "0.95"), top.end());

  const json& stats = e.result["extremes"]["II"]["eta1"];
  const Figure f = excursion_probability_figure("t", "s", "m", {{"II", &stats}});
  ASSERT_EQ(f.series.size(), 2u);
  const std::size_t n = stats["excursions"].size();
  for (std::size_t m = 1; m <= n; ++m) {
    const double phi = static_cast<double>(m) / static_cast<double>(n + 1);
    EXPECT_NEAR(std::exp(-std::exp(-f.series[0].x[m - 1])), phi, 1e-12);  // y = -ln(-ln phi)
    EXPECT_EQ(f.series[0].y[m - 1], stats["excursions"][m - 1].get<double>());
  }
  // The line's end at y_n is the expected maximum excursion the statistics report.
  EXPECT_NEAR(f.series[1].y.back(), stats["expected_max_excursion"].get<double>(), 1e-12);
  // The envelope figure draws the request's sampled II record under its selected points.
  const XmlElement& points = *svgs.at("points_eta1");
  EXPECT_EQ(series_labels(points),
            (std::vector<std::string>{"PWLG selected extremes (20)", "II", "II selected extremes (20)"}));
}

TEST(Plots, AveragesAgainstFlightTimeAreTheBandsLocalAverages) {  // CR-326 Figs. 90-99
  const Example& e = example("wind_response");
  const std::optional<Figure> f = wind_response_figure(e.result, "averages_xi1");
  ASSERT_TRUE(f);
  ASSERT_EQ(f->series.size(), 3u);
  EXPECT_EQ(f->series[0].label, "PWLG");
  // One point per band where the statistics exist.
  std::vector<double> times, averages;
  for (const json& band : e.result["bands"]) {
    const json& s = band["extremes"]["PWLG"]["xi1"];
    if (s["excursions"].empty()) continue;  // no swing in the window: no point drawn
    times.push_back(band["flight_time_s"].get<double>());
    averages.push_back(s["local_average"].get<double>());
  }
  ASSERT_GE(times.size(), 3u);
  EXPECT_EQ(f->series[0].x, times);
  EXPECT_EQ(f->series[0].y, averages);
  const std::optional<Figure> maxima = wind_response_figure(e.result, "maxima_xi1");
  ASSERT_TRUE(maxima);
  EXPECT_EQ(maxima->series.size(), 6u);  // expected (lines) and observed (markers) per representation
  EXPECT_FALSE(wind_response_figure(e.result, "averages_nothing"));
  EXPECT_FALSE(wind_response_figure(e.result, "wind_65s_eta1"));
}

// Results shaped as the gust_sweep and flutter result schemas specify them.
json gust_sweep_result() {
  json rows = json::array();
  for (const double lg : {20.0, 50.0, 100.0, 200.0, 400.0, 800.0, 1600.0}) {
    rows.push_back({{"wavelength_m", lg}, {"lb_over_lg", 110.0 / lg}, {"gust_frequency_hz", 480.0 / lg},
                    {"max_generalized_force", 1e4 / (1.0 + std::pow(std::log(lg / 200.0), 2))},
                    {"max_response", 0.01 / (1.0 + std::pow(std::log(lg / 200.0), 2))},
                    {"at_resonance", lg == 200.0}});
  }
  return {{"kind", "gust_sweep"}, {"rows", rows}, {"resonance_wavelength_m", 200.0}};
}

json flutter_result() {
  json branches = json::array();
  for (int mode = 1; mode <= 3; ++mode) {
    json points = json::array();
    for (int k = 0; k < 12; ++k) {
      const double v = 100.0 + 50.0 * k;
      points.push_back({{"speed", v}, {"damping", 0.001 * (v - 300.0 * mode) / mode}, {"frequency", 10.0 * mode + 0.01 * v}});
    }
    branches.push_back({{"mode", mode}, {"points", points}});
  }
  json flutter = json::array({{{"mach", 1.2}, {"speed", 300.0}, {"frequency", 13.0}, {"reduced_frequency", 0.2}, {"mode", 1}},
                              {{"mach", 1.5}, {"speed", 340.0}, {"frequency", 13.4}, {"reduced_frequency", 0.18}, {"mode", 1}}});
  return {{"kind", "flutter"}, {"branches", branches}, {"flutter", flutter}};
}

TEST(Plots, GustSweepCurvesAgainstWavelengthMarkResonance) {  // Lockheed N-3C-70-2 Figs. 10-11
  const json result = gust_sweep_result();
  const auto svgs = render_all(json::object(), result);
  ASSERT_EQ(svgs.size(), 2u);
  for (const auto& [name, svg] : svgs) {
    EXPECT_EQ(series_labels(*svg).size(), 2u) << name;
    EXPECT_EQ(series_labels(*svg)[1], "at resonance");
    ASSERT_EQ(svg->with_class("reference-line").size(), 1u);
    EXPECT_EQ(svg->with_class("reference-line").front()->attribute("data-label"), "resonance");
    EXPECT_EQ(axis_label(*svg, "x-axis"), "gust wavelength L_g [m]");
  }
}

TEST(Plots, FlutterVgAndVfDiagramsHaveOneBranchPerModeAndTheCrossings) {  // MIT report Figs. 9-13
  const json result = flutter_result();
  const auto svgs = render_all(json::object(), result);
  ASSERT_EQ(svgs.size(), 3u);  // two Mach numbers: the boundary too
  EXPECT_EQ(series_labels(*svgs.at("v_g")),
            (std::vector<std::string>{"mode 1", "mode 2", "mode 3", "g = 0 crossings"}));
  EXPECT_EQ(svgs.at("v_g")->with_class("series")[3]->named("path").size(), 2u);
  EXPECT_EQ(series_labels(*svgs.at("v_f")).size(), 4u);
  EXPECT_EQ(svgs.at("flutter_boundary")->with_class("series").front()->named("circle").size(), 2u);
}

TEST(Plots, GustSweepExamplesDrawTheSweepAndTheCoupledCoordinates) {  // Lockheed Figs. 10-11
  const Example& single = example("gust_sweep");
  const auto svgs = render_all(single.job, single.result);
  ASSERT_EQ(svgs.size(), 2u);
  EXPECT_EQ(axis_label(*svgs.at("sweep_force"), "y-axis").rfind(
                "maximum generalized force [" + single.result["units"]["max_generalized_force"].get<std::string>() + "]", 0),
            0u);
  // The sweep series has one point per row, in wavelength order.
  const XmlElement& force = *svgs.at("sweep_force");
  EXPECT_EQ(force.with_class("series").front()->attribute("data-points"),
            std::to_string(single.result["rows"].size()));

  const Example& coupled = example("gust_sweep_coupled");
  const auto coupled_svgs = render_all(coupled.job, coupled.result);
  const json& first = coupled.result["rows"][0]["coordinates"];
  ASSERT_EQ(coupled_svgs.size(), 2u + first["PP"].size());
  const XmlElement& eta1 = *coupled_svgs.at("coordinate_eta1");
  EXPECT_EQ(series_labels(eta1), (std::vector<std::string>{"PWLG", "PP"}));
  EXPECT_EQ(axis_label(eta1, "y-axis"), "maximum 1st bending \u03b71 [m]  (\u00d710-3)");
}

TEST(Plots, FlutterExamplesDrawOneBranchPerMode) {  // MIT report Figs. 10-13
  for (const char* name : {"flutter", "flutter_surface"}) {
    SCOPED_TRACE(name);
    const Example& e = example(name);
    const auto svgs = render_all(e.job, e.result);
    ASSERT_TRUE(svgs.count("v_g"));
    const std::vector<std::string> labels = series_labels(*svgs.at("v_g"));
    // One series per branch, the measured flutter point of a catalog surface (MIT Table 4), the
    // crossings.
    const bool measured = e.result.contains("measured") && e.result["measured"]["flutter"].is_object();
    ASSERT_EQ(labels.size(), e.result["branches"].size() + 1 + (measured ? 1 : 0));
    if (measured) EXPECT_EQ(labels[labels.size() - 2].rfind("measured flutter", 0), 0u) << labels[labels.size() - 2];
    EXPECT_EQ(labels.back(), "g = 0 crossings");
    EXPECT_EQ(labels.front().rfind("mode 1 (", 0), 0u) << labels.front();
    EXPECT_EQ(axis_label(*svgs.at("v_g"), "x-axis"), "speed [" + e.result["units"]["speed"].get<std::string>() + "]");
    // One diamond per crossing on g = 0.
    EXPECT_EQ(svgs.at("v_g")->with_class("series").back()->named("path").size(), e.result["flutter"].size());
  }
}

TEST(Plots, CoordinatesOfAPerRepresentationObjectAreInFirstSeenOrder) {
  // The representations in PWLG, PP, II order (then the others), each adding the coordinates it
  // names first: the figures and their catalog list them so.
  const json per_rep = {{"II", {{"eta1", 1}, {"phi", 2}, {"y0", 3}}},
                        {"PWLG", {{"phi", 4}, {"beta_c", 5}}},
                        {"XX", {{"xi1", 6}}}};
  EXPECT_EQ(representation_coordinates(per_rep), (std::vector<std::string>{"beta_c", "phi", "eta1", "y0", "xi1"}));
  EXPECT_TRUE(representation_coordinates(json::object()).empty());
  EXPECT_TRUE(representation_coordinates(json()).empty());
}

TEST(Plots, UnknownKindsAndNonResultsHaveNoPlots) {
  EXPECT_TRUE(plots_for(json::object(), json{{"kind", "something_else"}}).empty());
  EXPECT_TRUE(plots_for(json::object(), json::array()).empty());
  EXPECT_FALSE(render_plot(json::object(), json("text"), "v_g"));
}

}  // namespace
}  // namespace aeroresp::api::plots
