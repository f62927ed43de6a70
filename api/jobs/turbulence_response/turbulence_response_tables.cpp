#include "api/jobs/turbulence_response/turbulence_response_tables.hpp"

namespace aeroresp::api::csv {
namespace {

void write_row(CsvWriter& w, const std::vector<json>& cells) {
  for (const json& c : cells) w.cell(c);
  w.end_row();
}

void statistics_table(const json& result, CsvWriter& w) {
  write_row(w, {"flight_time_s [s]", "representation", "coordinate", "unit", "rms", "rms_ratio", "zero_crossing_rate_hz [Hz]",
         "zero_crossing_rate_in_grid_only", "level_exceeded", "level_exceeded_ratio", "variance_in_grid",
         "variance_below_grid", "variance_above_grid", "variance_quadrature_error", "tail_exponent"});
  const json& units = member(result, "units");
  for (const json& band : elements_of(member(result, "bands"))) {
    const json& stats = member(band, "statistics");
    const json& ratios = member(band, "ratios");
    for (const auto& code : representation_order(stats)) {
      for (const auto& [name, s] : stats.at(code).items()) {
        write_row(w, {band.value("flight_time_s", json()), code, name, units.value(name, std::string()), s.value("rms", json()),
               member(member(ratios, "rms"), code).value(name, json()), s.value("zero_crossing_rate_hz", json()),
               s.value("zero_crossing_rate_in_grid_only", json()), s.value("level_exceeded", json()),
               member(member(ratios, "level_exceeded"), code).value(name, json()), s.value("variance_in_grid", json()),
               s.value("variance_below_grid", json()), s.value("variance_above_grid", json()),
               s.value("variance_quadrature_error", json()), s.value("tail_exponent", json())});
      }
    }
  }
}

void adequacy_table(const json& result, CsvWriter& w) {
  write_row(w, {"flight_time_s [s]", "coordinate", "rms_ratio", "first_difference_hz [Hz]", "coordinate_suffices", "mode",
         "mode_frequency_hz [Hz]", "magnitude_ratio", "phase_difference_deg [deg]", "relative_difference", "mode_suffices"});
  for (const json& band : elements_of(member(result, "bands"))) {
    for (const json& row : elements_of(member(member(band, "adequacy"), "rows"))) {
      for (const json& m : elements_of(member(row, "modes"))) {
        write_row(w, {band.value("flight_time_s", json()), row.value("coordinate", json()), row.value("rms_ratio", json()),
               row.value("first_difference_hz", json()), row.value("suffices", json()), m.value("mode", json()),
               m.value("frequency_hz", json()), m.value("magnitude_ratio", json()), m.value("phase_difference_deg", json()),
               m.value("relative_difference", json()), m.value("suffices", json())});
      }
    }
  }
}

void spectra_table(const json& result, CsvWriter& w) {
  const json& units = member(result, "units");
  bool header = false;
  for (const json& band : elements_of(member(result, "bands"))) {
    if (!band.contains("frequency_response")) continue;
    const json& h = member(band, "frequency_response");
    const json& psd = member(band, "psd");
    std::vector<std::pair<std::string, std::string>> columns;  // (code, coordinate)
    for (const auto& code : representation_order(h)) {
      for (const auto& [name, v] : h.at(code).items()) columns.emplace_back(code, name);
    }
    if (!header) {
      std::vector<json> names{"flight_time_s [s]", "frequency_hz [Hz]", "input_psd [(m/s)^2/Hz]"};
      for (const auto& [code, name] : columns) {
        const std::string unit = units.value(name, std::string());
        names.push_back(with_unit(code + " |H| " + name, unit + " per m/s"));
        names.push_back(code + " phase " + name + " [deg]");
        names.push_back(with_unit(code + " PSD " + name, "(" + unit + ")^2/Hz"));
      }
      write_row(w, names);
      header = true;
    }
    // Every column read in order, row by row (from the stored text when a large result left it
    // there).
    std::vector<ColumnReader> spectra;
    const std::size_t buffer = ColumnReader::buffer_for(2 + 3 * columns.size());
    spectra.emplace_back(member(band, "frequency_hz"), buffer);
    spectra.emplace_back(member(band, "input_psd"), buffer);
    for (const auto& [code, name] : columns) {
      const json& hc = member(member(h, code), name);
      spectra.emplace_back(member(hc, "magnitude"), buffer);
      spectra.emplace_back(member(hc, "phase_deg"), buffer);
      spectra.emplace_back(member(member(psd, code), name), buffer);
    }
    for (std::size_t k = 0; k < spectra.front().size(); ++k) {
      std::vector<json> cells{band.value("flight_time_s", json())};
      for (ColumnReader& column : spectra) cells.push_back(column.at(k));
      write_row(w, cells);
    }
  }
}

bool has_spectra(const json& result) {
  for (const json& band : elements_of(member(result, "bands"))) {
    if (band.contains("frequency_response")) return true;
  }
  return false;
}

}  // namespace

// "statistics" (the default), "adequacy", and "spectra" when the result carries them.
std::vector<Table> turbulence_response_tables(const json& result) {
  std::vector<Table> tables{{"statistics", [&result](CsvWriter& w) { statistics_table(result, w); }},
                            {"adequacy", [&result](CsvWriter& w) { adequacy_table(result, w); }}};
  if (has_spectra(result)) tables.push_back({"spectra", [&result](CsvWriter& w) { spectra_table(result, w); }});
  return tables;
}

}  // namespace aeroresp::api::csv
