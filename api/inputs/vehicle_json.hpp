#pragma once
// The vehicle JSON of the catalog and of inline job vehicles (docs/catalog/saturn-c5-like.md
// describes the fields) to core::vehicle::Vehicle. Field errors are ProblemError 422
// "invalid-value" with the JSON pointer of the field.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/vehicle/vehicle.hpp"

namespace aeroresp::api {

// `pointer` is where the vehicle object sits in the request (e.g. "/vehicle"), for errors.
vehicle::Vehicle parse_vehicle(const nlohmann::json& document, const std::string& pointer);

// Built-in catalog (api/catalog/vehicles/*.json, embedded in the binary), parsed once.
std::vector<std::string> catalog_vehicle_names();
std::shared_ptr<const vehicle::Vehicle> catalog_vehicle(std::string_view name);  // nullptr if unknown
const nlohmann::json* catalog_vehicle_document(std::string_view name);            // nullptr if unknown

// The vehicle a job names at job["vehicle"] (catalog name or inline object): 404
// "unknown-vehicle" for an unknown name. A job that runs only the bands at job[band_field]
// (a flight time or an array of them) names that field: of a catalog vehicle it then gets
// those bands alone (every band when a time is no band's, for the problem that lists them).
std::shared_ptr<const vehicle::Vehicle> resolve_job_vehicle(const nlohmann::json& job,
                                                            std::string_view band_field = {});
// The band at job[field] (a flight time): 422 "unknown-band" listing the available times.
const vehicle::VehicleBand& resolve_band(const vehicle::Vehicle& v, const nlohmann::json& job,
                                         std::string_view field = "flight_time_s");
// The band at `flight_time_s`, read at `pointer` (e.g. "/flight_times_s/2"): the same problem.
const vehicle::VehicleBand& resolve_band_at(const vehicle::Vehicle& v, double flight_time_s, const std::string& pointer);

}  // namespace aeroresp::api
