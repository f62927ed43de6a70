#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"
#include "api/resources.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

json example_job() {
  const auto text = resource("api/examples/extremes.json");
  if (!text) throw std::runtime_error("api/examples/extremes.json is not embedded");
  return json::parse(*text);
}

// A hand-made window: MIN/MAX alternating, 7 points.
json hand_points() {
  return json::array({{{"altitude_m", 1000}, {"value", 1.0}},
                      {{"altitude_m", 1200}, {"value", 3.0}},
                      {{"altitude_m", 1400}, {"value", 1.5}},
                      {{"altitude_m", 1600}, {"value", 3.4}},
                      {{"altitude_m", 1800}, {"value", 0.8}},
                      {{"altitude_m", 2000}, {"value", 2.9}},
                      {{"altitude_m", 2200}, {"value", 1.2}}});
}

json small_job() {
  json j;
  j["kind"] = "extremes";
  j["flight_time_s"] = 70;
  j["sets"]["II"]["eta1"]["points"] = hand_points();
  j["sets"]["PWLG"]["eta1"]["points"] = hand_points();
  return j;
}

Problem extremes_problem_of(const json& j) {
  try {
    run_job(j);
  } catch (const ProblemError& e) {
    return e.problem();
  }
  ADD_FAILURE() << "expected a problem for " << j.dump();
  return {};
}

void expect_invalid(const json& j, const std::string& pointer, const std::string& slug = "invalid-value") {
  const Problem p = extremes_problem_of(j);
  EXPECT_EQ(p.status, 422) << p.to_json().dump();
  EXPECT_EQ(p.type, problem_type(slug)) << p.to_json().dump();
  EXPECT_EQ(p.pointer, pointer) << p.to_json().dump();
  EXPECT_FALSE(p.detail.empty());
}

TEST(ExtremesJob, ExampleReproducesTableIII) {
  // The example holds CR-326 Fig. 25 (II, sampled list -> automatic) and the checked points of
  // Fig. 27 (PWLG, user points), 1st bending, 70 s.
  const json r = run_job(example_job());
  EXPECT_EQ(r.at("kind"), "extremes");
  const json& ii = r.at("extremes").at("II").at("eta1");
  const json& pwlg = r.at("extremes").at("PWLG").at("eta1");
  EXPECT_EQ(ii.at("selected_by"), "automatic");
  EXPECT_EQ(ii.at("candidate_count"), 24);
  EXPECT_EQ(ii.at("points").size(), 20u);
  EXPECT_EQ(pwlg.at("selected_by"), "user");
  EXPECT_EQ(pwlg.at("count"), 19);
  EXPECT_EQ(pwlg.at("excursions").size(), 19u);
  for (const char* key : {"local_average", "expected_max_excursion", "expected_max", "observed_max"}) {
    EXPECT_TRUE(pwlg.at(key).is_number()) << key;
  }
  EXPECT_TRUE(pwlg.at("gumbel").at("a").is_number());
  const json& rows = r.at("ratios").at("rows");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(r.at("ratios").at("reference"), "PWLG");
  EXPECT_EQ(rows[0].at("flight_time_s"), 70.0);
  EXPECT_EQ(rows[0].at("coordinate"), "eta1");
  EXPECT_EQ(rows[0].at("representation"), "II");
  EXPECT_NEAR(rows[0].at("average_ratio").get<double>(), 1.0024, 3e-4);
  EXPECT_NEAR(rows[0].at("observed_max_ratio").get<double>(), 1.0129, 1e-4);
  EXPECT_NEAR(rows[0].at("expected_max_ratio").get<double>(), 1.0110, 1e-4);
}

TEST(ExtremesJob, UserPointsAndAutomaticSelectionAgreeOnTheSameExtremes) {
  // The same seven turning points: chosen by hand (types inferred), or found in a record that
  // passes through them linearly (an interpolated series has no other turning points).
  json job = small_job();
  json altitude = json::array(), values = json::array();
  const json points = hand_points();
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    for (int i = 0; i < 4; ++i) {
      const double h0 = points[k]["altitude_m"], h1 = points[k + 1]["altitude_m"];
      const double v0 = points[k]["value"], v1 = points[k + 1]["value"];
      altitude.push_back(h0 + (h1 - h0) * i / 4.0);
      values.push_back(v0 + (v1 - v0) * i / 4.0);
    }
  }
  altitude.push_back(points.back()["altitude_m"]);
  values.push_back(points.back()["value"]);
  job["selection"] = {{"include_record_ends", true}, {"min_excursion_fraction", 0.1}};
  job["sets"]["PWLG"]["eta1"] = {{"altitude_m", altitude}, {"values", values}};
  const json r = run_job(job);
  const json& user = r["extremes"]["II"]["eta1"];
  const json& automatic = r["extremes"]["PWLG"]["eta1"];
  EXPECT_EQ(user["points"][0]["type"], "MIN");
  EXPECT_EQ(user["points"][1]["type"], "MAX");
  EXPECT_EQ(user["points"], automatic["points"]);
  EXPECT_EQ(user["excursions"], automatic["excursions"]);
  EXPECT_DOUBLE_EQ(user["local_average"].get<double>(), automatic["local_average"].get<double>());
  // 7 points: half weights on the ends.
  EXPECT_NEAR(user["local_average"].get<double>(), (0.5 * 1.0 + 3.0 + 1.5 + 3.4 + 0.8 + 2.9 + 0.5 * 1.2) / 6.0, 1e-14);
  EXPECT_DOUBLE_EQ(user["observed_max"].get<double>(), 3.4);
  ASSERT_EQ(r["ratios"]["rows"].size(), 1u);
  EXPECT_DOUBLE_EQ(r["ratios"]["rows"][0]["expected_max_ratio"].get<double>(), 1.0);
  EXPECT_EQ(r["selection"]["min_excursion_fraction"], 0.1);
}

TEST(ExtremesJob, DefaultedReferenceAbsentMeansNoRatios) {
  json job = small_job();
  job["sets"].erase("PWLG");
  job.erase("flight_time_s");
  const json r = run_job(job);
  EXPECT_FALSE(r.contains("ratios"));
  EXPECT_TRUE(r["extremes"]["II"].contains("eta1"));
  // Without a band, rows say null for it.
  job["reference"] = "II";
  job["sets"]["PP"] = job["sets"]["II"];
  const json with_rows = run_job(job);
  EXPECT_TRUE(with_rows["ratios"]["rows"][0]["flight_time_s"].is_null());
}

TEST(ExtremesJob, BadInputPointsAtTheField) {
  json job = small_job();
  job["reference"] = "PP";
  expect_invalid(job, "/reference");

  job = small_job();
  job["sets"]["II"]["eta1"]["points"] = json::array({hand_points()[0], hand_points()[1]});
  expect_invalid(job, "/sets/II/eta1/points");

  job = small_job();
  job["sets"]["II"]["eta1"]["points"][2]["altitude_m"] = 1100;  // below point 1
  expect_invalid(job, "/sets/II/eta1/points/2/altitude_m");

  job = small_job();
  job["sets"]["II"]["eta1"]["points"][2]["value"] = 2.0;  // 1 < 3 > 2 < 3.4: still fine
  EXPECT_NO_THROW(run_job(job));
  job = small_job();
  job["sets"]["II"]["eta1"]["points"][0]["value"] = 3.0;  // level with its neighbour: MAX or MIN?
  expect_invalid(job, "/sets/II/eta1/points/0");
  job["sets"]["II"]["eta1"]["points"][0]["type"] = "MIN";  // saying so settles it
  job["sets"]["II"]["eta1"]["points"][0]["value"] = 1.0;
  EXPECT_NO_THROW(run_job(job));

  job = small_job();
  job["sets"]["II"]["eta1"]["points"][1]["type"] = "MAX";
  job["sets"]["II"]["eta1"]["points"][2]["type"] = "MAX";
  expect_invalid(job, "/sets/II/eta1/points/2/type");

  job = small_job();
  job["sets"]["II"]["xi1"] = {{"points", hand_points()}};  // no PWLG xi1 to divide by
  expect_invalid(job, "/sets/II/xi1");

  job = small_job();
  job["sets"]["PWLG"]["eta1"] = {{"altitude_m", {0, 1, 2, 3}}, {"values", {0, 1, 0}}};
  expect_invalid(job, "/sets/PWLG/eta1/values");
  job["sets"]["PWLG"]["eta1"] = {{"altitude_m", {0, 1, 1, 3}}, {"values", {0, 1, 0, 1}}};
  expect_invalid(job, "/sets/PWLG/eta1/altitude_m/2");
  job["sets"]["PWLG"]["eta1"] = {{"altitude_m", {0, 1, 2, 3}}, {"values", {0, 1, 0, 1}}};
  expect_invalid(job, "/sets/PWLG/eta1");  // two interior turning points: too few for a line

  // Shapes the schema rejects.
  job = small_job();
  job["selection"] = {{"min_excursion_fraction", 1.5}};
  expect_invalid(job, "/selection/min_excursion_fraction", "schema-violation");
  job = small_job();
  job["sets"]["II"]["eta1"]["points"][0]["type"] = "PEAK";
  const Problem p = extremes_problem_of(job);
  EXPECT_EQ(p.type, problem_type("schema-violation"));
  job = small_job();
  job["sets"] = json::object();
  expect_invalid(job, "/sets", "schema-violation");
}

}  // namespace
}  // namespace aeroresp::api
