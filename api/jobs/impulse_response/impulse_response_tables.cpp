#include "api/jobs/impulse_response/impulse_response_tables.hpp"

namespace aeroresp::api::csv {

std::vector<Table> impulse_response_tables(const json& result) {
  std::vector<Table> tables;
  tables.push_back({"responses", [&result](CsvWriter& w) {
    const json& units = member(result, "units");
    write_history(w, {with_unit("time_s", units.value("time_s", std::string("s")))}, {doubles(member(result, "time_s"))},
                  member(result, "responses"), units, true);
  }});
  if (member(result, "eigenvalues").is_array()) {
    tables.push_back({"eigenvalues", [&result](CsvWriter& w) {
      w.header({"re [1/s]", "im [rad/s]", "frequency_hz [Hz]", "damping_ratio", "label", "role"});
      for (const json& root : elements_of(member(result, "eigenvalues"))) {
        for (const char* key : {"re", "im", "frequency_hz", "damping_ratio", "label", "role"}) w.cell(root.value(key, json()));
        w.end_row();
      }
    }});
  }
  if (member(result, "events").is_object()) {
    tables.push_back({"events", [&result](CsvWriter& w) {
      w.header({"representation", "coordinate", "t_s [s]", "value", "type"});
      const json& events = member(result, "events");
      for (const std::string& code : representation_order(events)) {
        for (const auto& [coordinate, list] : events.at(code).items()) {
          for (const json& e : elements_of(list)) {
            w.field(code);
            w.field(coordinate);
            w.cell(e.value("t_s", json()));
            w.cell(e.value("value", json()));
            w.cell(e.value("type", json()));
            w.end_row();
          }
        }
      }
    }});
  }
  tables.push_back({"initial_conditions", [&result](CsvWriter& w) {
    w.header({"representation", "state", "value"});
    const json& initial = member(result, "initial_conditions");
    for (const std::string& code : representation_order(initial)) {
      for (const auto& [state, value] : initial.at(code).items()) {
        w.field(code);
        w.field(state);
        w.cell(value);
        w.end_row();
      }
    }
  }});
  tables.push_back({"decay", [&result](CsvWriter& w) {
    w.header({"representation", "coordinate", "final_over_peak"});
    const json& decay = member(result, "decay");
    for (const std::string& code : representation_order(decay)) {
      for (const auto& [coordinate, value] : decay.at(code).items()) {
        w.field(code);
        w.field(coordinate);
        w.cell(value);
        w.end_row();
      }
    }
  }});
  if (member(result, "steady_state").is_object()) {
    tables.push_back({"steady_state", [&result](CsvWriter& w) {
      w.header({"coordinate", "value"});
      for (const auto& [coordinate, value] : member(result, "steady_state").items()) {
        w.field(coordinate);
        w.cell(value);
        w.end_row();
      }
    }});
  }
  return tables;
}

}  // namespace aeroresp::api::csv
