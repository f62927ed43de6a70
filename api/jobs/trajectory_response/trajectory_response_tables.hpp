#pragma once
// CSV tables of a trajectory_response result: the histories (the default), the maxima, the
// ratios, the frozen stability along the flight, and with compare_frozen the frozen bands'
// maxima against the trajectory's.

#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/csv_writer.hpp"

namespace aeroresp::api::csv {

std::vector<Table> trajectory_response_tables(const nlohmann::json& result);

}  // namespace aeroresp::api::csv
