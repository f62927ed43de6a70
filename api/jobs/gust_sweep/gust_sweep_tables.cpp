#include "api/jobs/gust_sweep/gust_sweep_tables.hpp"

#include "core/response/output_coordinates.hpp"

namespace aeroresp::api::csv {

std::vector<Table> gust_sweep_tables(const json& result) {
  std::vector<Table> tables;
  if (!member(result, "rows").is_array()) return tables;
  tables.push_back({"sweep", [&result](CsvWriter& w) {
    const json& rows = member(result, "rows");
    std::vector<std::string> columns = columns_of(
        rows, {"wavelength_m", "lb_over_lg", "gust_frequency_hz", "max_generalized_force", "max_response", "at_resonance"});
    columns.erase(std::remove(columns.begin(), columns.end(), "coordinates"), columns.end());
    std::vector<std::string> header;
    for (const std::string& c : columns) header.push_back(field_header(result, c));
    // A coupled sweep's per-representation coordinate maxima, one column each.
    std::vector<std::pair<std::string, std::string>> coordinates;
    json first_row;  // the first row alone, of rows left in a large stored result
    const json& first = element_count(rows) == 0 ? json::object() : member(first_element(rows, first_row), "coordinates");
    for (const std::string& code : representation_order(first)) {
      for (const auto& [name, v] : first.at(code).items()) {
        coordinates.emplace_back(code, name);
        header.push_back(with_unit("max " + code + " " + name, response::coordinate_unit_symbol(name).value_or("")));
      }
    }
    w.header(header);
    for (const json& row : elements_of(rows)) {
      for (const std::string& c : columns) w.cell(row.contains(c) ? row.at(c) : json());
      for (const auto& [code, name] : coordinates) {
        const json& v = member(member(member(row, "coordinates"), code), name);
        w.cell(v.is_number() ? v : json());
      }
      w.end_row();
    }
  }});
  return tables;
}

}  // namespace aeroresp::api::csv
