#pragma once
// Wind tables as text (docs/physics/winds.md "Measured winds"): CSV and
// radiosonde-style whitespace tables share one column vocabulary. A header names the columns;
// the altitude column and one of (speed + direction), (u + v) or (a component, "wind") are
// picked by name; units come from the name (altitude_ft, speed_kt, SKNT), a units row under a
// sounding's header, or the spec's altitude_unit / speed_unit, and must be known. Every error
// is a 422 at the text's JSON pointer whose detail starts "line L, column C (NAME): ...".

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/wind/wind_profile.hpp"
#include "core/wind/wind_units.hpp"

namespace aeroresp::api {

struct WindTextCell {
  std::string text;
  std::size_t line = 0;    // 1-based
  std::size_t column = 0;  // 1-based character position of the cell's first character
};

struct WindTextRow {
  std::size_t line = 0;
  std::vector<std::optional<WindTextCell>> cells;  // one per header column; nullopt: absent
};

struct WindTextTable {
  std::string where;                               // JSON pointer of the text, e.g. "/wind/csv"
  std::vector<WindTextCell> header;                // the column names as written
  std::vector<std::optional<WindTextCell>> units;  // a sounding's units row, per column; empty: none
  std::vector<WindTextRow> rows;
  bool skip_incomplete_rows = false;  // soundings list levels without wind; CSV rows must be whole
};

// CSV (RFC 4180 quoting, no line breaks inside a field): the header is the first line that is
// neither blank nor a '#' comment; every row has the header's number of fields.
WindTextTable read_wind_csv_text(std::string_view text, const std::string& where);

// Whitespace-separated columns: lines before the header (the first line naming a height column:
// HGHT, height, altitude, ...), blank lines, '#' comments and ruler lines (----, ====) are
// skipped; a line under the header with no number in it is its units row. A row with fewer
// fields than the header (blanks for missing values, as in fixed-width listings) has its fields
// assigned to the header column whose name ends at or after the field's end. Missing values:
// '-', '--', '/', '//', '///', 'M', 'NA', 'NaN', -9999, -99999, -8888; a level missing its
// height or wind is skipped.
WindTextTable read_wind_sounding_text(std::string_view text, const std::string& where);

// The spec's fields around the text.
struct WindTextOptions {
  std::optional<double> heading_deg;  // for (speed, direction) and (u, v) columns
  std::string heading_pointer;        // where heading_deg is (or would be) in the request
  std::optional<std::string> component;  // name of a component column's profile (default "W-E")
  double max_gap_m = wind::kDefaultMaxGapM;
  std::string max_gap_pointer;
  std::optional<wind::AltitudeUnit> altitude_unit;  // when the text does not say
  std::optional<wind::SpeedUnit> speed_unit;
};

// heading_deg, component, max_gap_m, altitude_unit and speed_unit of the spec object at
// `pointer`, checked (422 at the field); other fields are the caller's to check.
WindTextOptions wind_text_options(const nlohmann::json& spec, const std::string& pointer);

struct WindColumns {
  std::size_t altitude = 0;
  double metres_per_altitude_unit = 1.0;
  std::optional<std::size_t> speed, direction, u, v, wind, profile;
  double metres_per_second_per_speed_unit = 1.0;
};

// Picks the columns (speed + direction first, then u + v, then a component column) and their
// units. `profile` is looked for only when with_profile.
WindColumns find_wind_columns(const WindTextTable& table, const WindTextOptions& options, bool with_profile);

// The profile of the rows `row_indices` (indices into table.rows, in order). `context` starts
// every error detail (e.g. "profile 'jan-02' (index 1): "); it may be empty.
wind::WindProfile wind_profile_from_rows(const WindTextTable& table, const WindColumns& columns,
                                         std::span<const std::size_t> row_indices, const WindTextOptions& options,
                                         const std::string& context = "");

// "line L, column C (NAME): " for a cell of `table`.
std::string describe_cell(const WindTextTable& table, std::size_t column_index, const WindTextCell& cell);

// "m" / "ft" and "m/s" / "kt" / "ft/s" / "km/h" with their common spellings, case-blind; nullopt
// when unknown.
std::optional<wind::AltitudeUnit> parse_altitude_unit(std::string_view text);
std::optional<wind::SpeedUnit> parse_speed_unit(std::string_view text);

// The accepted spellings (lower case), and as a quoted list for error messages.
std::vector<std::string_view> altitude_unit_spellings();
std::vector<std::string_view> speed_unit_spellings();
std::string altitude_unit_choices();
std::string speed_unit_choices();

}  // namespace aeroresp::api
