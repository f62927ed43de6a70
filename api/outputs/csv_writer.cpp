#include "api/outputs/csv_writer.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "api/outputs/deferred_result.hpp"

namespace aeroresp::api {

std::string csv_field(std::string_view text) {
  // A text cell that a spreadsheet would read as a formula (OWASP "CSV Injection": one that
  // begins with =, +, -, @, a tab or a carriage return) gets a leading apostrophe and quotes, so
  // it shows as the text it is. Numbers never come through here (CsvWriter::number and the
  // integer cells write them as numbers), so a negative number stays a number; a text cell
  // such as a profile name "-1" is text and is neutralized like any other.
  const bool formula_like = !text.empty() && (text.front() == '=' || text.front() == '+' || text.front() == '-' ||
                                              text.front() == '@' || text.front() == '\t' || text.front() == '\r');
  if (!formula_like && text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = formula_like ? "\"'" : "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

namespace csv {

struct ColumnReader::Cursor {
  DeferredArrayCursor cursor;
};

ColumnReader::ColumnReader(const json& array, std::size_t buffer_bytes) : array_(&array) {
  if (const DeferredArray* deferred = presented_deferred(array)) {
    cursor_ = std::make_unique<Cursor>(Cursor{presented_result()->cursor(*deferred, buffer_bytes)});
    size_ = deferred->count;
  } else {
    size_ = array.is_array() ? array.size() : 0;
  }
}

ColumnReader::~ColumnReader() = default;
ColumnReader::ColumnReader(ColumnReader&&) noexcept = default;
ColumnReader& ColumnReader::operator=(ColumnReader&&) noexcept = default;

json ColumnReader::at(std::size_t k) {
  if (k >= size_) return json();
  return cursor_ ? cursor_->cursor.next() : array_->at(k);
}

std::size_t ColumnReader::buffer_for(std::size_t columns) {
  return std::clamp(kColumnsBuffer / std::max<std::size_t>(columns, 1), kColumnBuffer, kMaxColumnBuffer);
}


std::string with_unit(std::string name, std::string_view unit) {
  if (unit.empty()) return name;
  return name + " [" + std::string(unit) + "]";
}

// The SI unit a field name carries by its suffix (docs/design.md §2), empty when none.
std::string unit_from_suffix(std::string_view field) {
  static const std::pair<std::string_view, std::string_view> kSuffixes[] = {
      {"_mps", "m/s"}, {"_pa", "Pa"}, {"_kg", "kg"}, {"_hz", "Hz"}, {"_rad", "rad"},
      {"_deg", "deg"}, {"_m", "m"},   {"_s", "s"},
  };
  for (const auto& [suffix, unit] : kSuffixes) {
    if (field.size() > suffix.size() && field.substr(field.size() - suffix.size()) == suffix) {
      return std::string(unit);
    }
  }
  return "";
}

// A header name for a field of a result: its unit from the result's "units", else its suffix.
std::string field_header(const json& result, const std::string& field) {
  const json& units = member(result, "units");
  if (const auto it = units.find(field); it != units.end() && it->is_string()) {
    return with_unit(field, it->get<std::string>());
  }
  return with_unit(field, unit_from_suffix(field));
}

// Columns of an array of objects: the preferred fields first, then any others the first row
// has, so fields added later are exported too.
std::vector<std::string> columns_of(const json& rows, std::vector<std::string> preferred) {
  std::vector<std::string> columns;
  json first_storage;  // the first row alone, of an array left in a large stored result
  const json& first_row = first_element(rows, first_storage);
  const json& first = first_row.is_null() ? json::object() : first_row;
  for (std::string& p : preferred) {
    if (first.contains(p)) columns.push_back(std::move(p));
  }
  if (first.is_object()) {
    for (const auto& [key, value] : first.items()) {
      if (std::find(columns.begin(), columns.end(), key) == columns.end()) columns.push_back(key);
    }
  }
  return columns;
}

// One row per object of `rows`: the leading cells, then each column's value (empty if absent).
void write_objects(CsvWriter& w, const json& rows, const std::vector<std::string>& columns,
                   const std::vector<json>& leading) {
  // One row at a time, of an array left in a large stored result.
  for (const json& row : elements_of(rows)) {
    for (const json& value : leading) w.cell(value);
    for (const std::string& c : columns) w.cell(row.is_object() && row.contains(c) ? row.at(c) : json());
    w.end_row();
  }
}

// A time history: one time column, then one column per (representation, coordinate).
void write_history(CsvWriter& w, const std::vector<std::string>& leading_header,
                   const std::vector<std::vector<double>>& leading, const json& responses, const json& units,
                   bool header) {
  std::vector<const json*> columns;
  std::vector<std::string> names = leading_header;
  for (const std::string& code : representation_order(responses)) {
    for (const auto& [coordinate, values] : responses.at(code).items()) {
      if (!values.is_array()) continue;
      names.push_back(with_unit(code + " " + coordinate, coordinate_unit(units, coordinate)));
      columns.push_back(&values);
    }
  }
  if (header) w.header(names);
  // A column left out of a large result is read from its text as the rows are written.
  std::vector<ColumnReader> readers;
  readers.reserve(columns.size());
  for (const json* values : columns) readers.emplace_back(*values, ColumnReader::buffer_for(columns.size()));
  const std::size_t n = leading.empty() ? 0 : leading.front().size();
  for (std::size_t k = 0; k < n; ++k) {
    for (const auto& column : leading) w.number(k < column.size() ? column[k] : NAN);
    for (ColumnReader& column : readers) w.cell(column.at(k));
    w.end_row();
  }
}

std::vector<double> doubles(const json& array) {
  std::vector<double> out;
  if (!array.is_array()) return out;
  // A long array left out of a large result is read again from its text.
  if (const DeferredArray* deferred = presented_deferred(array)) return presented_result()->doubles(*deferred);
  for (const json& v : array) out.push_back(v.is_number() ? v.get<double>() : NAN);
  return out;
}

// extremes[rep][coordinate] statistics, with leading cells (e.g. the flight time).
void write_statistics(CsvWriter& w, const json& extremes, const std::vector<json>& leading) {
  for (const std::string& code : representation_order(extremes)) {
    for (const auto& [coordinate, s] : extremes.at(code).items()) {
      for (const json& cell : leading) w.cell(cell);
      w.field(code);
      w.field(coordinate);
      for (const char* key : {"count", "local_average", "expected_max_excursion", "expected_max", "observed_max",
                              "observed_abs_max"}) {
        w.cell(s.value(key, json()));
      }
      w.cell(member(s, "gumbel").value("a", json()));
      w.cell(member(s, "gumbel").value("b", json()));
      w.cell(s.value("selected_by", json()));
      w.cell(s.contains("error") ? s.at("error") : s.value("reason", json()));
      w.end_row();
    }
  }
}

const std::vector<std::string> kStatisticsHeader = {
    "representation", "coordinate", "count", "local_average", "expected_max_excursion", "expected_max",
    "observed_max", "observed_abs_max", "gumbel_a", "gumbel_b", "selected_by", "error"};

void write_points(CsvWriter& w, const json& extremes, const std::vector<json>& leading) {
  for (const std::string& code : representation_order(extremes)) {
    for (const auto& [coordinate, s] : extremes.at(code).items()) {
      std::size_t index = 0;
      for (const json& p : elements_of(member(s, "points"))) {
        for (const json& cell : leading) w.cell(cell);
        w.field(code);
        w.field(coordinate);
        w.cell(index++);
        w.cell(p.value("altitude_m", json()));
        w.cell(p.value("value", json()));
        w.cell(p.value("type", json()));
        w.end_row();
      }
    }
  }
}

// The ordered excursions with their plotting positions (CR-326 §IV).
void write_excursions(CsvWriter& w, const json& extremes, const std::vector<json>& leading) {
  for (const std::string& code : representation_order(extremes)) {
    for (const auto& [coordinate, s] : extremes.at(code).items()) {
      const std::vector<double> x = doubles(member(s, "excursions"));
      const double n = static_cast<double>(x.size());
      for (std::size_t m = 1; m <= x.size(); ++m) {
        const double phi = static_cast<double>(m) / (n + 1.0);
        for (const json& cell : leading) w.cell(cell);
        w.field(code);
        w.field(coordinate);
        w.cell(m);
        w.number(phi);
        w.number(-std::log(-std::log(phi)));
        w.number(x[m - 1]);
        w.end_row();
      }
    }
  }
}

void write_ratios(CsvWriter& w, const json& ratios) {
  w.header({"flight_time_s [s]", "coordinate", "representation", "reference", "average_ratio",
            "observed_max_ratio", "expected_max_ratio", "matched_points", "reason"});
  const json reference = ratios.value("reference", json());
  for (const json& row : elements_of(member(ratios, "rows"))) {
    w.cell(row.value("flight_time_s", json()));
    w.cell(row.value("coordinate", json()));
    w.cell(row.value("representation", json()));
    w.cell(reference);
    w.cell(row.value("average_ratio", json()));
    w.cell(row.value("observed_max_ratio", json()));
    w.cell(row.value("expected_max_ratio", json()));
    w.cell(row.value("matched_points", json()));
    w.cell(row.value("reason", json()));
    w.end_row();
  }
}

}  // namespace csv
}  // namespace aeroresp::api
