// Wind specs (catalog name, table, u/v components, CSV, builders, spectral model) to WindProfile,
// the JSON pointer of every bad field, the built-in catalog against CR-326 §III.D's description
// of Jimsphere profiles 8116 and 4768, and schemas/wind.schema.json.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/validation/problem.hpp"
#include "tests/api/problem_testing.hpp"
#include "api/validation/schema_validation.hpp"
#include "api/inputs/wind_json.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

using testing::problem_from;

Problem wind_problem(const json& spec) {
  return problem_from([&] { parse_wind(spec, "/wind"); });
}

void expect_invalid_wind(const json& spec, const std::string& pointer, const std::string& detail_part = "") {
  const Problem p = wind_problem(spec);
  EXPECT_EQ(p.status, 422) << spec.dump();
  EXPECT_EQ(p.type, problem_type("invalid-value"));
  EXPECT_EQ(p.pointer, pointer) << p.detail;
  EXPECT_NE(p.detail.find(detail_part), std::string::npos) << p.detail;
}

// --- catalog ---------------------------------------------------------------------------------

struct CatalogCase {
  const char* name;
  double from_m, to_m, peak_mps, peak_altitude_m;
  double min_difference_rms_mps;  // floor on the rms of the 25 m-differenced profile
};

// CR-326 §III.D: profile 8116, max 46.3 m/s at 13,200 m, values 2,350-19,525 m; profile 4768,
// max 17.8 m/s at 19,000 m, values 450-19,700 m.
constexpr CatalogCase kCatalog[] = {
    {"profile-1-like", 2350.0, 19525.0, 46.3, 13200.0, 0.2},
    {"profile-2-like", 450.0, 19700.0, 17.8, 19000.0, 0.1},
};

TEST(WindCatalog, ListsBothProfilesWithTheirDocuments) {
  const auto names = catalog_wind_names();
  for (const auto& c : kCatalog) {
    EXPECT_NE(std::find(names.begin(), names.end(), c.name), names.end()) << c.name;
    const json* doc = catalog_wind_document(c.name);
    ASSERT_NE(doc, nullptr);
    EXPECT_EQ(doc->at("name"), c.name);
    EXPECT_TRUE(doc->at("model").contains("seed"));
  }
  EXPECT_EQ(catalog_wind("no-such-wind"), nullptr);
  EXPECT_EQ(catalog_wind_document("no-such-wind"), nullptr);
}

TEST(WindCatalog, ProfilesMatchCr326RangesPeaksAndSpacing) {
  for (const auto& c : kCatalog) {
    const auto p = catalog_wind(c.name);
    ASSERT_NE(p, nullptr);
    const auto& h = p->altitudes_m();
    const auto& w = p->winds_mps();
    EXPECT_EQ(p->component(), "W-E");
    EXPECT_DOUBLE_EQ(p->min_altitude_m(), c.from_m) << c.name;
    EXPECT_DOUBLE_EQ(p->max_altitude_m(), c.to_m) << c.name;
    for (std::size_t i = 1; i < h.size(); ++i) ASSERT_NEAR(h[i] - h[i - 1], 25.0, 1e-9) << c.name << " at " << i;
    const auto peak = std::max_element(w.begin(), w.end());
    EXPECT_NEAR(*peak, c.peak_mps, 0.5) << c.name;
    EXPECT_NEAR(h[peak - w.begin()], c.peak_altitude_m, 100.0) << c.name;
  }
}

TEST(WindCatalog, IsDeterministicAndParsedOnce) {
  for (const auto& c : kCatalog) {
    EXPECT_EQ(catalog_wind(c.name), catalog_wind(c.name));  // the same shared profile
    const auto again = parse_wind(*catalog_wind_document(c.name), "/wind");  // generated anew
    EXPECT_EQ(again.winds_mps(), catalog_wind(c.name)->winds_mps()) << c.name;
    EXPECT_EQ(parse_wind(json(c.name), "/wind").winds_mps(), again.winds_mps());
  }
}

// Periodogram slope of the velocity over wavelengths 300-2000 m (inside the k^-3 band): the
// profile is first-differenced (pre-whitening, so the mean jet does not leak), Hann-windowed,
// and the difference filter |1 - exp(-2 pi i k dz)|^2 divided out again.
double spectral_slope(const std::vector<double>& w, double dz) {
  std::vector<double> d(w.size() - 1);
  for (std::size_t i = 0; i + 1 < w.size(); ++i) d[i] = w[i + 1] - w[i];
  const std::size_t n = d.size();
  double mean = 0.0;
  for (double x : d) mean += x / n;
  const double length = n * dz;
  std::vector<double> log_k, log_s;
  for (std::size_t m = 1; m < n / 2; ++m) {
    const double k = m / length;
    if (k < 1.0 / 2000.0 || k > 1.0 / 300.0) continue;
    std::complex<double> sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double hann = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * i / (n - 1)));
      sum += hann * (d[i] - mean) * std::polar(1.0, -2.0 * std::numbers::pi * m * i / n);
    }
    const double filter = 4.0 * std::pow(std::sin(std::numbers::pi * k * dz), 2);
    log_k.push_back(std::log(k));
    log_s.push_back(std::log(std::norm(sum) / filter));
  }
  double mk = 0.0, ms = 0.0;
  for (std::size_t i = 0; i < log_k.size(); ++i) mk += log_k[i] / log_k.size(), ms += log_s[i] / log_k.size();
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < log_k.size(); ++i) {
    sxy += (log_k[i] - mk) * (log_s[i] - ms);
    sxx += (log_k[i] - mk) * (log_k[i] - mk);
  }
  return sxy / sxx;
}

TEST(WindCatalog, HasJimsphereLikeSmallScaleStructure) {
  for (const auto& c : kCatalog) {
    const auto& w = catalog_wind(c.name)->winds_mps();
    double sum2 = 0.0;
    for (std::size_t i = 1; i < w.size(); ++i) sum2 += (w[i] - w[i - 1]) * (w[i] - w[i - 1]);
    const double difference_rms = std::sqrt(sum2 / (w.size() - 1));
    // Above the floor: structure, not a smooth curve; below 1 m/s per 25 m (0.04 1/s shear).
    EXPECT_GT(difference_rms, c.min_difference_rms_mps) << c.name;
    EXPECT_LT(difference_rms, 1.0) << c.name;
    const double slope = spectral_slope(w, 25.0);
    EXPECT_GT(slope, -3.8) << c.name;
    EXPECT_LT(slope, -2.2) << c.name;
  }
}

TEST(WindCatalog, UnknownNameIs404AtThePointer) {
  const Problem p = wind_problem("profile-9-like");
  EXPECT_EQ(p.status, 404);
  EXPECT_EQ(p.type, problem_type("unknown-wind"));
  EXPECT_EQ(p.pointer, "/wind");
  EXPECT_NE(p.detail.find("profile-1-like"), std::string::npos) << p.detail;
}

// --- tables ----------------------------------------------------------------------------------

json table(std::size_t n, double step = 25.0) {
  json alt = json::array(), wind = json::array();
  for (std::size_t i = 0; i < n; ++i) {
    alt.push_back(1000.0 + step * i);
    wind.push_back(0.1 * i);
  }
  return {{"altitude_m", alt}, {"wind_mps", wind}};
}

TEST(WindJsonTable, ParsesAndInterpolates) {
  auto spec = table(30);
  spec["component"] = "N-S";
  const auto p = parse_wind(spec, "/wind");
  EXPECT_EQ(p.component(), "N-S");
  EXPECT_NEAR(p.at(1012.5), 0.05, 1e-12);
  EXPECT_EQ(parse_wind(wind_profile_json(p), "/wind").winds_mps(), p.winds_mps());
}

TEST(WindJsonTable, EveryBadProfileNamesItsElement) {
  auto non_increasing = table(30);
  non_increasing["altitude_m"][17] = 1000.0;
  expect_invalid_wind(non_increasing, "/wind/altitude_m/17", "increase");

  auto nan_wind = table(30);
  nan_wind["wind_mps"][4] = std::numeric_limits<double>::quiet_NaN();  // possible in a document built in code
  expect_invalid_wind(nan_wind, "/wind/wind_mps/4", "finite");
  auto inf_altitude = table(30);
  inf_altitude["altitude_m"][29] = std::numeric_limits<double>::infinity();
  expect_invalid_wind(inf_altitude, "/wind/altitude_m/29", "finite");
  auto null_wind = table(5);
  null_wind["wind_mps"][2] = nullptr;  // what NaN becomes when serialized
  expect_invalid_wind(null_wind, "/wind/wind_mps/2", "number");

  expect_invalid_wind(json{{"altitude_m", json::array()}, {"wind_mps", json::array()}}, "/wind/altitude_m", "empty");
  expect_invalid_wind(table(1), "/wind/altitude_m", "two");
  auto short_wind = table(5);
  short_wind["wind_mps"].erase(4);
  expect_invalid_wind(short_wind, "/wind/wind_mps", "4 values");

  auto gap = table(10);
  gap["altitude_m"][9] = 2000.0;
  expect_invalid_wind(gap, "/wind/altitude_m/9", "500 m");
  gap["max_gap_m"] = 1000.0;
  EXPECT_NO_THROW(parse_wind(gap, "/wind"));
  gap["max_gap_m"] = -1.0;
  expect_invalid_wind(gap, "/wind/max_gap_m");

  auto extra = table(5);
  extra["winds_mps"] = 1;
  expect_invalid_wind(extra, "/wind/winds_mps", "unknown field");
  expect_invalid_wind(json{{"altitude_m", table(5)["altitude_m"]}}, "/wind/wind_mps", "missing");
  expect_invalid_wind(json::array(), "/wind");
  expect_invalid_wind(json::object(), "/wind", "needs one of");
}

TEST(WindJsonComponents, ProjectsOnTheHeading) {
  const json spec = {{"altitude_m", {0, 25, 50}}, {"u_mps", {10, 20, 30}}, {"v_mps", {5, 5, 5}}, {"heading_deg", 90}};
  const auto east = parse_wind(spec, "/wind");
  EXPECT_EQ(east.component(), "W-E");
  EXPECT_EQ(east.winds_mps(), (std::vector<double>{10, 20, 30}));
  auto north = spec;
  north["heading_deg"] = 0;
  EXPECT_EQ(parse_wind(north, "/wind").winds_mps(), (std::vector<double>{5, 5, 5}));
  auto bad = spec;
  bad["u_mps"][1] = std::numeric_limits<double>::quiet_NaN();
  expect_invalid_wind(bad, "/wind/u_mps/1");
  bad = spec;
  bad.erase("heading_deg");
  expect_invalid_wind(bad, "/wind/heading_deg", "missing");
  bad = spec;
  bad["altitude_m"][2] = 10;
  expect_invalid_wind(bad, "/wind/altitude_m/2");
}

// --- CSV -------------------------------------------------------------------------------------

TEST(WindJsonCsv, ParsesWithCommentsBlankLinesAndCrlf) {
  const json spec = {{"csv", "# Jimsphere W-E\r\naltitude_m,wind_mps\r\n2350,3.1\r\n\r\n# a comment\n2375, 3.6\n 2400 ,+4.1\n"}};
  const auto p = parse_wind(spec, "/wind");
  EXPECT_EQ(p.altitudes_m(), (std::vector<double>{2350, 2375, 2400}));
  EXPECT_EQ(p.winds_mps(), (std::vector<double>{3.1, 3.6, 4.1}));
  EXPECT_EQ(p.component(), "W-E");
}

TEST(WindJsonCsv, ErrorsNameTheLine) {
  const std::string head = "altitude_m,wind_mps\n2350,3.1\n";
  expect_invalid_wind(json{{"csv", head + "2375,abc\n"}}, "/wind/csv", "line 3");
  expect_invalid_wind(json{{"csv", head + "# note\n2375\n"}}, "/wind/csv", "line 4");
  expect_invalid_wind(json{{"csv", head + "2375,1,2\n"}}, "/wind/csv", "line 3");
  expect_invalid_wind(json{{"csv", head + "2375,nan\n"}}, "/wind/csv", "line 3");
  expect_invalid_wind(json{{"csv", head + "2375,1\n2360,2\n"}}, "/wind/csv", "line 4");
  expect_invalid_wind(json{{"csv", head + "3000,1\n"}}, "/wind/csv", "line 3");  // 625 m gap
  expect_invalid_wind(json{{"csv", "altitude,wind\n1,2\n"}}, "/wind/csv", "line 1");
  expect_invalid_wind(json{{"csv", "# only a comment\n"}}, "/wind/csv", "empty");
  expect_invalid_wind(json{{"csv", "altitude_m,wind_mps\n"}}, "/wind/csv", "empty");
  expect_invalid_wind(json{{"csv", head}}, "/wind/csv", "two");
  expect_invalid_wind(json{{"csv", 5}}, "/wind/csv");
}

// --- builders and the model ------------------------------------------------------------------

TEST(WindJsonBuilders, BuildEveryKind) {
  const json grid = {{"from_m", 1000}, {"to_m", 3000}};
  auto with = [&](json j) {
    j.update(grid);
    return parse_wind(j, "/wind");
  };
  const auto sine = with({{"builder", "sinusoidal"}, {"steady_mps", 5}, {"amplitude_mps", 2}, {"wavelength_m", 200},
                          {"start_altitude_m", 1500}, {"cycles", 2}});
  EXPECT_NEAR(sine.at(1550), 7.0, 1e-12);
  EXPECT_DOUBLE_EQ(sine.at(1950), 5.0);
  EXPECT_NEAR(sine.altitudes_m()[1] - sine.altitudes_m()[0], 25.0, 1e-12);  // default step
  const auto cosine = with({{"builder", "one_minus_cosine"}, {"peak_mps", 8}, {"length_m", 400}, {"start_altitude_m", 2000}});
  EXPECT_DOUBLE_EQ(cosine.at(2200), 8.0);
  const auto square = with({{"builder", "quasi_square_wave"}, {"wavelength_m", 300}, {"start_altitude_m", 2000}, {"step_m", 5}});
  EXPECT_DOUBLE_EQ(square.at(2100), 9.0);  // default amplitude
  EXPECT_DOUBLE_EQ(square.at(2250), -9.0);
  const auto step = with({{"builder", "step"}, {"magnitude_mps", 1}, {"start_altitude_m", 2000}});
  EXPECT_DOUBLE_EQ(step.at(1975), 0.0);
  EXPECT_DOUBLE_EQ(step.at(2000), 1.0);
}

TEST(WindJsonBuilders, BadParametersPointAtTheirField) {
  const json base = {{"builder", "sinusoidal"}, {"amplitude_mps", 2}, {"wavelength_m", 200}, {"start_altitude_m", 1500},
                     {"from_m", 1000}, {"to_m", 3000}};
  auto bad = base;
  bad["wavelength_m"] = -1;
  expect_invalid_wind(bad, "/wind/wavelength_m", "wavelength_m");
  bad = base;
  bad["cycles"] = 1.5;
  expect_invalid_wind(bad, "/wind/cycles", "integer");
  bad = base;
  bad["cycles"] = 0;
  expect_invalid_wind(bad, "/wind/cycles", "cycles");
  bad = base;
  bad["step_m"] = 0;
  expect_invalid_wind(bad, "/wind/step_m", "step_m");
  bad = base;
  bad["to_m"] = 500;
  expect_invalid_wind(bad, "/wind/to_m");
  bad = base;
  bad["ramp_fraction"] = 0.1;  // not a sinusoidal parameter
  expect_invalid_wind(bad, "/wind/ramp_fraction", "unknown field");
  bad = base;
  bad["builder"] = "triangle";
  expect_invalid_wind(bad, "/wind/builder", "quasi_square_wave");
  bad = base;
  bad.erase("amplitude_mps");
  expect_invalid_wind(bad, "/wind/amplitude_mps", "missing");
}

TEST(WindJsonModel, InlineModelMatchesTheCatalogAndPointsAtBadParameters) {
  json spec = {{"model", catalog_wind_document("profile-2-like")->at("model")}};
  EXPECT_EQ(parse_wind(spec, "/wind").winds_mps(), catalog_wind("profile-2-like")->winds_mps());
  spec["model"]["rms_mps"] = -1;
  expect_invalid_wind(spec, "/wind/model/rms_mps", "rms_mps");
  spec["model"]["rms_mps"] = 1.5;
  spec["model"]["seed"] = -3;
  expect_invalid_wind(spec, "/wind/model/seed");
  spec["model"]["seed"] = 3;
  spec["model"]["peak_altitude_m"] = 25000;
  expect_invalid_wind(spec, "/wind/model/peak_altitude_m");
}

// --- schema ----------------------------------------------------------------------------------

TEST(WindSchema, AcceptsEveryFormAndRejectsMixtures) {
  const auto valid = [](const json& spec) { validate_against_schema(spec, "schemas/wind.schema.json"); };
  EXPECT_NO_THROW(valid("profile-1-like"));
  EXPECT_NO_THROW(valid(table(5)));
  EXPECT_NO_THROW(valid(json{{"altitude_m", {0, 25}}, {"u_mps", {1, 2}}, {"v_mps", {0, 0}}, {"heading_deg", 90}}));
  EXPECT_NO_THROW(valid(json{{"csv", "altitude_m,wind_mps\n0,1\n25,2\n"}}));
  EXPECT_NO_THROW(valid(json{{"builder", "step"}, {"magnitude_mps", 1}, {"start_altitude_m", 0}, {"from_m", 0}, {"to_m", 100}}));
  EXPECT_NO_THROW(valid(json{{"builder", "quasi_square_wave"}, {"wavelength_m", 60}, {"start_altitude_m", 0},
                             {"from_m", 0}, {"to_m", 100}}));
  EXPECT_NO_THROW(valid(*catalog_wind_document("profile-1-like")));

  const auto invalid = [](const json& spec) {
    return problem_from([&] { validate_against_schema(spec, "schemas/wind.schema.json"); }).status;
  };
  EXPECT_EQ(invalid(""), 422);
  EXPECT_EQ(invalid(json{{"altitude_m", {0, 25}}, {"wind_mps", {1, 2}}, {"u_mps", {1, 2}}}), 422);
  EXPECT_EQ(invalid(json{{"builder", "step"}, {"magnitude_mps", 1}, {"start_altitude_m", 0}, {"from_m", 0},
                         {"to_m", 100}, {"wavelength_m", 5}}),
            422);
  EXPECT_EQ(invalid(json{{"builder", "ramp"}, {"start_altitude_m", 0}, {"from_m", 0}, {"to_m", 100}}), 422);
  EXPECT_EQ(invalid(42), 422);
}

}  // namespace
}  // namespace aeroresp::api
