#pragma once
// Job kind "flutter" (MIT/WADC seed App. I; docs/design.md §1.11; docs/physics/flutter-surfaces.md):
// a typical section, a swept cantilever surface given inline, or a catalog SWS stabilizer
// ("model": {"catalog": "sws-3d-87"}), solved by the k (V-g) or p-k method over a speed range
// at each Mach number. Every branch and every zero of its damping is reported; for a catalog
// surface the result adds what was measured and the computed/measured ratios.

#include <nlohmann/json.hpp>

#include "api/jobs/job_context.hpp"
#include "api/jobs/job_cost.hpp"

namespace aeroresp::api {

// `job` has passed schemas/flutter.job.schema.json. Non-physical values (mu <= 0,
// r_alpha <= 0 or r_alpha^2 <= x_alpha^2, an empty or reversed speed range, a Mach number at
// which the chosen theory does not hold, missing frequencies or stiffnesses, ...) are
// ProblemError 422 "invalid-value" at the field's JSON pointer; an unknown catalog surface
// is 404 "unknown-surface" at /model/catalog.
nlohmann::json run_flutter_job(const nlohmann::json& job, JobContext& context);

// The same checks as run_flutter_job, without solving; the work and result size it would take.
JobEstimate estimate_flutter_job(const nlohmann::json& job);

}  // namespace aeroresp::api
