#include "api/jobs/job_kinds.hpp"

namespace aeroresp::api {
namespace {

std::vector<JobKind> make_registry() {
  // Adding a kind: its folder api/jobs/<kind>/ (its row <kind>_job_kind() in <kind>_job.cpp),
  // its two schemas, its example, its row's declaration in job_kinds.hpp and its line here; then
  // scripts/generate-kind-lists.
  return {
      growth_functions_job_kind(),
      impulse_response_job_kind(),
      extremes_job_kind(),
      wind_response_job_kind(),
      gust_sweep_job_kind(),
      flutter_job_kind(),
      lifting_surface_job_kind(),
      wind_ensemble_job_kind(),
      turbulence_response_job_kind(),
      trajectory_response_job_kind(),
  };
}

}  // namespace

const std::vector<JobKind>& job_kind_registry() {
  static const std::vector<JobKind> registry = make_registry();
  return registry;
}

const JobKind* find_job_kind(std::string_view name) {
  for (const JobKind& kind : job_kind_registry()) {
    if (kind.name == name) return &kind;
  }
  return nullptr;
}

std::string job_kind_names_text() {
  std::string text;
  for (const JobKind& kind : job_kind_registry()) {
    if (!text.empty()) text += ", ";
    text += kind.name;
  }
  return text;
}

}  // namespace aeroresp::api
