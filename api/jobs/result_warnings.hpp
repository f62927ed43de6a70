#pragma once
// The `warnings` every result carries ([{"code", "pointer", "detail"}], empty when none) and
// the stability of a band's model (docs/physics/plausibility.md). Codes:
//   unstable-band           a band's system has a root with Re(lambda) > 0: its statistics are null
//   implausible-vehicle     a mass, inertia or frequency impossible for the body's size
//   inconsistent-mode-data  a mode's moment table does not belong to its frequency
//   bending-moment-elastic-only  a bending_moment@ is the modes' share, not the total moment
// (and the kinds' own: flutter's p-k diagnostics).

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/dynamics/equations_of_motion.hpp"
#include "core/dynamics/modal_analysis.hpp"
#include "core/vehicle/vehicle.hpp"

namespace aeroresp::api {

nlohmann::json warning_json(const std::string& code, const std::string& pointer, const std::string& detail);

// The band's roots and whether they decay (dynamics::stability).
dynamics::Stability band_stability(const dynamics::SecondOrderModel& model);
// {"stable", "max_real_part_per_s"}.
nlohmann::json stability_json(const dynamics::Stability& s);
// Why an unstable band's statistics are null, naming the root.
std::string unstable_reason(const dynamics::Stability& s, double flight_time_s);
// Appends the unstable-band warning at `pointer` (the job's field that picked the band).
void add_unstable_band_warning(nlohmann::json& warnings, const dynamics::Stability& s, double flight_time_s,
                               const std::string& pointer);

// implausible-vehicle and inconsistent-mode-data for the bands `bands` of the job's vehicle, at
// /vehicle/bands/<i>/<field> for an inline vehicle. A catalog vehicle is checked by its tests.
void add_vehicle_warnings(nlohmann::json& warnings, const nlohmann::json& job, const vehicle::Vehicle& vehicle,
                          const std::vector<const vehicle::VehicleBand*>& bands);
// The same for a setup that has read the job: `inline_vehicle` whether job["vehicle"] is an object.
void add_vehicle_warnings(nlohmann::json& warnings, bool inline_vehicle, const vehicle::Vehicle& vehicle,
                          const std::vector<const vehicle::VehicleBand*>& bands);

// What a bending_moment@S coordinate holds and leaves out (the mode-displacement moment is the
// bending modes' share only), for the result's `descriptions`; nothing for other names.
std::optional<std::string> coordinate_description(const std::string& name);
// For each bending_moment@ among `coordinates` (at `pointer`/<i>): its description under
// descriptions[name] and a bending-moment-elastic-only warning naming the gap.
void add_bending_moment_notes(nlohmann::json& descriptions, nlohmann::json& warnings,
                              const std::vector<std::string>& coordinates, const std::string& pointer);

}  // namespace aeroresp::api
