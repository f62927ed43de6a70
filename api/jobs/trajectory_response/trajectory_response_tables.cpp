#include "api/jobs/trajectory_response/trajectory_response_tables.hpp"

namespace aeroresp::api::csv {

std::vector<Table> trajectory_response_tables(const json& result) {
  std::vector<Table> tables;
  tables.push_back({"history", [&result](CsvWriter& w) {
    const json& history = member(result, "history");
    write_history(w, {"time_s [s]", "altitude_m [m]"}, {doubles(member(history, "time_s")), doubles(member(history, "altitude_m"))},
                  member(history, "responses"), member(result, "units"), true);
  }});
  tables.push_back({"maxima", [&result](CsvWriter& w) {
    const json& rows = member(member(result, "maxima"), "rows");
    write_objects(w, rows, columns_of(rows, {"representation", "coordinate", "observed_max", "observed_abs_max", "time_s", "altitude_m"}));
  }});
  tables.push_back({"ratios", [&result](CsvWriter& w) { write_ratios(w, member(result, "ratios")); }});
  tables.push_back({"stability", [&result](CsvWriter& w) {
    const json& rows = member(member(result, "stability"), "bands");
    write_objects(w, rows, columns_of(rows, {"flight_time_s", "max_real_part_per_s", "stable", "altitude_m", "table_altitude_m"}));
  }});
  if (result.contains("frozen")) {
    tables.push_back({"frozen_comparison", [&result](CsvWriter& w) {
      const json& rows = member(member(member(result, "frozen"), "comparison"), "rows");
      write_objects(w, rows, columns_of(rows, {"representation", "coordinate", "trajectory_abs_max", "frozen_abs_max", "ratio"}));
    }});
  }
  return tables;
}

}  // namespace aeroresp::api::csv
