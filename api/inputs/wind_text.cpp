#include "api/inputs/wind_text.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "api/inputs/field_reader.hpp"
#include "api/validation/problem.hpp"
#include "core/wind/wind_direction.hpp"

namespace aeroresp::api {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// The lines of `text` (LF or CRLF), numbered from 1.
template <typename Visit>
void for_each_line(std::string_view text, Visit&& visit) {
  std::size_t number = 0;
  for (std::size_t begin = 0; begin <= text.size();) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    std::string_view line = text.substr(begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    begin = end + 1;
    visit(line, ++number);
  }
}

std::string_view trim(std::string_view s) {
  std::size_t first = 0;
  while (first < s.size() && is_blank(s[first])) ++first;
  std::size_t last = s.size();
  while (last > first && is_blank(s[last - 1])) --last;
  return s.substr(first, last - first);
}

bool skippable(std::string_view line) {
  const std::string_view t = trim(line);
  return t.empty() || t.front() == '#';
}

bool is_ruler(std::string_view line) {
  const std::string_view t = trim(line);
  return !t.empty() && std::all_of(t.begin(), t.end(), [](char c) { return c == '-' || c == '=' || c == '_' || is_blank(c); });
}

// Whitespace-separated fields with their 1-based start and one-past-end columns.
struct Field {
  std::string text;
  std::size_t start, end;
};

std::vector<Field> split_whitespace(std::string_view line) {
  std::vector<Field> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    if (i >= line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    fields.push_back({std::string(line.substr(start, i - start)), start + 1, i + 1});
  }
  return fields;
}

// RFC 4180 fields of one line (quotes, "" inside quotes), trimmed when unquoted.
std::vector<Field> split_csv(std::string_view line, std::size_t line_number, const std::string& where) {
  std::vector<Field> fields;
  std::size_t i = 0;
  while (true) {
    const std::size_t field_begin = i;
    while (i < line.size() && is_blank(line[i])) ++i;
    std::string value;
    std::size_t start = i + 1;
    if (i < line.size() && line[i] == '"') {
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            value += '"';
            i += 2;
            continue;
          }
          closed = true;
          ++i;
          break;
        }
        value += line[i++];
      }
      if (!closed) {
        invalid_value(where, "line " + std::to_string(line_number) + ", column " + std::to_string(start) +
                           ": a quoted field is not closed on its line");
      }
      while (i < line.size() && is_blank(line[i])) ++i;
      if (i < line.size() && line[i] != ',') {
        invalid_value(where, "line " + std::to_string(line_number) + ", column " + std::to_string(i + 1) +
                           ": unexpected text after a quoted field");
      }
    } else {
      const std::size_t comma = std::min(line.find(',', i), line.size());
      const std::string_view raw = trim(line.substr(field_begin, comma - field_begin));
      start = raw.empty() ? field_begin + 1 : static_cast<std::size_t>(raw.data() - line.data()) + 1;
      value = std::string(raw);
      i = comma;
    }
    fields.push_back({std::move(value), start, i + 1});
    if (i >= line.size()) break;
    ++i;  // the comma
  }
  return fields;
}

std::optional<WindTextCell> cell(const Field& f, std::size_t line) {
  return WindTextCell{f.text, line, f.start};
}

bool parse_number(std::string_view text, double& out) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size();
}

bool is_missing_marker(std::string_view text) {
  static constexpr std::string_view kMarkers[] = {"-", "--", "/", "//", "///", "////", "M", "NA", "NaN", "nan", "N/A"};
  if (std::find(std::begin(kMarkers), std::end(kMarkers), text) != std::end(kMarkers)) return true;
  double v = 0.0;
  return parse_number(text, v) && (v == -9999.0 || v == -99999.0 || v == -8888.0);
}

// --- the column vocabulary -------------------------------------------------------------------

enum class Role { None, Altitude, Speed, Direction, U, V, Wind, Profile };

struct ColumnName {
  Role role = Role::None;
  std::optional<std::string> unit;  // from a suffix (altitude_ft), brackets (height[ft]) or implied (SKNT)
};

Role role_of(const std::string& base) {
  static const std::pair<std::string_view, Role> kNames[] = {
      {"altitude", Role::Altitude}, {"alt", Role::Altitude},       {"height", Role::Altitude},
      {"hght", Role::Altitude},     {"hgt", Role::Altitude},       {"z", Role::Altitude},
      {"gph", Role::Altitude},      {"geopotential_height", Role::Altitude},
      {"speed", Role::Speed},       {"wspd", Role::Speed},         {"ff", Role::Speed},
      {"wind_speed", Role::Speed},  {"sknt", Role::Speed},         {"sped", Role::Speed},
      {"direction", Role::Direction}, {"drct", Role::Direction},   {"dir", Role::Direction},
      {"wdir", Role::Direction},    {"dd", Role::Direction},       {"wind_direction", Role::Direction},
      {"u", Role::U},               {"uwnd", Role::U},             {"v", Role::V},
      {"vwnd", Role::V},            {"wind", Role::Wind},          {"profile", Role::Profile},
  };
  for (const auto& [name, role] : kNames) {
    if (base == name) return role;
  }
  return Role::None;
}

ColumnName classify(std::string_view written) {
  std::string name = lower(written);
  std::optional<std::string> unit;
  // height[ft], height(ft)
  if (const auto open = name.find_first_of("[("); open != std::string::npos && open > 0 &&
                                                    (name.back() == ']' || name.back() == ')')) {
    unit = name.substr(open + 1, name.size() - open - 2);
    name = name.substr(0, open);
  }
  Role role = role_of(name);
  if (role == Role::None && !unit) {
    // altitude_ft, speed_kt, direction_deg, wind_mps
    if (const auto underscore = name.rfind('_'); underscore != std::string::npos) {
      const Role base = role_of(name.substr(0, underscore));
      if (base != Role::None && base != Role::Profile) {
        role = base;
        unit = name.substr(underscore + 1);
      }
    }
  }
  // Names that imply their unit (University of Wyoming listings: SKNT knots, SPED m/s).
  if (!unit && name == "sknt") unit = "kt";
  if (!unit && name == "sped") unit = "m/s";
  return {role, unit};
}

const char* role_name(Role role) {
  switch (role) {
    case Role::Altitude: return "altitude";
    case Role::Speed: return "speed";
    case Role::Direction: return "direction";
    case Role::U: return "u";
    case Role::V: return "v";
    case Role::Wind: return "wind";
    case Role::Profile: return "profile";
    case Role::None: break;
  }
  return "other";
}

}  // namespace

namespace {

struct AltitudeSpelling {
  std::string_view text;
  wind::AltitudeUnit unit;
};
struct SpeedSpelling {
  std::string_view text;
  wind::SpeedUnit unit;
};

// Every accepted spelling, lower case; the enums of schemas/wind.schema.json list the same
// (tests/api/inputs/wind_formats_test.cpp checks that they agree).
constexpr AltitudeSpelling kAltitudeSpellings[] = {
    {"m", wind::AltitudeUnit::metre},      {"metre", wind::AltitudeUnit::metre},  {"metres", wind::AltitudeUnit::metre},
    {"meter", wind::AltitudeUnit::metre},  {"meters", wind::AltitudeUnit::metre}, {"gpm", wind::AltitudeUnit::metre},
    {"ft", wind::AltitudeUnit::foot},      {"foot", wind::AltitudeUnit::foot},    {"feet", wind::AltitudeUnit::foot},
};
constexpr SpeedSpelling kSpeedSpellings[] = {
    {"m/s", wind::SpeedUnit::metre_per_second},   {"mps", wind::SpeedUnit::metre_per_second},
    {"ms-1", wind::SpeedUnit::metre_per_second},  {"m s-1", wind::SpeedUnit::metre_per_second},
    {"kt", wind::SpeedUnit::knot},                {"kts", wind::SpeedUnit::knot},
    {"knot", wind::SpeedUnit::knot},              {"knots", wind::SpeedUnit::knot},
    {"ft/s", wind::SpeedUnit::foot_per_second},   {"fts", wind::SpeedUnit::foot_per_second},
    {"fps", wind::SpeedUnit::foot_per_second},    {"km/h", wind::SpeedUnit::kilometre_per_hour},
    {"kmh", wind::SpeedUnit::kilometre_per_hour}, {"kph", wind::SpeedUnit::kilometre_per_hour},
};

template <typename Spellings>
std::vector<std::string_view> spelling_texts(const Spellings& spellings) {
  std::vector<std::string_view> out;
  for (const auto& s : spellings) out.push_back(s.text);
  return out;
}

template <typename Spellings>
std::string spelling_list(const Spellings& spellings) {
  std::string out;
  for (const auto& s : spellings) {
    out += out.empty() ? "\"" : ", \"";
    out += s.text;
    out += '"';
  }
  return out;
}

}  // namespace

std::optional<wind::AltitudeUnit> parse_altitude_unit(std::string_view text) {
  const std::string u = lower(trim(text));
  for (const auto& s : kAltitudeSpellings) {
    if (u == s.text) return s.unit;
  }
  return std::nullopt;
}

std::optional<wind::SpeedUnit> parse_speed_unit(std::string_view text) {
  const std::string u = lower(trim(text));
  for (const auto& s : kSpeedSpellings) {
    if (u == s.text) return s.unit;
  }
  return std::nullopt;
}

std::vector<std::string_view> altitude_unit_spellings() { return spelling_texts(kAltitudeSpellings); }
std::vector<std::string_view> speed_unit_spellings() { return spelling_texts(kSpeedSpellings); }
std::string altitude_unit_choices() { return spelling_list(kAltitudeSpellings); }
std::string speed_unit_choices() { return spelling_list(kSpeedSpellings); }

WindTextOptions wind_text_options(const nlohmann::json& spec, const std::string& pointer) {
  const auto at = [](const std::string& p, std::string_view key) { return append_json_pointer(p, key); };
  WindTextOptions options;
  options.heading_pointer = at(pointer, "heading_deg");
  options.max_gap_pointer = at(pointer, "max_gap_m");
  if (const auto h = spec.find("heading_deg"); h != spec.end()) {
    if (!h->is_number() || !std::isfinite(h->get<double>())) invalid_value(options.heading_pointer, "'heading_deg' must be a finite number");
    options.heading_deg = h->get<double>();
  }
  if (const auto c = spec.find("component"); c != spec.end()) {
    if (!c->is_string() || c->get<std::string>().empty()) invalid_value(at(pointer, "component"), "'component' must be a non-empty string");
    options.component = c->get<std::string>();
  }
  if (const auto g = spec.find("max_gap_m"); g != spec.end()) {
    if (!g->is_number() || !(g->get<double>() > 0.0)) invalid_value(options.max_gap_pointer, "'max_gap_m' must be > 0");
    options.max_gap_m = g->get<double>();
  }
  if (const auto u = spec.find("altitude_unit"); u != spec.end()) {
    options.altitude_unit = u->is_string() ? parse_altitude_unit(u->get<std::string>()) : std::nullopt;
    if (!options.altitude_unit) invalid_value(at(pointer, "altitude_unit"), "'altitude_unit' must be one of " + altitude_unit_choices());
  }
  if (const auto u = spec.find("speed_unit"); u != spec.end()) {
    options.speed_unit = u->is_string() ? parse_speed_unit(u->get<std::string>()) : std::nullopt;
    if (!options.speed_unit) invalid_value(at(pointer, "speed_unit"), "'speed_unit' must be one of " + speed_unit_choices());
  }
  return options;
}

std::string describe_cell(const WindTextTable& table, std::size_t column_index, const WindTextCell& c) {
  return "line " + std::to_string(c.line) + ", column " + std::to_string(c.column) + " (" +
         table.header[column_index].text + "): ";
}

WindTextTable read_wind_csv_text(std::string_view text, const std::string& where) {
  WindTextTable table;
  table.where = where;
  bool header_seen = false;
  for_each_line(text, [&](std::string_view line, std::size_t number) {
    if (skippable(line)) return;
    const std::vector<Field> fields = split_csv(line, number, where);
    if (!header_seen) {
      for (const Field& f : fields) table.header.push_back({f.text, number, f.start});
      header_seen = true;
      return;
    }
    if (fields.size() != table.header.size()) {
      invalid_value(where, "line " + std::to_string(number) + ": expected " + std::to_string(table.header.size()) +
                         " comma-separated fields (as the header on line " + std::to_string(table.header.front().line) +
                         "), got " + std::to_string(fields.size()) + ": '" + std::string(trim(line)) + "'");
    }
    WindTextRow row{number, {}};
    for (const Field& f : fields) row.cells.push_back(cell(f, number));
    table.rows.push_back(std::move(row));
  });
  if (!header_seen) invalid_value(where, "the CSV is empty: expected a header naming the columns (e.g. altitude_m,wind_mps) and data rows");
  return table;
}

WindTextTable read_wind_sounding_text(std::string_view text, const std::string& where) {
  WindTextTable table;
  table.where = where;
  table.skip_incomplete_rows = true;
  std::vector<Field> header_fields;
  bool units_possible = false;
  for_each_line(text, [&](std::string_view line, std::size_t number) {
    if (skippable(line) || is_ruler(line)) return;
    std::vector<Field> fields = split_whitespace(line);
    if (header_fields.empty()) {
      // The header is the first line naming an altitude column; anything above it is a preamble.
      const bool names_height = std::any_of(fields.begin(), fields.end(), [](const Field& f) {
        return classify(f.text).role == Role::Altitude;
      });
      if (!names_height) return;
      header_fields = std::move(fields);
      for (const Field& f : header_fields) table.header.push_back({f.text, number, f.start});
      units_possible = true;
      return;
    }
    // Field -> header column: in order when complete, else by where the field ends.
    std::vector<std::optional<WindTextCell>> cells(header_fields.size());
    if (fields.size() > header_fields.size()) {
      invalid_value(where, "line " + std::to_string(number) + ": " + std::to_string(fields.size()) +
                         " fields but the header on line " + std::to_string(table.header.front().line) + " names " +
                         std::to_string(header_fields.size()) + " columns");
    }
    for (std::size_t k = 0; k < fields.size(); ++k) {
      std::size_t column = k;
      if (fields.size() < header_fields.size()) {
        column = header_fields.size();
        for (std::size_t c = 0; c < header_fields.size(); ++c) {
          const std::size_t previous_end = c == 0 ? 0 : header_fields[c - 1].end;
          if (fields[k].end > previous_end && fields[k].end <= header_fields[c].end) {
            column = c;
            break;
          }
        }
        if (column == header_fields.size() || cells[column]) {
          invalid_value(where, "line " + std::to_string(number) + ", column " + std::to_string(fields[k].start) +
                             ": cannot tell which header column '" + fields[k].text +
                             "' belongs to (the row has fewer fields than the header and is not aligned under it; "
                             "write missing values as -9999 or //)");
        }
      }
      cells[column] = cell(fields[k], number);
    }
    const bool has_number = std::any_of(fields.begin(), fields.end(), [](const Field& f) {
      double v = 0.0;
      return parse_number(f.text, v);
    });
    if (units_possible && !has_number) {
      table.units = std::move(cells);
      units_possible = false;
      return;
    }
    units_possible = false;
    table.rows.push_back({number, std::move(cells)});
  });
  if (table.header.empty()) {
    invalid_value(where, "no header line naming a height column (HGHT, height, altitude, altitude_ft, ...) was found");
  }
  return table;
}

namespace {

// The header's columns by role (altitude, speed, u, ...), each with the unit its name or the units
// row gives; a role named twice, or a units row that contradicts a name, is an error.
struct ClassifiedColumns {
  std::vector<std::optional<std::size_t>> by_role = std::vector<std::optional<std::size_t>>(8);
  std::vector<std::optional<std::string>> unit_of;
  std::optional<std::size_t> role(Role r) const { return by_role[static_cast<std::size_t>(r)]; }
};

std::string header_cell_at(const WindTextTable& table, std::size_t c) {
  const WindTextCell& h = table.header[c];
  return "line " + std::to_string(h.line) + ", column " + std::to_string(h.column) + " (" + h.text + "): ";
}

ClassifiedColumns classify_columns(const WindTextTable& table, bool with_profile) {
  const std::string& where = table.where;
  ClassifiedColumns classified;
  auto& by_role = classified.by_role;
  auto& unit_of = classified.unit_of;
  unit_of.resize(table.header.size());
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    ColumnName name = classify(table.header[c].text);
    if (name.role == Role::Profile && !with_profile) name.role = Role::None;
    if (name.role == Role::None) continue;
    auto& slot = by_role[static_cast<std::size_t>(name.role)];
    const WindTextCell& h = table.header[c];
    if (slot) {
      invalid_value(where, "line " + std::to_string(h.line) + ", column " + std::to_string(h.column) + " (" + h.text +
                         "): a second " + role_name(name.role) + " column (the first is '" +
                         table.header[*slot].text + "')");
    }
    slot = c;
    // The units row, where there is one, must agree with the name.
    std::optional<std::string> unit = name.unit;
    if (!table.units.empty() && table.units[c]) {
      const WindTextCell& u = *table.units[c];
      if (unit && lower(*unit) != lower(u.text)) {
        const bool same =
            (parse_altitude_unit(*unit) && parse_altitude_unit(*unit) == parse_altitude_unit(u.text)) ||
            (parse_speed_unit(*unit) && parse_speed_unit(*unit) == parse_speed_unit(u.text));
        if (!same) {
          invalid_value(where, describe_cell(table, c, u) + "the units row says '" + u.text + "' but the name says '" +
                             *unit + "'");
        }
      }
      if (!unit) unit = u.text;
    }
    unit_of[c] = unit;
  }
  return classified;
}

// Which columns make the wind: speed and direction, u and v, or one component.
WindColumns choose_wind_columns(const WindTextTable& table, const ClassifiedColumns& classified, bool with_profile) {
  const std::string& where = table.where;
  const std::string header_line = "line " + std::to_string(table.header.front().line) + ": ";
  WindColumns columns;
  if (!classified.role(Role::Altitude)) {
    invalid_value(where, header_line + "no altitude column in the header (altitude_m, altitude_ft, height, HGHT, ...)");
  }
  columns.altitude = *classified.role(Role::Altitude);
  if (with_profile) {
    if (!classified.role(Role::Profile)) invalid_value(where, header_line + "no 'profile' column in the header (it names each row's profile)");
    columns.profile = classified.role(Role::Profile);
  }
  if (classified.role(Role::Speed) || classified.role(Role::Direction)) {
    if (!classified.role(Role::Speed) || !classified.role(Role::Direction)) {
      invalid_value(where, header_line + "a " + std::string(classified.role(Role::Speed) ? "speed" : "direction") +
                         " column needs a " + (classified.role(Role::Speed) ? "direction" : "speed") + " column too");
    }
    columns.speed = classified.role(Role::Speed);
    columns.direction = classified.role(Role::Direction);
  } else if (classified.role(Role::U) || classified.role(Role::V)) {
    if (!classified.role(Role::U) || !classified.role(Role::V)) invalid_value(where, header_line + "u and v columns come together");
    columns.u = classified.role(Role::U);
    columns.v = classified.role(Role::V);
  } else if (classified.role(Role::Wind)) {
    columns.wind = classified.role(Role::Wind);
  } else {
    invalid_value(where, header_line + "no wind columns in the header: expected speed and direction (speed_kt, "
                                 "direction_deg; SKNT, DRCT), u and v (u_mps, v_mps), or one component (wind_mps)");
  }

  return columns;
}

// Units: the text's, else the spec's; unknown is an error (knots read as m/s would halve a load).
void resolve_column_units(const WindTextTable& table, const ClassifiedColumns& classified, const WindTextOptions& options,
                          WindColumns& columns) {
  const std::string& where = table.where;
  const auto header_at = [&](std::size_t c) { return header_cell_at(table, c); };
  const auto unit_text = [&](std::size_t c) { return classified.unit_of[c]; };
  {
    const std::optional<std::string> text_unit = unit_text(columns.altitude);
    std::optional<wind::AltitudeUnit> unit;
    if (text_unit) {
      unit = parse_altitude_unit(*text_unit);
      if (!unit) invalid_value(where, header_at(columns.altitude) + "unknown altitude unit '" + *text_unit + "' (one of " + altitude_unit_choices() + ")");
      if (options.altitude_unit && *options.altitude_unit != *unit) {
        invalid_value(where, header_at(columns.altitude) + "the text gives altitudes in '" + *text_unit +
                           "' but altitude_unit says otherwise");
      }
    } else {
      unit = options.altitude_unit;
    }
    if (!unit) {
      invalid_value(where, header_at(columns.altitude) + "the altitude unit is not given: name the column altitude_m or "
                                                   "altitude_ft, add a units row, or set altitude_unit");
    }
    columns.metres_per_altitude_unit = wind::metres_per(*unit);
  }
  std::vector<std::size_t> speed_columns;
  for (const auto& c : {columns.speed, columns.u, columns.v, columns.wind}) {
    if (c) speed_columns.push_back(*c);
  }
  std::optional<wind::SpeedUnit> speed_unit;
  for (const std::size_t c : speed_columns) {
    const std::optional<std::string> text_unit = unit_text(c);
    std::optional<wind::SpeedUnit> unit;
    if (text_unit) {
      unit = parse_speed_unit(*text_unit);
      if (!unit) invalid_value(where, header_at(c) + "unknown speed unit '" + *text_unit + "' (one of " + speed_unit_choices() + ")");
      if (options.speed_unit && *options.speed_unit != *unit) {
        invalid_value(where, header_at(c) + "the text gives speeds in '" + *text_unit + "' but speed_unit says otherwise");
      }
    } else {
      unit = options.speed_unit;
    }
    if (!unit) {
      invalid_value(where, header_at(c) + "the speed unit is not given: name the column with it (speed_kt, wind_mps, "
                                    "u_fts), add a units row, or set speed_unit");
    }
    if (speed_unit && *speed_unit != *unit) invalid_value(where, header_at(c) + "u and v in different units");
    speed_unit = unit;
  }
  columns.metres_per_second_per_speed_unit = wind::metres_per_second_per(*speed_unit);
  if (columns.direction) {
    const std::optional<std::string> text_unit = unit_text(*columns.direction);
    if (text_unit && lower(*text_unit) != "deg" && lower(*text_unit) != "degrees") {
      invalid_value(where, header_at(*columns.direction) + "directions are in degrees (deg), not '" + *text_unit + "'");
    }
  }
  if ((columns.speed || columns.u) && !options.heading_deg) {
    invalid_value(options.heading_pointer, "'heading_deg' is required with " +
                                         std::string(columns.speed ? "speed and direction" : "u and v") +
                                         " columns: the profile is the component toward that azimuth");
  }
  if (columns.wind && options.heading_deg) {
    invalid_value(options.heading_pointer, "'heading_deg' applies to speed/direction or u/v columns; '" +
                                         table.header[*columns.wind].text + "' is already a component");
  }
}

}  // namespace

WindColumns find_wind_columns(const WindTextTable& table, const WindTextOptions& options, bool with_profile) {
  const ClassifiedColumns classified = classify_columns(table, with_profile);
  WindColumns columns = choose_wind_columns(table, classified, with_profile);
  resolve_column_units(table, classified, options, columns);
  return columns;
}

wind::WindProfile wind_profile_from_rows(const WindTextTable& table, const WindColumns& columns,
                                         std::span<const std::size_t> row_indices, const WindTextOptions& options,
                                         const std::string& context) {
  const std::string& where = table.where;
  std::vector<std::size_t> needed{columns.altitude};
  for (const auto& c : {columns.speed, columns.direction, columns.u, columns.v, columns.wind}) {
    if (c) needed.push_back(*c);
  }
  std::vector<std::vector<double>> values(needed.size());
  std::vector<std::size_t> used_rows;  // table.rows index of each point
  for (const std::size_t r : row_indices) {
    const WindTextRow& row = table.rows[r];
    std::vector<double> point(needed.size());
    bool complete = true;
    for (std::size_t k = 0; k < needed.size(); ++k) {
      const std::size_t c = needed[k];
      const std::optional<WindTextCell>& value = row.cells[c];
      const bool missing = !value || value->text.empty() || (table.skip_incomplete_rows && is_missing_marker(value->text));
      if (missing) {
        if (table.skip_incomplete_rows) {
          complete = false;
          break;
        }
        invalid_value(where, context + "line " + std::to_string(row.line) + " (" + table.header[c].text +
                           "): the value is missing");
      }
      if (!parse_number(value->text, point[k]) || !std::isfinite(point[k])) {
        invalid_value(where, context + describe_cell(table, c, *value) + "expected a number, got '" + value->text + "'");
      }
    }
    if (!complete) continue;
    for (std::size_t k = 0; k < needed.size(); ++k) values[k].push_back(point[k]);
    used_rows.push_back(r);
  }
  if (row_indices.empty()) invalid_value(where, context + "no data rows: the text is empty after its header");
  if (used_rows.size() < 2) {
    invalid_value(where, context + "at least two data rows with an altitude and a wind are needed, got " +
                       std::to_string(used_rows.size()));
  }
  std::vector<double> altitude_m = values[0];
  for (double& h : altitude_m) h *= columns.metres_per_altitude_unit;
  const double to_mps = columns.metres_per_second_per_speed_unit;
  const auto scaled = [&](std::size_t k) {
    std::vector<double> out = values[k];
    for (double& x : out) x *= to_mps;
    return out;
  };
  // The core names the array it rejects; map it back to the text's column.
  const auto column_of_field = [&](const std::string& field) -> std::optional<std::size_t> {
    if (field == "altitude_m") return columns.altitude;
    if (field == "speed") return columns.speed;
    if (field == "direction_deg") return columns.direction;
    if (field == "u_mps") return columns.u ? columns.u : columns.speed;
    if (field == "v_mps") return columns.v ? columns.v : columns.direction;
    if (field == "wind_mps") return columns.wind;
    return std::nullopt;
  };
  try {
    if (columns.speed) {
      return wind::from_speed_direction(std::move(altitude_m), scaled(1), values[2], *options.heading_deg,
                                        options.max_gap_m);
    }
    if (columns.u) return wind::from_components(std::move(altitude_m), scaled(1), scaled(2), *options.heading_deg, options.max_gap_m);
    return wind::WindProfile(std::move(altitude_m), scaled(1), options.component.value_or("W-E"), options.max_gap_m);
  } catch (const wind::WindProfileError& e) {
    if (e.field() == "max_gap_m") invalid_value(options.max_gap_pointer, e.what());
    const std::optional<std::size_t> column = column_of_field(e.field());
    if (e.has_index() && column) {
      const WindTextRow& row = table.rows[used_rows[e.index()]];
      if (row.cells[*column]) invalid_value(where, context + describe_cell(table, *column, *row.cells[*column]) + e.what());
    }
    invalid_value(where, context + e.what());
  } catch (const std::invalid_argument& e) {
    invalid_value(options.heading_pointer, e.what());
  }
}

}  // namespace aeroresp::api
