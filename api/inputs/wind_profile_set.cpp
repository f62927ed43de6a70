#include "api/inputs/wind_profile_set.hpp"

#include <algorithm>
#include <map>

#include "api/inputs/field_reader.hpp"
#include "api/validation/problem.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

}  // namespace

std::vector<NamedWindProfile> read_wind_profile_set_csv(std::string_view csv, const WindTextOptions& options,
                                                        const std::string& where) {
  const WindTextTable table = read_wind_csv_text(csv, where);
  const WindColumns columns = find_wind_columns(table, options, true);
  // Rows grouped by id, ids in the order they first appear.
  std::vector<std::string> ids;
  std::map<std::string, std::vector<std::size_t>, std::less<>> rows_of;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const WindTextCell& id = *table.rows[r].cells[*columns.profile];
    if (id.text.empty()) {
      invalid_value(where, describe_cell(table, *columns.profile, id) + "the profile id is empty");
    }
    auto [it, inserted] = rows_of.try_emplace(id.text);
    if (inserted) ids.push_back(id.text);
    it->second.push_back(r);
  }
  if (ids.empty()) invalid_value(where, "no data rows: the CSV holds no profile");
  std::vector<NamedWindProfile> out;
  out.reserve(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const std::vector<std::size_t>& rows = rows_of.find(ids[k])->second;
    const std::string context = "profile '" + ids[k] + "' (index " + std::to_string(k) + "): ";
    out.push_back({ids[k], wind_profile_from_rows(table, columns, rows, options, context), table.rows[rows.front()].line});
  }
  return out;
}

std::vector<NamedWindProfile> parse_wind_profile_set(const json& spec, const std::string& pointer) {
  if (!spec.is_object()) invalid_value(pointer, "a profile set is an object {\"csv\": \"profile,altitude_m,wind_mps\\n...\"}");
  static constexpr std::string_view kKnown[] = {"csv", "heading_deg", "component", "max_gap_m", "altitude_unit",
                                                "speed_unit", "name", "description", "source"};
  for (const auto& [key, value] : spec.items()) {
    if (std::find(std::begin(kKnown), std::end(kKnown), key) == std::end(kKnown)) {
      invalid_value(append_json_pointer(pointer, key), "unknown field '" + key +
                                    "' (known: csv, heading_deg, component, max_gap_m, altitude_unit, speed_unit)");
    }
  }
  const auto csv = spec.find("csv");
  if (csv == spec.end()) invalid_value(append_json_pointer(pointer, "csv"), "required field 'csv' is missing");
  if (!csv->is_string()) invalid_value(append_json_pointer(pointer, "csv"), "'csv' must be a string holding the CSV text");
  const WindTextOptions options = wind_text_options(spec, pointer);
  return read_wind_profile_set_csv(csv->get_ref<const std::string&>(), options, append_json_pointer(pointer, "csv"));
}

}  // namespace aeroresp::api
