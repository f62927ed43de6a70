#include "api/jobs/wind_ensemble/wind_ensemble_tables.hpp"

#include <unordered_map>

#include "api/outputs/deferred_result.hpp"

namespace aeroresp::api::csv {

// wind_ensemble: one row per profile x band x coordinate x representation; the percentiles of
// the maxima; the ratio distributions; the summary in words.
std::vector<Table> wind_ensemble_tables(const json& result) {
  std::vector<Table> tables;
  tables.push_back({"profiles", [&result](CsvWriter& w) {
    w.header({"profile", "flight_time_s [s]", "coordinate", "representation", "local_average", "observed_max",
              "expected_max", "matched_points", "average_ratio", "observed_max_ratio", "expected_max_ratio"});
    json ids_storage;  // an array left in a large stored result
    const json& ids = whole_array(member(member(result, "profiles"), "ids"), ids_storage);
    // Each per-profile array read in order, profile by profile (from the stored text when a large
    // result left it there).
    std::unordered_map<const json*, ColumnReader> columns;
    json bands_storage;  // the flight-time bands, read once whole when a large result left them out
    const json& bands = whole_array(member(result, "bands"), bands_storage);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      for (const json& band : bands) {
        for (const auto& [c, per_rep] : member(band, "coordinates").items()) {
          for (const std::string& code : representation_order(per_rep)) {
            const json& e = per_rep.at(code);
            w.cell(ids[i]);
            w.cell(band.value("flight_time_s", json()));
            w.field(c);
            w.field(code);
            for (const char* key : {"local_average", "observed_max", "expected_max", "matched_points", "average_ratio",
                                    "observed_max_ratio", "expected_max_ratio"}) {
              const json& a = member(e, key);
              auto column = columns.find(&a);
              if (column == columns.end()) column = columns.emplace(&a, ColumnReader(a)).first;
              w.cell(column->second.at(i));
            }
            w.end_row();
          }
        }
      }
    }
  }});
  tables.push_back({"maxima_percentiles", [&result](CsvWriter& w) {
    w.header({"flight_time_s [s]", "coordinate", "representation", "statistic", "percent", "value", "lower", "upper",
              "coverage", "reason"});
    for (const json& band : elements_of(member(result, "bands"))) {
      for (const auto& [c, per_rep] : member(band, "coordinates").items()) {
        for (const std::string& code : representation_order(per_rep)) {
          for (const auto& [statistic, m] : member(per_rep.at(code), "maxima").items()) {
            for (const json& p : elements_of(member(m, "percentiles"))) {
              w.cell(band.value("flight_time_s", json()));
              w.field(c);
              w.field(code);
              w.field(statistic);
              for (const char* key : {"percent", "value", "lower", "upper", "coverage", "reason"}) w.cell(p.value(key, json()));
              w.end_row();
            }
          }
        }
      }
    }
  }});
  tables.push_back({"ratio_distributions", [&result](CsvWriter& w) {
    w.header({"flight_time_s [s]", "coordinate", "representation", "reference", "ratio", "count", "missing", "mean",
              "median", "p05", "p95", "ci_lower", "ci_upper"});
    const json reference = result.value("reference", json());
    for (const json& band : elements_of(member(result, "bands"))) {
      for (const auto& [c, per_rep] : member(band, "coordinates").items()) {
        for (const std::string& code : representation_order(per_rep)) {
          for (const auto& [ratio, d] : member(per_rep.at(code), "ratios").items()) {
            w.cell(band.value("flight_time_s", json()));
            w.field(c);
            w.field(code);
            w.cell(reference);
            w.field(ratio);
            for (const char* key : {"count", "missing", "mean", "median", "p05", "p95"}) w.cell(d.value(key, json()));
            json ci_storage;
            const json& ci = whole_array(member(d, "ci"), ci_storage);
            w.cell(ci.is_array() && ci.size() == 2 ? ci[0] : json());
            w.cell(ci.is_array() && ci.size() == 2 ? ci[1] : json());
            w.end_row();
          }
        }
      }
    }
  }});
  tables.push_back({"summary", [&result](CsvWriter& w) {
    w.header({"flight_time_s [s]", "coordinate", "representation", "statistic", "mean_change_percent [%]",
              "ci_lower_percent [%]", "ci_upper_percent [%]", "text"});
    for (const json& line : elements_of(member(result, "summary"))) {
      for (const char* key : {"flight_time_s", "coordinate", "representation", "statistic", "mean_change_percent"}) {
        w.cell(line.value(key, json()));
      }
      json ci_storage;
      const json& ci = whole_array(member(line, "ci_percent"), ci_storage);
      w.cell(ci.is_array() && ci.size() == 2 ? ci[0] : json());
      w.cell(ci.is_array() && ci.size() == 2 ? ci[1] : json());
      w.cell(line.value("text", json()));
      w.end_row();
    }
  }});
  if (result.contains("load_envelope")) {
    // dynamics "trajectory": the design-load envelope, one row per station, representation and
    // percentile.
    tables.push_back({"load_envelope", [&result](CsvWriter& w) {
      w.header({"station", "x_m [m]", "representation", "percentile [%]", "value", "ci_low", "ci_high"});
      for (const json& row : elements_of(member(member(result, "load_envelope"), "rows"))) {
        for (const char* key : {"station", "x_m", "representation", "percentile", "value", "ci_low", "ci_high"}) {
          w.cell(row.value(key, json()));
        }
        w.end_row();
      }
    }});
  }
  return tables;
}

}  // namespace aeroresp::api::csv
