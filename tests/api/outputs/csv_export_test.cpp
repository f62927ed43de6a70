// CSV exports: RFC 4180 quoting, a header with units, every table of every example result
// rectangular, and the histories read back to exactly the numbers of the JSON result.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/csv_export.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/resources.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;
using Rows = std::vector<std::vector<std::string>>;

// An RFC 4180 reader: CRLF records, quoted fields with doubled quotes. Fails the test on a
// stray quote or a record not ended by CRLF.
Rows parse_csv(const std::string& text) {
  Rows rows(1, std::vector<std::string>(1));
  std::size_t i = 0;
  while (i < text.size()) {
    std::string& field = rows.back().back();
    if (text[i] == '"' && field.empty()) {
      ++i;
      for (;;) {
        if (i >= text.size()) {
          ADD_FAILURE() << "unterminated quoted field";
          return rows;
        }
        if (text[i] == '"') {
          if (i + 1 < text.size() && text[i + 1] == '"') {
            field += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        field += text[i++];
      }
      if (i < text.size() && text[i] != ',' && text[i] != '\r') ADD_FAILURE() << "text after a closing quote";
      continue;
    }
    if (text[i] == ',') {
      rows.back().emplace_back();
      ++i;
    } else if (text[i] == '\r') {
      EXPECT_TRUE(i + 1 < text.size() && text[i + 1] == '\n') << "CR without LF";
      i += 2;
      rows.emplace_back(1);
    } else {
      EXPECT_NE(text[i], '"') << "quote inside an unquoted field";
      EXPECT_NE(text[i], '\n') << "bare LF";
      field += text[i++];
    }
  }
  EXPECT_TRUE(rows.back().size() == 1 && rows.back()[0].empty()) << "last record not ended by CRLF";
  rows.pop_back();
  return rows;
}

const json& example_result(const std::string& name) {
  static std::map<std::string, json> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    const auto text = resource("api/examples/" + name + ".json");
    if (!text) throw std::runtime_error("no embedded example " + name);
    json job = json::parse(*text);
    // Fewer bands and coordinates than the example, to stay quick.
    if (name == "wind_response") job.merge_patch({{"flight_times_s", {60, 70}}, {"coordinates", {"eta1", "xi1"}}});
    it = cache.emplace(name, run_job(job)).first;
  }
  return it->second;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c] == name) return c;
  }
  ADD_FAILURE() << "no column '" << name << "'";
  return 0;
}

TEST(CsvExport, FieldsAreQuotedOnlyWhenRfc4180NeedsIt) {
  EXPECT_EQ(csv_field("plain text"), "plain text");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\r\nlines"), "\"two\r\nlines\"");
  const Rows back = parse_csv(csv_field("x,\"y\"\r\nz") + "," + csv_field("w") + "\r\n");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0], (std::vector<std::string>{"x,\"y\"\r\nz", "w"}));
}

TEST(CsvExport, EveryTableOfEveryExampleIsRectangularWithAHeader) {
  const std::map<std::string, std::vector<std::string>> expected = {
      {"growth_functions", {"series", "steady_state", "mode_fits"}},
      {"impulse_response", {"responses", "eigenvalues", "events", "initial_conditions", "decay", "steady_state"}},
      {"wind_response", {"responses", "bands", "convergence", "extremes", "extreme_points", "excursions", "ratios"}},
      {"extremes", {"extremes", "extreme_points", "excursions", "ratios"}},
      {"gust_sweep", {"sweep"}},
      {"gust_sweep_coupled", {"sweep"}},
      {"flutter", {"branches", "flutter", "boundary"}},
      {"flutter_surface", {"branches", "flutter", "boundary"}},
  };
  for (const auto& [name, tables] : expected) {
    SCOPED_TRACE(name);
    const json& result = example_result(name);
    EXPECT_EQ(csv_tables(result), tables);
    for (const std::string& table : tables) {
      SCOPED_TRACE(table);
      const std::optional<std::string> csv = render_csv(result, table);
      ASSERT_TRUE(csv);
      const Rows rows = parse_csv(*csv);
      ASSERT_GE(rows.size(), 2u);
      for (const auto& row : rows) EXPECT_EQ(row.size(), rows.front().size());
    }
    EXPECT_FALSE(render_csv(result, "no_such_table"));
  }
  EXPECT_TRUE(csv_tables(json{{"kind", "other"}}).empty());
  EXPECT_TRUE(csv_tables(json::array()).empty());
}

TEST(CsvExport, ImpulseResponsesReadBackExactlyWithUnitsInTheHeader) {
  const json& result = example_result("impulse_response");
  const Rows rows = parse_csv(*render_csv(result, "responses"));
  const std::vector<std::string>& header = rows.front();
  EXPECT_EQ(header.front(), "time_s [s]");
  const std::size_t eta1 = column(header, "PWLG eta1 [m at the gimbal per (m/s)*s of wind]");
  const std::size_t phi = column(header, "II phi [rad per (m/s)*s of wind]");
  const json& time = result["time_s"];
  ASSERT_EQ(rows.size(), time.size() + 1);
  for (std::size_t k = 0; k < time.size(); ++k) {
    const auto& row = rows[k + 1];
    // Shortest round-trip text: the double read back is the double written.
    EXPECT_EQ(std::strtod(row[0].c_str(), nullptr), time[k].get<double>());
    EXPECT_EQ(std::strtod(row[eta1].c_str(), nullptr), result["responses"]["PWLG"]["eta1"][k].get<double>());
    EXPECT_EQ(std::strtod(row[phi].c_str(), nullptr), result["responses"]["II"]["phi"][k].get<double>());
  }
}

TEST(CsvExport, WindResponsesStackTheBandsWithFlightTimeAndAltitude) {
  const json& result = example_result("wind_response");
  const Rows rows = parse_csv(*render_csv(result, "responses"));
  EXPECT_EQ(rows.front()[0], "flight_time_s [s]");
  EXPECT_EQ(rows.front()[1], "altitude_m [m]");
  std::size_t samples = 0;
  for (const json& band : result["bands"]) samples += band["altitude_m"].size();
  ASSERT_EQ(rows.size(), samples + 1);
  const json& last = result["bands"].back();
  EXPECT_EQ(std::strtod(rows.back()[0].c_str(), nullptr), last["flight_time_s"].get<double>());
  EXPECT_EQ(std::strtod(rows.back()[1].c_str(), nullptr), last["altitude_m"].back().get<double>());
  const std::size_t xi1 = column(rows.front(), "PP xi1 [m]");
  EXPECT_EQ(std::strtod(rows.back()[xi1].c_str(), nullptr), last["responses"]["PP"]["xi1"].back().get<double>());

  // The ratio table (CR-326 Tables III, IV) row for row.
  const Rows ratios = parse_csv(*render_csv(result, "ratios"));
  const json& json_rows = result["ratios"]["rows"];
  ASSERT_EQ(ratios.size(), json_rows.size() + 1);
  const std::size_t average = column(ratios.front(), "average_ratio");
  for (std::size_t k = 0; k < json_rows.size(); ++k) {
    EXPECT_EQ(ratios[k + 1][column(ratios.front(), "reference")], "PWLG");
    if (json_rows[k]["average_ratio"].is_null()) {
      EXPECT_EQ(ratios[k + 1][average], "");
    } else {
      EXPECT_EQ(std::strtod(ratios[k + 1][average].c_str(), nullptr), json_rows[k]["average_ratio"].get<double>());
    }
  }
}

TEST(CsvExport, ExcursionTableCarriesThePlottingPositionsOfCr326SectionIV) {
  const json& result = example_result("extremes");
  const Rows rows = parse_csv(*render_csv(result, "excursions"));
  const auto& h = rows.front();
  const std::size_t m = column(h, "m"), phi = column(h, "plotting_position"), y = column(h, "reduced_variate");
  const std::size_t n = result["extremes"]["II"]["eta1"]["excursions"].size();
  ASSERT_EQ(rows.size(), 2 * n + 1);  // PWLG and II
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const double mm = std::strtod(rows[r][m].c_str(), nullptr);
    EXPECT_DOUBLE_EQ(std::strtod(rows[r][phi].c_str(), nullptr), mm / (n + 1.0));
    EXPECT_NEAR(std::strtod(rows[r][y].c_str(), nullptr), -std::log(-std::log(mm / (n + 1.0))), 1e-14);
  }
}

TEST(CsvExport, WindResponseTablesCarryTheAbsoluteMaximumAndEachCoordinatesConvergence) {
  const json& result = example_result("wind_response");
  const Rows extremes = parse_csv(*render_csv(result, "extremes"));
  const std::size_t rep = column(extremes.front(), "representation"), c = column(extremes.front(), "coordinate");
  const std::size_t abs_max = column(extremes.front(), "observed_abs_max");
  ASSERT_GT(extremes.size(), 1u);
  const json& first_band = result["bands"][0];
  for (std::size_t r = 1; r < extremes.size(); ++r) {
    if (std::strtod(extremes[r][0].c_str(), nullptr) != first_band["flight_time_s"].get<double>()) continue;
    EXPECT_EQ(std::strtod(extremes[r][abs_max].c_str(), nullptr),
              first_band["extremes"][extremes[r][rep]][extremes[r][c]]["observed_abs_max"].get<double>());
  }
  const Rows convergence = parse_csv(*render_csv(result, "convergence"));
  const std::size_t t = column(convergence.front(), "flight_time_s [s]"), name = column(convergence.front(), "coordinate");
  const std::size_t flag = column(convergence.front(), "converged");
  std::size_t expected_rows = 0;
  for (const json& band : result["bands"]) expected_rows += band["convergence"].size();
  ASSERT_EQ(convergence.size(), expected_rows + 1);
  for (std::size_t r = 1; r < convergence.size(); ++r) {
    for (const json& band : result["bands"]) {
      if (band["flight_time_s"].get<double>() != std::strtod(convergence[r][t].c_str(), nullptr)) continue;
      EXPECT_EQ(convergence[r][flag], band["convergence"][convergence[r][name]]["converged"].get<bool>() ? "true" : "false");
    }
  }
}

TEST(CsvExport, CoupledSweepGivesEveryCoordinateMaximumAColumn) {
  const json& result = example_result("gust_sweep_coupled");
  const Rows rows = parse_csv(*render_csv(result, "sweep"));
  ASSERT_EQ(rows.size(), result["rows"].size() + 1);
  EXPECT_EQ(rows.front()[0], "wavelength_m [m]");
  const std::size_t eta1 = column(rows.front(), "max PWLG eta1 [m]");
  const std::size_t phi = column(rows.front(), "max PP phi [rad]");
  const std::size_t lg = column(rows.front(), "wavelength_m [m]");
  for (std::size_t k = 0; k < result["rows"].size(); ++k) {
    const json& row = result["rows"][k];
    EXPECT_EQ(std::strtod(rows[k + 1][lg].c_str(), nullptr), row["wavelength_m"].get<double>());
    EXPECT_EQ(std::strtod(rows[k + 1][eta1].c_str(), nullptr), row["coordinates"]["PWLG"]["eta1"].get<double>());
    EXPECT_EQ(std::strtod(rows[k + 1][phi].c_str(), nullptr), row["coordinates"]["PP"]["phi"].get<double>());
  }
}

TEST(CsvExport, GustSweepAndFlutterTablesFollowTheirRows) {
  const json sweep = {{"kind", "gust_sweep"},
                      {"rows", {{{"wavelength_m", 100.0}, {"lb_over_lg", 1.1}, {"gust_frequency_hz", 4.0},
                                 {"max_generalized_force", 3.5}, {"max_response", 0.2}, {"at_resonance", true}}}}};
  const Rows s = parse_csv(*render_csv(sweep, "sweep"));
  EXPECT_EQ(s.front(), (std::vector<std::string>{"wavelength_m [m]", "lb_over_lg", "gust_frequency_hz [Hz]",
                                                 "max_generalized_force", "max_response", "at_resonance"}));
  EXPECT_EQ(s[1], (std::vector<std::string>{"100", "1.1", "4", "3.5", "0.2", "true"}));

  const json flutter = {{"kind", "flutter"},
                        {"branches", {{{"mode", 1}, {"points", {{{"speed", 200.0}, {"damping", -0.1}, {"frequency", 12.5}}}}}}},
                        {"flutter", {{{"mach", 1.5}, {"speed", 310.0}, {"frequency", 13.0}, {"reduced_frequency", 0.2}, {"mode", 1}}}}};
  EXPECT_EQ(csv_tables(flutter), (std::vector<std::string>{"branches", "flutter"}));
  const Rows b = parse_csv(*render_csv(flutter, "branches"));
  EXPECT_EQ(b.front(), (std::vector<std::string>{"branch", "mode", "speed", "damping", "frequency"}));
  EXPECT_EQ(b[1], (std::vector<std::string>{"0", "1", "200", "-0.1", "12.5"}));
  const Rows f = parse_csv(*render_csv(flutter, "flutter"));
  EXPECT_EQ(f[1][0], "1.5");
}

}  // namespace
}  // namespace aeroresp::api
