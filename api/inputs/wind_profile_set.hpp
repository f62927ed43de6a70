#pragma once
// Many wind profiles in one CSV, keyed by a `profile` column (how measured profile sets are
// usually exchanged, used by the wind_ensemble job kind):
//
//   {"csv": "profile,altitude_m,wind_mps\njan-01,1000,3.2\njan-01,1025,3.4\njan-02,1000,1.0\n...",
//    "heading_deg": 90, "component": "W-E", "max_gap_m": 500, "altitude_unit": ..., "speed_unit": ...}
//
// The other columns are those of a single CSV wind (api/inputs/wind_text.hpp: altitude_m/altitude_ft,
// wind_mps/_kt/_fts, u/v, speed/direction with heading_deg). Rows of a profile need not be
// adjacent: profiles are listed in the order their ids first appear, each row keeps its order.
// Errors are 422 at "<pointer>/csv" whose detail names the profile, its index, the line and
// the column ("profile 'jan-02' (index 1): line 7, column 6 (wind_mps): ...").

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/inputs/wind_text.hpp"
#include "core/wind/wind_profile.hpp"

namespace aeroresp::api {

struct NamedWindProfile {
  std::string id;
  wind::WindProfile profile;
  std::size_t first_line = 0;  // where the profile's first row is in the text
};

// The JSON form above at `pointer` (e.g. "/winds").
std::vector<NamedWindProfile> parse_wind_profile_set(const nlohmann::json& spec, const std::string& pointer);

// The text alone; `where` is the text's JSON pointer for errors.
std::vector<NamedWindProfile> read_wind_profile_set_csv(std::string_view csv, const WindTextOptions& options,
                                                        const std::string& where);

}  // namespace aeroresp::api
