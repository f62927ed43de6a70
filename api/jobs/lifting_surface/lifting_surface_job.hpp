#pragma once
// Job kind "lifting_surface" (docs/physics/lifting-surface.md): the unsteady
// supersonic lifting-surface aerodynamics of a trapezoidal planform by the Mach box method,
// alone: steady lift and moment slopes and centre of pressure of the whole mirrored wing (with
// their convergence in box count), the span load, the generalized aerodynamic forces Q_ij(k)
// of rigid plunge and pitch or of a flutter model's assumed modes, and pressure-jump
// distributions.

#include <nlohmann/json.hpp>

#include "api/jobs/job_context.hpp"
#include "api/jobs/job_cost.hpp"

namespace aeroresp::api {

// `job` has passed schemas/lifting_surface.job.schema.json. A non-physical planform, a Mach
// number <= 1, a negative reduced frequency, model modes without a model or a grid too large
// to march are ProblemError 422 "invalid-value" at the field's JSON pointer; an unknown
// catalog surface is 404 "unknown-surface" at /model/catalog.
nlohmann::json run_lifting_surface_job(const nlohmann::json& job, JobContext& context);

// The same checks as run_lifting_surface_job, without marching; the work and result size.
JobEstimate estimate_lifting_surface_job(const nlohmann::json& job);

}  // namespace aeroresp::api
