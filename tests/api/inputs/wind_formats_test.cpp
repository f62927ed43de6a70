// Winds as measured data comes: speed and "from" direction, units on altitude
// and speed, radiosonde-style whitespace tables, CSV with named columns and multi-profile CSV.
// Every expected component below is computed by hand from w = -speed cos(direction - heading)
// (docs/physics/winds.md "Measured winds"), 1 kt = 1852/3600 m/s, 1 ft = 0.3048 m; every bad
// input is a 422 whose detail names the line and column.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/validation/problem.hpp"
#include "api/resources.hpp"
#include "api/validation/schema_validation.hpp"
#include "api/inputs/wind_json.hpp"
#include "api/inputs/wind_profile_set.hpp"
#include "api/inputs/wind_text.hpp"
#include "tests/api/problem_testing.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;
using testing::problem_from;

void expect_invalid_format(const json& spec, const std::string& pointer, const std::string& detail_part = "") {
  const Problem p = problem_from([&] { parse_wind(spec, "/wind"); });
  EXPECT_EQ(p.status, 422) << spec.dump();
  EXPECT_EQ(p.pointer, pointer) << p.detail;
  EXPECT_NE(p.detail.find(detail_part), std::string::npos) << "wanted '" << detail_part << "' in: " << p.detail;
}

void expect_winds(const wind::WindProfile& p, const std::vector<double>& altitude_m, const std::vector<double>& wind_mps) {
  ASSERT_EQ(p.altitudes_m().size(), altitude_m.size());
  for (std::size_t i = 0; i < altitude_m.size(); ++i) {
    EXPECT_NEAR(p.altitudes_m()[i], altitude_m[i], 1e-9) << i;
    EXPECT_NEAR(p.winds_mps()[i], wind_mps[i], 1e-9) << i;
  }
}

// --- JSON arrays -------------------------------------------------------------------------------

TEST(WindFormats, SpeedAndFromDirectionInJson) {
  // From 270 (west), 90 (east), 180 (south), 225 (south-west) at 10 m/s, seen at heading 90:
  // +10, -10, 0, +10 sin 45 = 7.0710678.
  const json spec = {{"altitude_m", {1000, 1100, 1200, 1300}}, {"speed", {10, 10, 10, 10}}, {"speed_unit", "m/s"},
                     {"direction_deg", {270, 90, 180, 225}}, {"heading_deg", 90}};
  const auto p = parse_wind(spec, "/wind");
  expect_winds(p, {1000, 1100, 1200, 1300}, {10.0, -10.0, 0.0, 7.0710678118654755});
  EXPECT_EQ(p.component(), "W-E");
  // At heading 0 (S-N) the south wind (from 180, toward the north) is +10.
  json north = spec;
  north["heading_deg"] = 0;
  expect_winds(parse_wind(north, "/wind"), {1000, 1100, 1200, 1300}, {0.0, 0.0, 10.0, 7.0710678118654755});
}

TEST(WindFormats, UnitsOnAltitudeAndSpeed) {
  // 1000 and 2000 ft = 304.8 and 609.6 m; 20 kt from the west = 10.288888... m/s toward +z.
  const json kt = {{"altitude", {1000, 2000}}, {"altitude_unit", "ft"}, {"speed", {20, 40}}, {"speed_unit", "kt"},
                   {"direction_deg", {270, 270}}, {"heading_deg", 90}};
  expect_winds(parse_wind(kt, "/wind"), {304.8, 609.6}, {10.288888888888889, 20.577777777777779});
  // A component table in ft/s against feet: 10 ft/s = 3.048 m/s.
  const json table = {{"altitude", {0, 1000}}, {"altitude_unit", "ft"}, {"wind", {10, -5}}, {"speed_unit", "ft/s"}};
  expect_winds(parse_wind(table, "/wind"), {0.0, 304.8}, {3.048, -1.524});
  // u/v in knots: u = 10 kt toward the east at heading 90 is 5.1444... m/s.
  const json uv = {{"altitude_m", {0, 100}}, {"u", {10, 0}}, {"v", {0, 10}}, {"speed_unit", "kt"}, {"heading_deg", 90}};
  expect_winds(parse_wind(uv, "/wind"), {0.0, 100.0}, {5.144444444444445, 0.0});
  // Units as people write them, case-blind: feet, knots, km/h (1 km/h = 1000/3600 m/s).
  const json spelt = {{"altitude", {1000, 2000}}, {"altitude_unit", "Feet"}, {"wind", {36, 72}}, {"speed_unit", "km/h"}};
  expect_winds(parse_wind(spelt, "/wind"), {304.8, 609.6}, {10.0, 20.0});
  const json knots = {{"altitude", {1000, 2000}}, {"altitude_unit", "feet"}, {"wind", {20, 40}}, {"speed_unit", "knots"}};
  expect_winds(parse_wind(knots, "/wind"), {304.8, 609.6}, {10.288888888888889, 20.577777777777779});
}

// No unit is assumed for an unsuffixed array: a profile in feet read as metres gave an eta1 8
// times too small with no other sign. The refusal is at the unit's own field and lists the
// spellings.
TEST(WindFormats, UnsuffixedArraysNeedTheirUnit) {
  expect_invalid_format(json{{"altitude", {3000, 62000}}, {"wind_mps", {1, 2}}}, "/wind/altitude_unit", "\"feet\"");
  expect_invalid_format(json{{"altitude", {3000, 62000}}, {"wind_mps", {1, 2}}}, "/wind/altitude_unit", "required");
  expect_invalid_format(json{{"altitude_m", {0, 100}}, {"wind", {1, 2}}}, "/wind/speed_unit", "\"knots\"");
  expect_invalid_format(json{{"altitude_m", {0, 100}}, {"u", {1, 2}}, {"v", {1, 2}}, {"heading_deg", 90}}, "/wind/speed_unit",
                        "required with 'u'");
  expect_invalid_format(json{{"altitude_m", {0, 100}}, {"speed", {1, 2}}, {"direction_deg", {0, 0}}, {"heading_deg", 90}},
                        "/wind/speed_unit", "required with 'speed'");
  expect_invalid_format(json{{"altitude", {0, 100}}, {"altitude_unit", "km"}, {"wind_mps", {1, 2}}}, "/wind/altitude_unit",
                        "\"ft\"");
  // The schema says the same, at the same field, once.
  for (const json& spec : {json{{"altitude", {3000, 62000}}, {"wind_mps", {1, 2}}},
                           json{{"altitude_m", {0, 100}}, {"speed", {1, 2}}, {"direction_deg", {0, 0}}, {"heading_deg", 90}}}) {
    const Problem p = problem_from([&] { validate_against_schema(spec, "schemas/wind.schema.json"); });
    EXPECT_EQ(p.status, 422);
    const std::string field = spec.contains("speed") ? "/speed_unit" : "/altitude_unit";
    EXPECT_EQ(p.pointer, field) << p.detail;
    EXPECT_NE(p.detail.find("is required with"), std::string::npos) << p.detail;
    EXPECT_NE(p.detail.find(spec.contains("speed") ? "\"km/h\"" : "\"feet\""), std::string::npos) << p.detail;
    EXPECT_EQ(p.detail.find("Also"), std::string::npos) << p.detail;
  }
}

// The schema's enums and the parser accept the same spellings.
TEST(WindFormats, SchemaAndParserAgreeOnUnitSpellings) {
  const json schema = json::parse(*resource("schemas/wind.schema.json"));
  std::vector<std::string> altitude, speed;
  for (const auto s : altitude_unit_spellings()) altitude.emplace_back(s);
  for (const auto s : speed_unit_spellings()) speed.emplace_back(s);
  EXPECT_EQ(schema.at("definitions").at("altitude_unit").at("enum").get<std::vector<std::string>>(), altitude);
  EXPECT_EQ(schema.at("definitions").at("speed_unit").at("enum").get<std::vector<std::string>>(), speed);
  for (const auto& s : altitude) EXPECT_TRUE(parse_altitude_unit(s).has_value()) << s;
  for (const auto& s : speed) EXPECT_TRUE(parse_speed_unit(s).has_value()) << s;
}

TEST(WindFormats, JsonErrorsPointAtTheElement) {
  const json base = {{"altitude_m", {0, 100, 200}}, {"speed", {1, 2, 3}}, {"speed_unit", "m/s"},
                     {"direction_deg", {0, 90, 180}}, {"heading_deg", 90}};
  json bad = base;
  bad["speed"][1] = -2;
  expect_invalid_format(bad, "/wind/speed/1", "speed");
  bad = base;
  bad["direction_deg"][2] = 400;
  expect_invalid_format(bad, "/wind/direction_deg/2", "0..360");
  bad = base;
  bad.erase("heading_deg");
  expect_invalid_format(bad, "/wind/heading_deg", "missing");
  bad = base;
  bad["speed_unit"] = "mph";
  expect_invalid_format(bad, "/wind/speed_unit", "kt");
  bad = {{"altitude", {0, 1000, 900}}, {"altitude_unit", "ft"}, {"wind", {1, 2, 3}}, {"speed_unit", "kt"}};
  expect_invalid_format(bad, "/wind/altitude/2");
  bad = {{"altitude_m", {0, 100}}, {"altitude_unit", "ft"}, {"wind_mps", {1, 2}}};
  expect_invalid_format(bad, "/wind/altitude_unit", "metres");
  bad = {{"altitude_m", {0, 100}}, {"wind_mps", {1, 2}}, {"speed_unit", "kt"}};
  expect_invalid_format(bad, "/wind/speed_unit", "m/s already");
  bad = base;
  bad.erase("speed_unit");
  bad["speed_mps"] = bad["speed"];
  bad.erase("speed");
  expect_invalid_format(bad, "/wind/speed_mps", "unknown field");
}

// --- CSV with named columns ----------------------------------------------------------------------

TEST(WindFormats, CsvColumnsCarryTheirUnits) {
  // The same three levels as speed/direction in knots against feet, and as u/v in m/s.
  const json sd = {{"csv", "altitude_ft,speed_kt,direction_deg,temp_c\n1000,20,270,5\n2000,20,90,4\n3000,20,180,3\n"},
                   {"heading_deg", 90}};
  expect_winds(parse_wind(sd, "/wind"), {304.8, 609.6, 914.4}, {10.288888888888889, -10.288888888888889, 0.0});
  const json uv = {{"csv", "altitude_m,u_mps,v_mps\n0,3,4\n100,-3,4\n"}, {"heading_deg", 0}};
  expect_winds(parse_wind(uv, "/wind"), {0.0, 100.0}, {4.0, 4.0});
  // Unitless names take the spec's units.
  const json named = {{"csv", "height,wind\n0,10\n500,20\n"}, {"altitude_unit", "ft"}, {"speed_unit", "kt"}};
  expect_winds(parse_wind(named, "/wind"), {0.0, 152.4}, {5.144444444444445, 10.28888888888889});
}

TEST(WindFormats, CsvErrorsNameLineAndColumn) {
  const std::string head = "altitude_ft,speed_kt,direction_deg\n1000,20,270\n";
  expect_invalid_format(json{{"csv", head + "1100,2O,270\n"}, {"heading_deg", 90}}, "/wind/csv",
                 "line 3, column 6 (speed_kt): expected a number, got '2O'");
  expect_invalid_format(json{{"csv", head + "1100,20,-5\n"}, {"heading_deg", 90}}, "/wind/csv",
                 "line 3, column 9 (direction_deg)");
  expect_invalid_format(json{{"csv", head + "1100,20,\n"}, {"heading_deg", 90}}, "/wind/csv", "line 3 (direction_deg): the value is missing");
  expect_invalid_format(json{{"csv", head + "1100,20,270\n"}}, "/wind/heading_deg", "required");
  expect_invalid_format(json{{"csv", "height,speed,direction\n0,1,2\n"}, {"heading_deg", 90}}, "/wind/csv",
                 "line 1, column 1 (height): the altitude unit is not given");
  expect_invalid_format(json{{"csv", "altitude_m,speed_mph,direction_deg\n0,1,2\n"}, {"heading_deg", 90}}, "/wind/csv",
                 "column 12 (speed_mph): unknown speed unit 'mph'");
  expect_invalid_format(json{{"csv", "altitude_m,speed_kt\n0,1\n"}, {"heading_deg", 90}}, "/wind/csv", "direction column");
  expect_invalid_format(json{{"csv", "altitude_m,wind_mps\n0,1\n1,2\n"}, {"heading_deg", 90}}, "/wind/heading_deg",
                 "already a component");
  expect_invalid_format(json{{"csv", "altitude_m,wind_mps\n\"0,1\n"}}, "/wind/csv", "line 2, column 1: a quoted field");
}

// --- radiosonde-style tables ---------------------------------------------------------------------

// A University of Wyoming style listing: title, rulers, a units row, a level without wind given
// only as pressure and height (blank fields), and fixed 7-character columns.
const std::string kWyoming =
    "72520 PIT Pittsburgh Observations at 12Z 01 Jan 2020\n"
    "-----------------------------------------------------------------------------\n"
    "   PRES   HGHT   TEMP   DWPT   RELH   MIXR   DRCT   SKNT   THTA   THTE   THTV\n"
    "    hPa     m      C      C      %    g/kg    deg   knot     K      K      K \n"
    "-----------------------------------------------------------------------------\n"
    " 1000.0    104                                                               \n"
    "  978.0    360    4.2    1.2     81   4.23    235      8  279.1  291.0  279.8\n"
    "  925.0    789    1.0   -1.1     86   3.61    250     23  280.2  290.4  280.8\n"
    "  900.0   1010   -1.0   -3.0     80   3.10\n"
    "  850.0   1486   -3.9   -5.2     91   2.95    270     35  282.2  290.7  282.7\n";

TEST(WindFormats, RadiosondeTable) {
  const json spec = {{"sounding", kWyoming}, {"heading_deg", 90}, {"max_gap_m", 1000}};
  // w = -s cos(d - 90), s = SKNT * 1852/3600:
  //   235 deg, 8 kt:   -4.1155556 cos(145 deg) = 3.3712657
  //   250 deg, 23 kt: -11.8322222 cos(160 deg) = 11.1186519
  //   270 deg, 35 kt: 18.0055556
  // The 1000 hPa level (no wind) and the 900 hPa level (no DRCT/SKNT) are skipped.
  expect_winds(parse_wind(spec, "/wind"), {360.0, 789.0, 1486.0}, {3.3712657467182514, 11.118651909721265, 18.005555555555556});
}

TEST(WindFormats, PlainWhitespaceTableWithUnitsInTheNames) {
  const json spec = {{"sounding", "# balloon 3\nheight_ft  direction_deg  speed_fts\n0  200  30\n1000  200  30\n"},
                     {"heading_deg", 0}};
  // From 200 deg at 30 ft/s, heading 0: -9.144 cos(200 deg) = 8.5925493.
  expect_winds(parse_wind(spec, "/wind"), {0.0, 304.8}, {8.592549324466347, 8.592549324466347});
  // -9999 marks a missing value; that level is skipped.
  const json missing = {{"sounding", "HGHT DRCT SPED\nm deg m/s\n0 270 5\n100 -9999 6\n200 270 7\n"}, {"heading_deg", 90}};
  expect_winds(parse_wind(missing, "/wind"), {0.0, 200.0}, {5.0, 7.0});
}

TEST(WindFormats, RadiosondeErrorsNameLineAndColumn) {
  std::string bad_number = kWyoming;
  bad_number.replace(bad_number.find("    250 "), 8, "    2S0 ");
  expect_invalid_format(json{{"sounding", bad_number}, {"heading_deg", 90}, {"max_gap_m", 1000}}, "/wind/sounding",
                 "line 8, column 47 (DRCT): expected a number, got '2S0'");
  // The units row says m, the spec says ft.
  expect_invalid_format(json{{"sounding", kWyoming}, {"heading_deg", 90}, {"altitude_unit", "ft"}}, "/wind/sounding",
                 "line 3, column 11 (HGHT): the text gives altitudes in 'm'");
  // The default 500 m gap rule still holds: 789 -> 1486 m is a hole in the data.
  expect_invalid_format(json{{"sounding", kWyoming}, {"heading_deg", 90}}, "/wind/sounding", "line 10, column 11 (HGHT)");
  expect_invalid_format(json{{"sounding", "height direction speed\n0 1 2\n"}, {"heading_deg", 90}}, "/wind/sounding",
                 "line 1, column 1 (height): the altitude unit is not given");
  expect_invalid_format(json{{"sounding", "PRES TEMP\n1000 5\n"}, {"heading_deg", 90}}, "/wind/sounding", "no header line");
  expect_invalid_format(json{{"sounding", "   HGHT   DRCT   SKNT\n      m    deg   knot\n      0    270\n   100  270  5 6\n"},
                      {"heading_deg", 90}},
                 "/wind/sounding", "line 4: 4 fields");
  expect_invalid_format(json{{"sounding", "   HGHT   DRCT   SKNT\n      m    deg   knot\n      0                5\n"},
                      {"heading_deg", 90}},
                 "/wind/sounding", "line 3, column 24: cannot tell which header column '5'");
}

// --- many profiles in one CSV ----------------------------------------------------------------------

TEST(WindProfileSet, ProfilesKeyedByIdInFileOrder) {
  const json spec = {{"csv", "profile,altitude_m,wind_mps\n"
                             "jan-02,0,1\n"
                             "jan-02,100,2\n"
                             "\"jan 01, night\",0,5\n"
                             "jan-02,200,3\n"
                             "\"jan 01, night\",100,6\n"}};
  const auto set = parse_wind_profile_set(spec, "/winds");
  ASSERT_EQ(set.size(), 2u);
  EXPECT_EQ(set[0].id, "jan-02");
  expect_winds(set[0].profile, {0, 100, 200}, {1, 2, 3});
  EXPECT_EQ(set[0].first_line, 2u);
  EXPECT_EQ(set[1].id, "jan 01, night");
  expect_winds(set[1].profile, {0, 100}, {5, 6});
  EXPECT_EQ(set[1].first_line, 4u);
}

TEST(WindProfileSet, SpeedDirectionInKnots) {
  const json spec = {{"csv", "profile,altitude_ft,direction_deg,speed_kt\na,0,270,20\na,1000,90,20\nb,0,0,10\nb,1000,180,10\n"},
                     {"heading_deg", 90}};
  const auto set = parse_wind_profile_set(spec, "/winds");
  ASSERT_EQ(set.size(), 2u);
  expect_winds(set[0].profile, {0.0, 304.8}, {10.288888888888889, -10.288888888888889});
  expect_winds(set[1].profile, {0.0, 304.8}, {0.0, 0.0});
}

// A profile set's unitless columns take the spec's units, as people spell them; without them the
// set is refused, never read as metres and m/s.
TEST(WindProfileSet, UnitlessColumnsNeedTheSpecsUnits) {
  const std::string text = "profile,height,wind\na,0,20\na,1000,40\n";
  const auto set = parse_wind_profile_set(json{{"csv", text}, {"altitude_unit", "feet"}, {"speed_unit", "knots"}}, "/winds");
  ASSERT_EQ(set.size(), 1u);
  expect_winds(set[0].profile, {0.0, 304.8}, {10.288888888888889, 20.577777777777779});
  Problem p = problem_from([&] { parse_wind_profile_set(json{{"csv", text}, {"speed_unit", "kt"}}, "/winds"); });
  EXPECT_EQ(p.pointer, "/winds/csv");
  EXPECT_NE(p.detail.find("the altitude unit is not given"), std::string::npos) << p.detail;
  p = problem_from([&] { parse_wind_profile_set(json{{"csv", text}, {"altitude_unit", "ft"}}, "/winds"); });
  EXPECT_NE(p.detail.find("the speed unit is not given"), std::string::npos) << p.detail;
  p = problem_from([&] { parse_wind_profile_set(json{{"csv", text}, {"altitude_unit", "yards"}}, "/winds"); });
  EXPECT_EQ(p.pointer, "/winds/altitude_unit");
  EXPECT_NE(p.detail.find("\"feet\""), std::string::npos) << p.detail;
}

TEST(WindProfileSet, ErrorsNameTheProfileLineAndColumn) {
  const auto problem = [](const json& spec) { return problem_from([&] { parse_wind_profile_set(spec, "/winds"); }); };
  Problem p = problem({{"csv", "profile,altitude_m,wind_mps\na,0,1\na,100,2\nb,0,1\nb,100,x\n"}});
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/winds/csv");
  EXPECT_NE(p.detail.find("profile 'b' (index 1): line 5, column 7 (wind_mps): expected a number, got 'x'"), std::string::npos)
      << p.detail;
  p = problem({{"csv", "profile,altitude_m,wind_mps\na,0,1\na,100,2\nb,0,1\n"}});
  EXPECT_NE(p.detail.find("profile 'b' (index 1): at least two data rows"), std::string::npos) << p.detail;
  p = problem({{"csv", "profile,altitude_m,wind_mps\na,0,1\na,-100,2\n"}});
  EXPECT_NE(p.detail.find("profile 'a' (index 0): line 3, column 3 (altitude_m)"), std::string::npos) << p.detail;
  p = problem({{"csv", "altitude_m,wind_mps\n0,1\n"}});
  EXPECT_NE(p.detail.find("no 'profile' column"), std::string::npos) << p.detail;
  p = problem({{"csv", "profile,altitude_m,wind_mps\n,0,1\n"}});
  EXPECT_NE(p.detail.find("line 2, column 1 (profile): the profile id is empty"), std::string::npos) << p.detail;
  p = problem({{"csv", "profile,altitude_m,wind_mps\na,0,1\n"}, {"heading", 90}});
  EXPECT_EQ(p.pointer, "/winds/heading");
}

// --- schema ----------------------------------------------------------------------------------------

TEST(WindFormats, SchemaAcceptsTheNewForms) {
  const auto valid = [](const json& spec) { validate_against_schema(spec, "schemas/wind.schema.json"); };
  EXPECT_NO_THROW(valid(json{{"altitude_m", {0, 25}}, {"speed", {1, 2}}, {"speed_unit", "m/s"}, {"direction_deg", {0, 0}},
                             {"heading_deg", 90}}));
  EXPECT_NO_THROW(valid(json{{"altitude", {0, 25}}, {"altitude_unit", "ft"}, {"speed", {1, 2}}, {"speed_unit", "kt"},
                             {"direction_deg", {0, 0}}, {"heading_deg", 90}}));
  EXPECT_NO_THROW(valid(json{{"altitude", {0, 25}}, {"altitude_unit", "ft"}, {"wind", {1, 2}}, {"speed_unit", "ft/s"}}));
  EXPECT_NO_THROW(valid(json{{"altitude_m", {0, 25}}, {"u", {1, 2}}, {"v", {1, 2}}, {"speed_unit", "kt"}, {"heading_deg", 0}}));
  EXPECT_NO_THROW(valid(json{{"sounding", kWyoming}, {"heading_deg", 90}, {"max_gap_m", 1000}}));
  EXPECT_NO_THROW(valid(json{{"csv", "altitude_ft,speed_kt,direction_deg\n0,1,2\n"}, {"heading_deg", 90}}));
  // Through a job's schema, which refers to wind.schema.json.
  const json job = {{"kind", "wind_response"}, {"vehicle", "saturn-c5-like"}, {"flight_times_s", {70}},
                    {"aero", {"PWLG"}}, {"wind", {{"sounding", kWyoming}, {"heading_deg", 90}, {"max_gap_m", 1000}}}};
  EXPECT_NO_THROW(validate_against_schema(job, "schemas/wind_response.job.schema.json"));
  const auto rejected = [](const json& spec) {
    return problem_from([&] { validate_against_schema(spec, "schemas/wind.schema.json"); }).status;
  };
  EXPECT_EQ(rejected(json{{"altitude_m", {0, 25}}, {"speed", {1, 2}}, {"speed_unit", "kt"}, {"direction_deg", {0, 0}}}),
            422);  // no heading
  EXPECT_EQ(rejected(json{{"altitude", {0, 25}}, {"altitude_unit", "yd"}, {"wind", {1, 2}}}), 422);
  EXPECT_EQ(rejected(json{{"sounding", "x"}, {"speed_unit", "mph"}}), 422);
}

}  // namespace
}  // namespace aeroresp::api
