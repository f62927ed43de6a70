#pragma once
// Job kind "turbulence_response": each band's responses to continuous lateral
// turbulence (von Karman or Dryden, frozen at the band velocity) with penetration and lift
// growth exact, for every representation: H(f), PSDs, rms, zero-crossing rates, Rice's
// exceedance, the level exceeded with a probability in a duration, ratios against the
// reference representation, the adequacy-of-immersion table and the two-way check of H.
// docs/physics/turbulence.md.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/jobs/job_context.hpp"
#include "api/jobs/job_cost.hpp"
#include "core/aero/growth_functions.hpp"
#include "core/vehicle/vehicle.hpp"
#include "core/wind/turbulence_spectrum.hpp"

namespace aeroresp::api {

// A band of the job as read, before any response is computed.
struct TurbulenceBand {
  const vehicle::VehicleBand* band = nullptr;  // in the setup's vehicle
  std::vector<std::string> coordinates;
  wind::TurbulenceSpectrum spectrum;  // at the band's altitude
  std::size_t states = 0;
};

// The job read once and checked (every refusal at its pointer): what the estimate and the run
// take, so both refuse the same input the same way.
struct TurbulenceSetup {
  std::shared_ptr<const vehicle::Vehicle> vehicle;
  bool inline_vehicle = false;  // job["vehicle"] is an object (its plausibility is warned about)
  std::vector<aero::Representation> reps;
  std::string reference_code;
  aero::Representation reference{};
  wind::TurbulenceForm form{};
  double f_from = 0.0, f_to = 0.0;
  std::size_t count = 0;
  bool logarithmic = true;
  std::vector<double> grid;
  double duration_s = 0.0, probability = 0.0;
  bool with_spectra = true, verify = true;
  std::size_t stride = 1;
  std::optional<std::vector<std::string>> asked_coordinates;  // job["coordinates"], when given
  std::vector<TurbulenceBand> bands;
};

TurbulenceSetup setup_turbulence_response(const nlohmann::json& job);
JobEstimate estimate_turbulence_response(const TurbulenceSetup& setup);
nlohmann::json run_turbulence_response(const TurbulenceSetup& setup, JobContext& context);

// The registry's entries: the job read once, then the estimate or the run.

// `job` has passed schemas/turbulence_response.job.schema.json.
nlohmann::json run_turbulence_response_job(const nlohmann::json& job, JobContext& context);

// The same checks as run_turbulence_response_job, without responding; the work and result size.
JobEstimate estimate_turbulence_response_job(const nlohmann::json& job);

}  // namespace aeroresp::api
