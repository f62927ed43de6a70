#include "api/jobs/extremes/extremes_tables.hpp"

namespace aeroresp::api::csv {

std::vector<Table> extremes_tables(const json& result) {
  std::vector<Table> tables;
  const json flight_time = result.value("flight_time_s", json());
  tables.push_back({"extremes", [&result, flight_time](CsvWriter& w) {
    std::vector<std::string> header = {"flight_time_s [s]"};
    header.insert(header.end(), kStatisticsHeader.begin(), kStatisticsHeader.end());
    w.header(header);
    write_statistics(w, member(result, "extremes"), {flight_time});
  }});
  tables.push_back({"extreme_points", [&result, flight_time](CsvWriter& w) {
    w.header({"flight_time_s [s]", "representation", "coordinate", "index", "altitude_m [m]", "value", "type"});
    write_points(w, member(result, "extremes"), {flight_time});
  }});
  tables.push_back({"excursions", [&result, flight_time](CsvWriter& w) {
    w.header({"flight_time_s [s]", "representation", "coordinate", "m", "plotting_position", "reduced_variate",
              "excursion"});
    write_excursions(w, member(result, "extremes"), {flight_time});
  }});
  if (result.contains("ratios")) {
    tables.push_back({"ratios", [&result](CsvWriter& w) { write_ratios(w, member(result, "ratios")); }});
  }
  return tables;
}

}  // namespace aeroresp::api::csv
