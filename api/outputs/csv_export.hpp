#pragma once
// Every history and table of a job result as CSV (RFC 4180: comma separated, CRLF line ends,
// fields with a comma, quote or line break quoted and inner quotes doubled). The first row is
// the header; a column with a unit says it in brackets, e.g. "PWLG eta1 [m at the gimbal per
// (m/s)*s of wind]". Numbers are written in the shortest form that reads back to the same
// double; a missing value (null) is an empty field. A text field that begins with =, +, -, @, a
// tab or a carriage return is written as "'<text>" (quoted, with a leading apostrophe), so that a
// spreadsheet never evaluates it as a formula (OWASP CSV injection); numbers, negative ones too,
// are never text fields and stay numbers.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/csv_writer.hpp"  // csv_field

namespace aeroresp::api {

// The tables a result has, the default (its main history) first. Empty for a kind without
// tables or a value that is not a result.
std::vector<std::string> csv_tables(const nlohmann::json& result);

// The table as CSV text; nothing when the result has no such table.
std::optional<std::string> render_csv(const nlohmann::json& result, std::string_view table);

// The same text given to `sink` in pieces as it is produced (about csv::CsvWriter::kFlushBytes
// each), so a table of many megabytes is never held whole; false (and nothing written) when the
// result has no such table.
bool write_csv(const nlohmann::json& result, std::string_view table, const csv::CsvWriter::Sink& sink);

}  // namespace aeroresp::api
