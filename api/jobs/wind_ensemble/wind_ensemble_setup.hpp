#pragma once
// A wind_ensemble job read once (docs/design.md, "Each input read once"): the vehicle and the
// bands' or the trajectory's plan, the wind profiles (EnsembleWinds: lists and CSV parsed, a
// generator's model checked), the histories kept and the aggregate's settings. The estimate at
// submission, the shards' per-profile runs and the parent's aggregate take this, never the JSON.

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/inputs/representations_json.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "api/jobs/wind_ensemble/ensemble_winds.hpp"
#include "core/aero/growth_functions.hpp"
#include "core/dynamics/modal_analysis.hpp"
#include "core/response/trajectory_response.hpp"
#include "core/statistics/paired_extremes.hpp"
#include "core/vehicle/vehicle.hpp"

namespace aeroresp::api {

// The vehicle and the representations (their codes and the reference) a plan of either dynamics
// starts from: BandEnsemblePlan's and EnvelopePlan's first members (`band_field` as
// resolve_job_vehicle's: the bands' plan names its flight_times_s, the flight every band).
template <typename Plan>
void read_plan_vehicle_and_representations(const nlohmann::json& job, Plan& plan, std::string_view band_field = {}) {
  plan.vehicle = resolve_job_vehicle(job, band_field);
  JobRepresentations representations = read_job_representations_and_reference(job);
  plan.reps = std::move(representations.reps);
  plan.codes = std::move(representations.codes);
  plan.reference = std::move(representations.reference);
}

// "dynamics": "bands" (the default): every profile through frozen bands.
struct BandEnsemblePlan {
  std::shared_ptr<const vehicle::Vehicle> vehicle;
  std::vector<const vehicle::VehicleBand*> bands;  // job["flight_times_s"], in order
  std::vector<aero::Representation> reps;
  std::vector<std::string> codes, coordinates;
  std::string reference;
  statistics::PairingOptions pairing;
  std::vector<dynamics::Stability> stability;  // per band
};

// "dynamics": "trajectory": every profile flown through the trajectory (trajectory_ensemble.hpp).
struct EnvelopePlan {
  std::shared_ptr<const vehicle::Vehicle> vehicle;
  std::vector<aero::Representation> reps;
  std::vector<std::string> codes, coordinates;
  std::vector<std::string> envelope;  // the load indicators enveloped, in coordinate order
  std::vector<std::string> skipped;   // named stations whose moment cannot be given, and why
  std::string reference;
  response::TrajectorySettings settings;
  std::vector<const vehicle::VehicleBand*> bands;  // the bands the flight's coefficients come from
  double start_altitude_m = 0.0, end_altitude_m = 0.0;
};

// The distributions' settings: job["percentiles"], ["confidence"], ["bootstrap"].
struct EnsembleAggregateOptions {
  double confidence = 0.95;
  std::vector<double> percents;
  std::size_t resamples = 1000;
  std::uint64_t bootstrap_seed = 1;
};

struct WindEnsembleSetup {
  bool inline_vehicle = false;  // job["vehicle"] is an object (its plausibility is warned about)
  std::optional<BandEnsemblePlan> bands;        // set unless trajectory is
  std::optional<EnvelopePlan> trajectory;       // "dynamics": "trajectory"
  std::optional<EnsembleWinds> winds;           // always set: the profiles, in order
  std::set<std::string> keep;                   // job["keep_histories"] (bands only)
  EnsembleAggregateOptions aggregate;

  const EnsembleWinds& profiles() const { return *winds; }
};

// Reads and checks `job` (schema-valid, without the service's "shard" members) in the order the
// refusals have always come: the plan (vehicle, representations, bands or flight, coordinates),
// the profiles, every profile's coverage of the bands' windows or of the flight, the kept ids.
// Throws ProblemError naming the field.
WindEnsembleSetup setup_wind_ensemble(const nlohmann::json& job);

}  // namespace aeroresp::api
