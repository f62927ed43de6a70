// Every figure GET /v1/jobs/{id}/plots lists opens: each href answers 200 image/svg+xml over real
// HTTP on loopback, for every example job (api/examples/*.json, as the kinds register them) and
// for one job of each kind that reports load indicators, asking for every one of them. A load
// indicator's name holds '@' and, for a station in metres, '+' ("1e+1"): the figure opens by its
// href, by its raw name and with '@' written %40.

#include <set>
#include <string>
#include <vector>

#include "api/jobs/job_kinds.hpp"
#include "api/resources.hpp"
#include "tests/api/outputs/plots/xml_testing.hpp"
#include "tests/server/http/http_fixture.hpp"

namespace aeroresp::server {
namespace {

// Every load indicator of the catalog vehicle: the rigid-body and sensor angles, q alpha, and the
// station-based ones by a named station and by metres from the nose (one in exponent form).
const char* const kEveryLoadIndicator =
    R"(["eta1", "alpha", "alpha_sensor", "alpha_wind", "q_alpha",
        "lateral_displacement@instrument_unit", "lateral_displacement@45.5",
        "lateral_acceleration@sic_sii_interstage", "lateral_acceleration@1e+1",
        "bending_moment@sic_sii_interstage", "bending_moment@sic_intertank", "bending_moment@60"])";

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

class HttpPlotRoutesTest : public HttpServiceTest {
 protected:
  // Submits, waits for the end and returns the job id of a job that succeeded.
  std::string run_to_success(const json& job) {
    const httplib::Result res = client_->Post("/v1/jobs?wait=60", job.dump(), "application/json");
    if (!res) {
      ADD_FAILURE() << httplib::to_string(res.error());
      return "";
    }
    json object = json::parse(res->body);
    // A slow machine (a sanitized build) may outlast the wait: follow the job to its end.
    const std::string id = object.value("id", std::string());
    for (int polls = 0; object.value("status", std::string()) != "succeeded" && polls < 6000; ++polls) {
      const std::string status = object.value("status", std::string());
      if (status == "failed" || status == "cancelled" || id.empty()) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      const httplib::Result again = client_->Get(("/v1/jobs/" + id).c_str());
      if (again) object = json::parse(again->body);
    }
    EXPECT_EQ(object.value("status", std::string()), "succeeded") << job.dump() << "\n" << object.dump();
    return id;
  }

  void expect_svg(const std::string& path, const std::string& what) {
    const httplib::Result res = client_->Get(path.c_str());
    ASSERT_TRUE(res) << path << ": " << httplib::to_string(res.error());
    ASSERT_EQ(res->status, 200) << what << ": GET " << path << " -> " << res->body;
    EXPECT_EQ(res->get_header_value("Content-Type"), "image/svg+xml") << path;
    const auto doc = testing::parse_xml(res->body);
    ASSERT_TRUE(doc) << path;
    EXPECT_EQ(doc->name, "svg") << path;
  }

  // Opens every listed href (and, for a name with '@', the raw name and its %40 form); the
  // names listed, for the caller's own checks.
  std::vector<std::string> open_every_figure(const std::string& id, const std::string& what) {
    const httplib::Result listing = client_->Get(("/v1/jobs/" + id + "/plots").c_str());
    EXPECT_TRUE(listing);
    if (!listing) return {};
    EXPECT_EQ(listing->status, 200) << listing->body;
    std::vector<std::string> names;
    const json body = json::parse(listing->body);
    for (const json& plot : body.at("plots")) {
      const std::string name = plot.at("name");
      names.push_back(name);
      expect_svg(plot.at("href").get<std::string>(), what + " " + name);
      if (name.find('@') != std::string::npos) {
        const std::string base = "/v1/jobs/" + id + "/plots/";
        expect_svg(base + name + ".svg", what + " raw " + name);
        expect_svg(base + replace_all(name, "@", "%40") + ".svg", what + " %40 " + name);
      }
    }
    return names;
  }

  // The names of figures that carry a station-based load indicator.
  static std::set<std::string> station_indicators_in(const std::vector<std::string>& names) {
    std::set<std::string> found;
    for (const std::string& n : names) {
      for (const char* s : {"lateral_displacement@", "lateral_acceleration@", "bending_moment@"}) {
        const std::size_t at = n.find(s);
        if (at == std::string::npos) continue;
        // the indicator runs to the end of the name or to the flight-time tag "_70s"
        std::string rest = n.substr(at);
        const std::size_t tag = rest.rfind("_70s");
        if (tag != std::string::npos && tag + 4 == rest.size()) rest.resize(tag);
        found.insert(rest);
      }
    }
    return found;
  }
};

TEST_F(HttpPlotRoutesTest, EveryFigureOfEveryExampleJobOpens) {
  start(2);
  std::size_t examples = 0, figures = 0;
  for (const api::JobKind& kind : api::job_kind_registry()) {
    for (const std::string_view example : kind.examples) {
      const auto text = api::resource("api/examples/" + std::string(example) + ".json");
      ASSERT_TRUE(text) << example;
      const std::string id = run_to_success(json::parse(*text));
      if (id.empty()) continue;
      figures += open_every_figure(id, std::string(example)).size();
      ++examples;
    }
  }
  EXPECT_GE(examples, 13u);
  EXPECT_GT(figures, 50u);
}

TEST_F(HttpPlotRoutesTest, EveryLoadIndicatorFigureOpensForEveryKindThatReportsThem) {
  start(2);
  const json coordinates = json::parse(kEveryLoadIndicator);
  const std::set<std::string> station_based = {
      "lateral_displacement@instrument_unit", "lateral_displacement@45.5", "lateral_acceleration@sic_sii_interstage",
      "lateral_acceleration@1e+1", "bending_moment@sic_sii_interstage", "bending_moment@sic_intertank",
      "bending_moment@60"};
  const std::vector<json> jobs = {
      {{"kind", "wind_response"}, {"vehicle", "saturn-c5-like"}, {"flight_times_s", {70}},
       {"aero", {"PP", "PWLG"}}, {"wind", "profile-1-like"}, {"coordinates", coordinates}},
      {{"kind", "wind_ensemble"}, {"vehicle", "saturn-c5-like"}, {"flight_times_s", {70}},
       {"aero", {"PP", "PWLG"}}, {"reference", "PWLG"}, {"coordinates", coordinates},
       {"winds", {{"generator", {{"model", "profile-1-like"}, {"count", 6}, {"seed", 1}}}}},
       {"keep_histories", {"seed-1"}}},
      {{"kind", "turbulence_response"}, {"vehicle", "saturn-c5-like"}, {"flight_times_s", {70}},
       {"aero", {"PP", "PWLG"}}, {"coordinates", coordinates},
       {"spectrum", {{"form", "von_karman"}, {"sigma_mps", 2.0}, {"scale_m", 300}}},
       {"frequency_hz", {{"from", 0.05}, {"to", 10}, {"count", 400}}}},
      {{"kind", "gust_sweep"}, {"vehicle", "saturn-c5-like"}, {"flight_time_s", 70}, {"mode", 1},
       {"amplitude_mps", 5}, {"wavelength_m", {{"from", 200}, {"to", 1200}, {"count", 11}}}, {"cycles", 3},
       {"method", "coupled"}, {"aero", {"PWLG"}}, {"coordinates", coordinates}},
  };
  for (const json& job : jobs) {
    const std::string id = run_to_success(job);
    ASSERT_FALSE(id.empty()) << job.dump();
    const std::vector<std::string> names = open_every_figure(id, job.at("kind"));
    // Each station-based indicator has a figure (none silently dropped from the list).
    const std::set<std::string> found = station_indicators_in(names);
    for (const std::string& indicator : station_based) {
      EXPECT_TRUE(found.count(indicator) > 0) << job.at("kind") << " lists no figure of " << indicator;
    }
  }
}

TEST_F(HttpPlotRoutesTest, HrefsPercentEncodeAPlusAndAnUnknownNameIsAProblemNotARouteMiss) {
  start(1);
  const json job = {{"kind", "wind_response"}, {"vehicle", "saturn-c5-like"}, {"flight_times_s", {70}},
                    {"aero", {"PWLG"}}, {"wind", "profile-1-like"},
                    {"coordinates", {"lateral_acceleration@1e+1"}}};
  const std::string id = run_to_success(job);
  ASSERT_FALSE(id.empty());
  const httplib::Result listing = client_->Get(("/v1/jobs/" + id + "/plots").c_str());
  ASSERT_TRUE(listing);
  bool seen = false;
  const json body = json::parse(listing->body);
  for (const json& plot : body.at("plots")) {
    const std::string name = plot.at("name"), href = plot.at("href");
    if (name.find("1e+1") == std::string::npos) continue;
    seen = true;
    EXPECT_EQ(href.find('+'), std::string::npos) << href;  // written %2B
    EXPECT_NE(href.find("1e%2B1"), std::string::npos) << href;
    // The raw '+' (not encoded by this client) reaches the same figure.
    client_->set_url_encode(false);
    expect_svg("/v1/jobs/" + id + "/plots/" + name + ".svg", "raw +");
    client_->set_url_encode(true);
  }
  EXPECT_TRUE(seen);
  // A name with characters no figure has is the plot catalog's 404, not the router's.
  const httplib::Result missing = client_->Get(("/v1/jobs/" + id + "/plots/bending_moment%40nowhere.svg").c_str());
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  EXPECT_NE(missing->body.find("unknown-plot"), std::string::npos) << missing->body;
}

}  // namespace
}  // namespace aeroresp::server
