#include "api/jobs/wind_response/wind_response_tables.hpp"

namespace aeroresp::api::csv {

std::vector<Table> wind_response_tables(const json& result) {
  std::vector<Table> tables;
  bool histories = false;
  for (const json& band : elements_of(member(result, "bands"))) histories = histories || band.contains("responses");
  if (histories) {
    tables.push_back({"responses", [&result](CsvWriter& w) {
      const json& units = member(result, "units");
      bool first = true;
      for (const json& band : elements_of(member(result, "bands"))) {
        if (!band.contains("responses")) continue;
        const std::vector<double> altitude = doubles(member(band, "altitude_m"));
        const std::vector<double> time(altitude.size(), band.value("flight_time_s", NAN));
        write_history(w, {"flight_time_s [s]", "altitude_m [m]"}, {time, altitude}, member(band, "responses"), units,
                      first);
        first = false;
      }
    }});
  }
  tables.push_back({"bands", [&result](CsvWriter& w) {
    w.header({"flight_time_s [s]", "window_from_m [m]", "window_to_m [m]", "response_increment_m [m]", "converged",
              "window_opens_after_s [s]", "settle_time_s [s]", "velocity_mps [m/s]"});
    for (const json& band : elements_of(member(result, "bands"))) {
      const std::vector<double> window = doubles(member(band, "window_m"));
      w.cell(band.value("flight_time_s", json()));
      w.number(window.size() > 0 ? window[0] : NAN);
      w.number(window.size() > 1 ? window[1] : NAN);
      for (const char* key : {"response_increment_m", "converged", "window_opens_after_s", "settle_time_s", "velocity_mps"}) {
        w.cell(band.value(key, json()));
      }
      w.end_row();
    }
  }});
  tables.push_back({"convergence", [&result](CsvWriter& w) {
    w.header({"flight_time_s [s]", "coordinate", "converged", "settle_time_s [s]", "window_opens_after_s [s]"});
    for (const json& band : elements_of(member(result, "bands"))) {
      const auto found = band.find("convergence");
      if (found == band.end() || !found->is_object()) continue;
      for (const auto& [coordinate, entry] : found->items()) {
        w.cell(band.value("flight_time_s", json()));
        w.cell(json(coordinate));
        w.cell(entry.value("converged", json()));
        w.cell(entry.value("settle_time_s", json()));
        w.cell(band.value("window_opens_after_s", json()));
        w.end_row();
      }
    }
  }});
  tables.push_back({"extremes", [&result](CsvWriter& w) {
    std::vector<std::string> header = {"flight_time_s [s]"};
    header.insert(header.end(), kStatisticsHeader.begin(), kStatisticsHeader.end());
    w.header(header);
    for (const json& band : elements_of(member(result, "bands"))) {
      write_statistics(w, member(band, "extremes"), {band.value("flight_time_s", json())});
    }
  }});
  tables.push_back({"extreme_points", [&result](CsvWriter& w) {
    w.header({"flight_time_s [s]", "representation", "coordinate", "index", "altitude_m [m]", "value", "type"});
    for (const json& band : elements_of(member(result, "bands"))) {
      write_points(w, member(band, "extremes"), {band.value("flight_time_s", json())});
    }
  }});
  tables.push_back({"excursions", [&result](CsvWriter& w) {
    w.header({"flight_time_s [s]", "representation", "coordinate", "m", "plotting_position", "reduced_variate",
              "excursion"});
    for (const json& band : elements_of(member(result, "bands"))) {
      write_excursions(w, member(band, "extremes"), {band.value("flight_time_s", json())});
    }
  }});
  tables.push_back({"ratios", [&result](CsvWriter& w) { write_ratios(w, member(result, "ratios")); }});
  return tables;
}

}  // namespace aeroresp::api::csv
