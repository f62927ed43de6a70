#pragma once
// Wind specifications of jobs and of the built-in catalog (docs/physics/winds.md,
// schemas/wind.schema.json) to wind::WindProfile. A spec is one of
//   "profile-1-like"                                       a catalog name
//   {"altitude_m": [...], "wind_mps": [...], "component": "W-E", "max_gap_m": 500}
//   {"altitude_m": [...], "u_mps": [...], "v_mps": [...], "heading_deg": 90, "max_gap_m": 500}
//   {"altitude_m": [...], "speed": [...], "direction_deg": [...], "heading_deg": 90}  ("from" directions)
//   (altitude + altitude_unit "m"/"ft" instead of altitude_m; wind/u/v/speed + speed_unit
//    "m/s"/"kt"/"ft/s" instead of the _mps arrays)
//   {"csv": "altitude_m,wind_mps\n2350,3.1\n...", "component": "W-E", "max_gap_m": 500}
//   {"sounding": "<radiosonde-style whitespace table>", "heading_deg": 90}   (api/inputs/wind_text.hpp)
//   {"builder": "sinusoidal" | "one_minus_cosine" | "quasi_square_wave" | "step", ...,
//    "from_m": ..., "to_m": ..., "step_m": 25}
//   {"model": {"seed": 8116, "from_m": ..., "to_m": ..., "peak_mps": ..., ...}}  (spectral model)
// Object forms may also carry "name", "description" and "source". Errors are ProblemError 422
// "invalid-value" with the JSON pointer of the field (an array element where there is one;
// "<pointer>/csv" or "<pointer>/sounding" with "line L, column C (NAME): " in the detail for
// text), and 404 "unknown-wind" for
// an unknown catalog name.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/wind/wind_profile.hpp"

namespace aeroresp::api {

// `pointer` is where the spec sits in the request (e.g. "/wind"), for errors.
wind::WindProfile parse_wind(const nlohmann::json& spec, const std::string& pointer);
// As parse_wind, but a catalog name shares the catalog's profile instead of copying it.
std::shared_ptr<const wind::WindProfile> resolve_wind(const nlohmann::json& spec, const std::string& pointer);

// What a submission needs of a wind without making it: its altitude range and, for a spectral
// model, every check of its parameters and the cost of generating it (which the worker does,
// under its limits). Other winds are parsed (linear in their text) and kept in `profile`.
struct WindOutline {
  double min_altitude_m = 0.0, max_altitude_m = 0.0;
  double work = 0.0;          // ~microseconds to generate
  double memory_bytes = 0.0;  // held while generating
  // The model's field that drives each ("components" or "max_realization_shift_m").
  std::string work_field, memory_field;
  std::shared_ptr<const wind::WindProfile> profile;  // null for a spectral model
};
WindOutline outline_wind(const nlohmann::json& spec, const std::string& pointer);

// Built-in catalog (api/catalog/winds/*.json, embedded): each document holds the spectral model
// parameters and seed; the table is generated from them once, on first use (thread-safe).
std::vector<std::string> catalog_wind_names();
const nlohmann::json* catalog_wind_document(std::string_view name);               // nullptr if unknown
std::shared_ptr<const wind::WindProfile> catalog_wind(std::string_view name);     // nullptr if unknown

// A spectral model's parameters with {"base": "<catalog wind>"} resolved: the catalog model's
// (or generator model's) parameters overridden by the given ones; a model without base as it is.
nlohmann::json expand_spectral_model(const nlohmann::json& model, const std::string& pointer);

// {"component": ..., "altitude_m": [...], "wind_mps": [...]}: the table form of parse_wind.
nlohmann::json wind_profile_json(const wind::WindProfile& profile);

}  // namespace aeroresp::api
