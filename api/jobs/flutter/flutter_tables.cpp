#include "api/jobs/flutter/flutter_tables.hpp"

namespace aeroresp::api::csv {

std::vector<Table> flutter_tables(const json& result) {
  std::vector<Table> tables;
  if (member(result, "branches").is_array()) {
    tables.push_back({"branches", [&result](CsvWriter& w) {
      const json& branches = member(result, "branches");
      // The columns of the first branch with points (its first point's, read alone).
      json sample_points = json::array();
      for (const json& b : elements_of(branches)) {
        if (element_count(member(b, "points")) > 0) {
          json first;
          sample_points.push_back(first_element(b.at("points"), first));
          break;
        }
      }
      const std::vector<std::string> columns = columns_of(sample_points, {"speed", "damping", "frequency"});
      // The branch's own fields (mode, Mach number, ...) lead each of its points' rows.
      json first_branch;
      std::vector<std::string> branch_columns =
          columns_of(element_count(branches) == 0 ? json::array() : json::array({first_element(branches, first_branch)}),
                     {"mode", "mach", "dominant_coordinate"});
      branch_columns.erase(std::remove(branch_columns.begin(), branch_columns.end(), "points"), branch_columns.end());
      std::vector<std::string> header = {"branch"};
      for (const std::string& c : branch_columns) header.push_back(field_header(result, c));
      for (const std::string& c : columns) header.push_back(field_header(result, c));
      w.header(header);
      std::size_t index = 0;
      for (const json& b : elements_of(branches)) {
        std::vector<json> leading = {index++};
        for (const std::string& c : branch_columns) leading.push_back(b.contains(c) ? b.at(c) : json());
        write_objects(w, member(b, "points"), columns, leading);
      }
    }});
  }
  for (const char* name : {"flutter", "boundary"}) {
    if (!member(result, name).is_array()) continue;
    tables.push_back({name, [&result, name](CsvWriter& w) {
      const json& rows = member(result, name);
      const std::vector<std::string> columns =
          columns_of(rows, {"mach", "speed", "frequency", "reduced_frequency", "mode"});
      std::vector<std::string> header;
      for (const std::string& c : columns) header.push_back(field_header(result, c));
      if (header.empty()) header = {"mach", "speed", "frequency", "reduced_frequency", "mode"};
      w.header(header);
      write_objects(w, rows, columns);
    }});
  }
  return tables;
}

}  // namespace aeroresp::api::csv
