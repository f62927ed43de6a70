#include "api/jobs/growth_functions/growth_functions_tables.hpp"

#include "api/outputs/deferred_result.hpp"

namespace aeroresp::api::csv {

std::vector<Table> growth_functions_tables(const json& result) {
  std::vector<Table> tables;
  tables.push_back({"series", [&result](CsvWriter& w) {
    const json& units = member(result, "units");
    const json& series = member(result, "series");
    std::vector<std::string> header = {with_unit("time_s", member(units, "time_s").is_string() ? units.at("time_s").get<std::string>() : "s")};
    std::vector<std::vector<double>> columns = {doubles(member(result, "time_s"))};
    for (const std::string& code : representation_order(series)) {
      const json& forces = series.at(code);
      if (!forces.contains("N")) continue;  // II impulse: a delta, in steady_state's table
      for (const char* key : {"N", "M"}) {
        header.push_back(with_unit(code + " " + key, units.value(key, std::string())));
        columns.push_back(doubles(member(forces, key)));
      }
      std::size_t m = 1;
      json q_storage;  // an array left in a large stored result
      for (const json& q : whole_array(member(forces, "Q"), q_storage)) {
        header.push_back(with_unit(code + " Q" + std::to_string(m++), units.value("Q", std::string())));
        columns.push_back(doubles(q));
      }
    }
    w.header(header);
    for (std::size_t k = 0; k < columns.front().size(); ++k) {
      for (const auto& c : columns) w.number(k < c.size() ? c[k] : NAN);
      w.end_row();
    }
  }});
  tables.push_back({"steady_state", [&result](CsvWriter& w) {
    const json& units = member(result, "units");
    w.header({"representation", "quantity", "kind", "value", "unit"});
    auto rows = [&](const std::string& code, const json& forces, const std::string& kind, const std::string& unit_note) {
      for (const char* key : {"N", "M"}) {
        if (!forces.contains(key)) continue;
        w.field(code);
        w.field(key);
        w.field(kind);
        w.cell(forces.at(key));
        w.field(unit_note.empty() ? units.value(key, std::string()) : unit_note);
        w.end_row();
      }
      std::size_t m = 1;
      json q_storage;  // an array left in a large stored result
      for (const json& q : whole_array(member(forces, "Q"), q_storage)) {
        w.field(code);
        w.field("Q" + std::to_string(m++));
        w.field(kind);
        w.cell(q);
        w.field(unit_note.empty() ? units.value("Q", std::string()) : unit_note);
        w.end_row();
      }
    };
    rows("all", member(result, "steady_state"), "steady", "");
    const json& series = member(result, "series");
    for (const std::string& code : representation_order(series)) {
      if (series.at(code).contains("delta")) {
        rows(code, series.at(code).at("delta"), "delta weight", units.value("delta", std::string()));
      }
    }
  }});
  if (member(result, "mode_fits").is_array()) {
    tables.push_back({"mode_fits", [&result](CsvWriter& w) {
      w.header({"mode", "x_start_m [m]", "x_end_m [m]", "a", "b_per_m [1/m]", "c_per_m2 [1/m^2]", "max_abs_error"});
      for (const json& fit : elements_of(member(result, "mode_fits"))) {
        for (const json& r : elements_of(member(fit, "regions"))) {
          w.cell(fit.value("mode", json()));
          for (const char* key : {"x_start_m", "x_end_m", "a", "b_per_m", "c_per_m2", "max_abs_error"}) {
            w.cell(r.value(key, json()));
          }
          w.end_row();
        }
      }
    }});
  }
  return tables;
}

}  // namespace aeroresp::api::csv
