#pragma once
// The pieces every kind's CSV tables are written with (api/outputs/csv_export.hpp says the format):
// a row-by-row writer, a named table, the layouts several kinds share (time histories,
// envelope statistics, extreme points, ordered excursions, ratio tables) and the readers of a
// result the tables share with the figures. A kind's tables (api/jobs/<kind>/<kind>_tables.cpp)
// are written inside namespace csv with this header alone: no using-directive, which in a unity
// batch would reach every file compiled after it.

#include <algorithm>
#include <cmath>
#include <charconv>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/plots/plot_labels.hpp"

namespace aeroresp::api {

// One CSV field, quoted when RFC 4180 requires it.
std::string csv_field(std::string_view text);

namespace csv {

using nlohmann::json;
// The figures and the tables read results the same way.
using plots::coordinate_unit;
using plots::member;
using plots::representation_order;

// Builds CSV text row by row. With a sink, the text written so far goes to the sink at the end
// of a row once it holds kFlushBytes, so a long table is sent as it is produced, never held
// whole; take() returns what is left.
class CsvWriter {
 public:
  using Sink = std::function<void(std::string_view)>;
  static constexpr std::size_t kFlushBytes = std::size_t{256} << 10;

  CsvWriter() = default;
  explicit CsvWriter(Sink sink) : sink_(std::move(sink)) {}

  void field(std::string_view text) {
    separate();
    out_ += csv_field(text);
  }
  void number(double v) {
    separate();
    if (!std::isfinite(v)) return;  // a missing value
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    out_.append(buffer, end);
  }
  void cell(const json& v) {
    if (v.is_number_integer() || v.is_number_unsigned()) {
      separate();
      out_ += v.dump();
    } else if (v.is_number()) {
      number(v.get<double>());
    } else if (v.is_string()) {
      field(v.get<std::string>());
    } else if (v.is_boolean()) {
      field(v.get<bool>() ? "true" : "false");
    } else if (v.is_null()) {
      separate();
    } else {
      field(v.dump());  // nested values stay readable as JSON text
    }
  }
  void end_row() {
    out_ += "\r\n";
    row_start_ = true;
    if (sink_ && out_.size() >= kFlushBytes) {
      sink_(out_);
      out_.clear();
    }
  }
  void header(const std::vector<std::string>& names) {
    for (const std::string& name : names) field(name);
    end_row();
  }
  std::string take() { return std::move(out_); }

 private:
  void separate() {
    if (!row_start_) out_ += ',';
    row_start_ = false;
  }
  Sink sink_;
  std::string out_;
  bool row_start_ = true;
};

// The elements of one column of a table, asked for in order (k = 0, 1, 2, ...): from the
// document, or, for an array left in the stored text of a large result (deferred_result.hpp),
// read from it as they are asked for through a buffer of `buffer_bytes`, never whole.
class ColumnReader {
 public:
  explicit ColumnReader(const json& array, std::size_t buffer_bytes = kColumnBuffer);
  ~ColumnReader();
  ColumnReader(ColumnReader&&) noexcept;
  ColumnReader& operator=(ColumnReader&&) noexcept;
  // Its length (0 for anything but an array).
  std::size_t size() const noexcept { return size_; }
  // Element k, for k one more than the last asked for (null beyond the end).
  json at(std::size_t k);

  // The buffers one table's left-out columns are read through, together, and each within.
  static constexpr std::size_t kColumnsBuffer = std::size_t{2} << 20;
  static constexpr std::size_t kColumnBuffer = std::size_t{4} << 10;
  static constexpr std::size_t kMaxColumnBuffer = std::size_t{256} << 10;
  // The buffer for each of `columns` read side by side.
  static std::size_t buffer_for(std::size_t columns);

 private:
  struct Cursor;
  const json* array_;
  std::size_t size_ = 0;
  std::unique_ptr<Cursor> cursor_;
};

using TableWriter = std::function<void(CsvWriter&)>;
struct Table {
  std::string name;
  TableWriter write;
};

// "name [unit]", or the name alone without a unit.
std::string with_unit(std::string name, std::string_view unit);
// The SI unit a field name carries by its suffix (docs/design.md §2), empty when none.
std::string unit_from_suffix(std::string_view field);
// A header name for a field of a result: its unit from the result's "units", else its suffix.
std::string field_header(const json& result, const std::string& field);
// Columns of an array of objects: the preferred fields first, then any others the first row
// has, so fields added later are exported too.
std::vector<std::string> columns_of(const json& rows, std::vector<std::string> preferred);
// One row per object of `rows`: the leading cells, then each column's value (empty if absent).
void write_objects(CsvWriter& w, const json& rows, const std::vector<std::string>& columns,
                   const std::vector<json>& leading = {});
// A time history: one time column, then one column per (representation, coordinate).
void write_history(CsvWriter& w, const std::vector<std::string>& leading_header,
                   const std::vector<std::vector<double>>& leading, const json& responses, const json& units,
                   bool header);
// The numbers of a JSON array (NaN for a non-number).
std::vector<double> doubles(const json& array);
// extremes[rep][coordinate] statistics, with leading cells (e.g. the flight time).
void write_statistics(CsvWriter& w, const json& extremes, const std::vector<json>& leading);
extern const std::vector<std::string> kStatisticsHeader;
void write_points(CsvWriter& w, const json& extremes, const std::vector<json>& leading);
// The ordered excursions with their plotting positions (CR-326 §IV).
void write_excursions(CsvWriter& w, const json& extremes, const std::vector<json>& leading);
void write_ratios(CsvWriter& w, const json& ratios);

}  // namespace csv
}  // namespace aeroresp::api
