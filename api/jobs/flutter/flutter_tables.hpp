#pragma once
// The CSV tables of a flutter result (flutter solutions); the format is api/outputs/csv_export.hpp's.

#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/csv_writer.hpp"

namespace aeroresp::api::csv {

// The default table first.
std::vector<Table> flutter_tables(const nlohmann::json& result);

}  // namespace aeroresp::api::csv
