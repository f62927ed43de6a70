// What a user meets over HTTP when a model is unstable or implausible, when a slow coordinate is
// asked for beside a converged one, and when a peak is negative: warnings with the field's
// pointer, statistics null with the reason, per-coordinate convergence, |y| maxima.

#include <algorithm>
#include <cmath>
#include <string>

#include "api/resources.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "tests/server/http/http_fixture.hpp"

namespace aeroresp::server {
namespace {

class ResultWarningsHttpTest : public HttpServiceTest {
 protected:
  // Submits and waits; returns the result document.
  json run(const json& job) {
    const httplib::Result res = post_job(job.dump(), "?wait=60");
    EXPECT_TRUE(res);
    if (!res) return json();
    EXPECT_EQ(res->status, 200) << res->body;
    const json status = json::parse(res->body);
    EXPECT_EQ(status.at("status"), "succeeded") << res->body;
    id_ = status.at("id").get<std::string>();
    const httplib::Result result = client_->Get(("/v1/jobs/" + id_ + "/result").c_str());
    EXPECT_TRUE(result);
    return result ? json::parse(result->body) : json();
  }
  std::string id_;
};

bool has_warning(const json& result, const std::string& code, const std::string& pointer) {
  for (const json& w : result.at("warnings")) {
    if (w.at("code") == code && w.at("pointer") == pointer) return !w.at("detail").get<std::string>().empty();
  }
  return false;
}

json catalog_document() { return *api::catalog_vehicle_document("saturn-c5-like"); }

TEST_F(ResultWarningsHttpTest, MassInTonnesWarnsAndWithholdsTheStatistics) {
  start(1);
  json vehicle = catalog_document();
  ASSERT_EQ(vehicle.at("bands").at(4).at("flight_time_s"), 70);
  vehicle["bands"][4]["mass_kg"] = 1973.5;  // tonnes for kg: the responses grew to 6e13 m and the job "succeeded"
  const json result = run({{"kind", "wind_response"}, {"vehicle", vehicle}, {"flight_times_s", {70}},
                           {"aero", {"PWLG"}}, {"wind", "profile-1-like"}, {"coordinates", {"eta1"}},
                           {"include_responses", false}});
  ASSERT_TRUE(result.is_object());
  EXPECT_TRUE(has_warning(result, "unstable-band", "/flight_times_s/0")) << result.at("warnings").dump(1);
  EXPECT_TRUE(has_warning(result, "implausible-vehicle", "/vehicle/bands/4/mass_kg")) << result.at("warnings").dump(1);
  const json& band = result.at("bands").at(0);
  EXPECT_FALSE(band.at("stability").at("stable").get<bool>());
  EXPECT_GT(band.at("stability").at("max_real_part_per_s").get<double>(), 0.0);
  const json& stats = band.at("extremes").at("PWLG").at("eta1");
  for (const char* key : {"observed_max", "observed_abs_max", "expected_max", "local_average"}) {
    EXPECT_TRUE(stats.at(key).is_null()) << key << ": " << stats.dump();
  }
  EXPECT_NE(stats.at("reason").get<std::string>().find("unstable"), std::string::npos) << stats.dump();
  EXPECT_NE(stats.at("reason").get<std::string>().find("root"), std::string::npos) << stats.dump();
}

TEST_F(ResultWarningsHttpTest, TonnesInTurbulenceAndImpulseJobsWithholdRmsAndSteadyState) {
  start(1);
  json vehicle = catalog_document();
  vehicle["bands"][4]["mass_kg"] = 1973.5;
  json turbulence = json::parse(*api::resource("api/examples/turbulence_response.json"));
  turbulence["vehicle"] = vehicle;
  turbulence["flight_times_s"] = {50, 70};
  turbulence["verify"] = false;
  const json t = run(turbulence);
  ASSERT_TRUE(t.is_object());
  EXPECT_TRUE(has_warning(t, "unstable-band", "/flight_times_s/1")) << t.at("warnings").dump(1);
  EXPECT_FALSE(has_warning(t, "unstable-band", "/flight_times_s/0"));  // the 50 s band is the catalog's
  EXPECT_TRUE(t.at("bands").at(0).at("stability").at("stable").get<bool>());
  const json& unstable = t.at("bands").at(1);
  EXPECT_FALSE(unstable.at("stability").at("stable").get<bool>());
  EXPECT_NE(unstable.at("reason").get<std::string>().find("root"), std::string::npos);
  for (const auto& [rep, per] : unstable.at("rms").items()) {
    for (const auto& [name, value] : per.items()) EXPECT_TRUE(value.is_null()) << rep << " " << name;
  }
  for (const auto& [rep, per] : t.at("bands").at(0).at("rms").items()) {
    for (const auto& [name, value] : per.items()) EXPECT_GT(value.get<double>(), 0.0) << rep << " " << name;
  }

  const json i = run({{"kind", "impulse_response"}, {"vehicle", vehicle}, {"flight_time_s", 70},
                      {"input", "step"}, {"aero", {"PWLG"}}, {"duration_s", 2.0}});
  ASSERT_TRUE(i.is_object());
  EXPECT_TRUE(has_warning(i, "unstable-band", "/flight_time_s")) << i.at("warnings").dump(1);
  EXPECT_FALSE(i.at("stability").at("stable").get<bool>());
  EXPECT_TRUE(i.at("steady_state").is_null());
}

TEST_F(ResultWarningsHttpTest, CatalogJobHasEmptyWarningsAndStableBands) {
  start(1);
  const json result = run({{"kind", "wind_response"}, {"vehicle", "saturn-c5-like"}, {"flight_times_s", {50, 70}},
                           {"aero", {"PWLG"}}, {"wind", "profile-1-like"}, {"coordinates", {"eta1"}},
                           {"include_responses", false}});
  ASSERT_TRUE(result.is_object());
  EXPECT_EQ(result.at("warnings"), json::array());
  for (const json& band : result.at("bands")) {
    EXPECT_TRUE(band.at("stability").at("stable").get<bool>()) << band.at("stability");
    EXPECT_LT(band.at("stability").at("max_real_part_per_s").get<double>(), 0.0);
  }
}

TEST_F(ResultWarningsHttpTest, AlphaBesideEta1LeavesEta1ConvergedAndItsFigureWithoutTheNote) {
  start(1);
  const json result = run({{"kind", "wind_response"}, {"vehicle", "saturn-c5-like"}, {"flight_times_s", {70}},
                           {"aero", {"PWLG"}}, {"wind", "profile-1-like"}, {"coordinates", {"eta1", "alpha"}}});
  ASSERT_TRUE(result.is_object());
  const json& band = result.at("bands").at(0);
  const json& convergence = band.at("convergence");
  ASSERT_TRUE(convergence.contains("eta1") && convergence.contains("alpha")) << convergence.dump();
  EXPECT_TRUE(convergence.at("eta1").at("converged").get<bool>()) << convergence.dump();
  EXPECT_FALSE(convergence.at("alpha").at("converged").get<bool>()) << convergence.dump();
  EXPECT_FALSE(band.at("converged").get<bool>());  // all coordinates: alpha's does not settle
  EXPECT_LT(convergence.at("eta1").at("settle_time_s").get<double>(), band.at("window_opens_after_s").get<double>());
  EXPECT_EQ(convergence.at("alpha").at("settle_time_s").get<double>(), band.at("settle_time_s").get<double>());

  const httplib::Result listing = client_->Get(("/v1/jobs/" + id_ + "/plots").c_str());
  ASSERT_TRUE(listing);
  int figures = 0;
  const json plots = json::parse(listing->body).at("plots");
  for (const json& plot : plots) {
    const std::string name = plot.at("name");
    if (name.rfind("wind_", 0) != 0) continue;
    const bool eta1 = name.size() > 5 && name.substr(name.size() - 5) == "_eta1";
    const bool alpha = name.size() > 6 && name.substr(name.size() - 6) == "_alpha";
    if (!eta1 && !alpha) continue;
    const httplib::Result svg = client_->Get(plot.at("href").get<std::string>().c_str());
    ASSERT_TRUE(svg);
    ASSERT_EQ(svg->status, 200) << name;
    const bool noted = svg->body.find("not converged") != std::string::npos;
    EXPECT_EQ(noted, alpha) << name;
    ++figures;
  }
  EXPECT_EQ(figures, 2) << listing->body.substr(0, 600);
}

TEST_F(ResultWarningsHttpTest, ObservedAbsMaxIsTheLargestMagnitudeOfTheWindow) {
  start(1);
  const json result = run({{"kind", "wind_response"}, {"vehicle", "saturn-c5-like"}, {"flight_times_s", {70}},
                           {"aero", {"PWLG"}}, {"wind", "profile-1-like"}, {"coordinates", {"eta1", "xi1"}}});
  ASSERT_TRUE(result.is_object());
  const json& band = result.at("bands").at(0);
  bool some_negative = false;
  for (const char* c : {"eta1", "xi1"}) {
    const json& stats = band.at("extremes").at("PWLG").at(c);
    double largest = 0.0, lowest = 0.0;
    for (const json& v : band.at("responses").at("PWLG").at(c)) {
      largest = std::max(largest, std::abs(v.get<double>()));
      lowest = std::min(lowest, v.get<double>());
    }
    EXPECT_EQ(stats.at("observed_abs_max").get<double>(), largest) << c;
    EXPECT_GE(stats.at("observed_abs_max").get<double>(), std::abs(stats.at("observed_max").get<double>())) << c;
    // A response swinging further negative than positive has its load in the negative peak.
    if (-lowest > stats.at("observed_max").get<double>()) {
      some_negative = true;
      EXPECT_EQ(stats.at("observed_abs_max").get<double>(), -lowest) << c;
    }
  }
  // The first slosh mode swings to -0.157 m at 70 s; its observed maximum (a selected MAX) is -0.098 m.
  EXPECT_TRUE(some_negative) << "expected xi1 to peak negative at 70 s on profile-1-like";
}

TEST_F(ResultWarningsHttpTest, EnsembleBandsCarryConvergenceStabilityAndAbsMaxima) {
  start(1);
  json job = json::parse(*api::resource("api/examples/wind_ensemble.json"));
  job["flight_times_s"] = {70};
  job["aero"] = {"II", "PWLG"};
  job["coordinates"] = {"eta1", "alpha"};
  job["winds"]["generator"]["count"] = 6;
  job.erase("keep_histories");
  const json result = run(job);
  ASSERT_TRUE(result.is_object());
  EXPECT_EQ(result.at("warnings"), json::array());
  const json& band = result.at("bands").at(0);
  EXPECT_TRUE(band.at("stability").at("stable").get<bool>());
  ASSERT_TRUE(band.contains("settle_time_s") && band.contains("window_opens_after_s")) << band.dump().substr(0, 400);
  EXPECT_TRUE(band.at("convergence").at("eta1").at("converged").get<bool>());
  EXPECT_FALSE(band.at("convergence").at("alpha").at("converged").get<bool>());
  const json& channel = band.at("coordinates").at("eta1").at("PWLG");
  ASSERT_EQ(channel.at("observed_abs_max").size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_GE(channel.at("observed_abs_max").at(i).get<double>(), std::abs(channel.at("observed_max").at(i).get<double>()));
  }
  const json& percentiles = channel.at("maxima").at("observed_abs_max").at("percentiles");
  ASSERT_FALSE(percentiles.empty());
  EXPECT_TRUE(percentiles.at(0).at("value").is_number());
}

TEST_F(ResultWarningsHttpTest, ChangedFrequencyWithoutItsMomentTableIsInconsistent) {
  start(1);
  json vehicle = catalog_document();
  vehicle["bands"][4]["bending_modes"][0]["frequency_hz"] = 1.6;  // was 1.14243 Hz; the table is EI Y'' of 1.14 Hz
  const json result = run({{"kind", "impulse_response"}, {"vehicle", vehicle}, {"flight_time_s", 70},
                           {"input", "impulse"}, {"aero", {"PWLG"}}, {"duration_s", 2.0},
                           {"load_indicators", {"bending_moment@sic_sii_interstage"}}});
  ASSERT_TRUE(result.is_object());
  EXPECT_TRUE(has_warning(result, "inconsistent-mode-data", "/vehicle/bands/4/bending_modes/0/bending_moment"))
      << result.at("warnings").dump(1);
  EXPECT_TRUE(has_warning(result, "bending-moment-elastic-only", "/load_indicators/0")) << result.at("warnings").dump(1);
  EXPECT_NE(result.at("descriptions").at("bending_moment@sic_sii_interstage").get<std::string>().find("rigid body"),
            std::string::npos);
  EXPECT_TRUE(result.at("stability").at("stable").get<bool>());
}

}  // namespace
}  // namespace aeroresp::server
