#pragma once
// Mistakes a user makes in a job, each with the one field a good error names and words the error
// must (and must not) contain. Shared by the HTTP tests (tests/server/http/http_input_errors_test.cpp)
// and the CLI tests (tests/api/cli_test.cpp): both must give the same problem.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace aeroresp::testing {

struct InputErrorCase {
  std::string name;
  nlohmann::json job;
  std::string pointer;
  std::vector<std::string> says;      // each must be in the detail
  std::vector<std::string> not_says;  // none may be in the detail
};

inline nlohmann::json wind_job_with(const nlohmann::json& wind) {
  return {{"kind", "wind_response"}, {"vehicle", "saturn-c5-like"}, {"flight_times_s", {70}},
          {"aero", {"PWLG"}},        {"coordinates", {"eta1"}},       {"wind", wind}};
}

// A measured profile in feet and knots, 3,000 to 62,000 ft every 250 ft, with a jet near
// 40,000 ft: as a user would paste it from a listing. Read as metres, it would pass every check
// (250 m steps are within the 500 m gap rule) and be a profile 3.3 times too high.
inline nlohmann::json feet_and_knots_profile() {
  nlohmann::json altitude = nlohmann::json::array(), speed = nlohmann::json::array();
  for (int ft = 3000; ft <= 62000; ft += 250) {
    const double x = (ft - 40000) / 12000.0;
    altitude.push_back(ft);
    speed.push_back(10.0 + 80.0 / (1.0 + x * x));
  }
  return {{"altitude", altitude}, {"wind", speed}};
}

// 8,000 to 14,500 m every 500 m (the 70 s band's window) and as many values: a wind that would
// run if its unit were assumed.
inline nlohmann::json window_altitudes_m() {
  nlohmann::json out = nlohmann::json::array();
  for (int h = 8000; h <= 14500; h += 500) out.push_back(h);
  return out;
}

inline nlohmann::json window_values(double first) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < window_altitudes_m().size(); ++i) out.push_back(first + static_cast<double>(i));
  return out;
}

inline std::vector<InputErrorCase> input_error_cases() {
  using nlohmann::json;
  const json h = window_altitudes_m(), w = window_values(10.0), d = window_values(260.0);
  std::vector<InputErrorCase> cases;
  // Units: never assumed, refused at the unit's own field with the accepted spellings.
  nlohmann::json in_feet = feet_and_knots_profile();
  in_feet["wind_mps"] = in_feet["wind"];
  in_feet.erase("wind");
  cases.push_back({"AltitudeWithoutUnit", wind_job_with(in_feet),
                   "/wind/altitude_unit",
                   {"'altitude_unit' is required with 'altitude'", "\"ft\"", "\"feet\"", "\"m\""},
                   {"wind_mps'", "u_mps", "heading_deg"}});
  cases.push_back({"WindWithoutSpeedUnit", wind_job_with({{"altitude_m", h}, {"wind", w}}),
                   "/wind/speed_unit",
                   {"'speed_unit' is required with 'wind'", "\"kt\"", "\"knots\"", "\"m/s\"", "\"km/h\""},
                   {"wind_mps", "u_mps"}});
  cases.push_back({"SpeedWithoutUnit",
                   wind_job_with({{"altitude_m", h}, {"speed", w}, {"direction_deg", d}, {"heading_deg", 90}}),
                   "/wind/speed_unit", {"'speed_unit' is required with 'speed'", "\"kt\""}, {"wind_mps", "u_mps"}});
  cases.push_back({"UnknownSpeedUnit",
                   wind_job_with({{"altitude_m", h}, {"wind", w}, {"speed_unit", "mph"}}),
                   "/wind/speed_unit", {"must be one of", "\"knots\"", "\"m/s\"", "\"mps\""},
                   {"wind_mps", "u_mps", "missing", "did you mean"}});
  cases.push_back({"UnknownAltitudeUnit",
                   wind_job_with({{"altitude", {3000, 4000}}, {"altitude_unit", "yards"}, {"wind_mps", {10, 20}}}),
                   "/wind/altitude_unit", {"must be one of", "\"feet\"", "\"ft\""}, {"wind_mps'", "missing"}});
  // A oneOf of wind forms: only the form the keys show is reported.
  cases.push_back({"SpeedDirectionWithoutHeading",
                   wind_job_with({{"altitude_m", h}, {"speed", w}, {"speed_unit", "kt"}, {"direction_deg", d}}),
                   "/wind/heading_deg", {"missing required property 'heading_deg'", "a number"},
                   {"wind_mps", "u_mps", "csv", "builder"}});
  cases.push_back({"MisspeltWindField", wind_job_with({{"altitude_m", h}, {"wind_mp", w}}),
                   "/wind/wind_mp", {"unknown property 'wind_mp'", "did you mean 'wind_mps'?"},
                   {"u_mps", "missing"}});
  // Types by name, bounds without blaming fields that were right, names by their nearest spelling.
  cases.push_back({"ScalarWhereAnArrayIsWanted",
                   {{"kind", "flutter"},
                    {"model", {{"typical_section", {{"a", -0.4}, {"x_alpha", 0.2}, {"r_alpha", 0.5}, {"mu", 10}, {"sigma", 0.5}}}}},
                    {"mach", 0.8},
                    {"speed", {{"from", 0.5}, {"to", 4.0}, {"count", 8}}}},
                   "/mach", {"expected an array of numbers, got a number"}, {"type constraint", "not permitted"}});
  cases.push_back({"NegativeSigma",
                   {{"kind", "turbulence_response"},
                    {"vehicle", "saturn-c5-like"},
                    {"flight_times_s", {70}},
                    {"spectrum", {{"sigma_mps", -1.0}, {"scale_m", 300}}},
                    {"frequency_hz", {{"from", 0.01}, {"to", 20}}}},
                   "/spectrum/sigma_mps", {"must be at least"}, {"frequency_hz", "object"}});
  cases.push_back({"MisspeltTopLevelField",
                   {{"kind", "wind_response"}, {"vehicle", "saturn-c5-like"}, {"flight_time_s", {70}},
                    {"wind", "profile-1-like"}},
                   "/flight_time_s", {"unknown property 'flight_time_s'", "did you mean 'flight_times_s'?"},
                   {"missing"}});
  return cases;
}

}  // namespace aeroresp::testing
