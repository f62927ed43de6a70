#pragma once
// The job kinds the service runs, one descriptor per kind: each kind's row lives in its folder
// (<kind>_job_kind() in api/jobs/<kind>/<kind>_job.cpp), and api/jobs/job_kinds.cpp lists the rows
// in their order. The runner, the server's request validation, the plots, the CSV export,
// the dashboard's examples follow from it; the kind lists of schemas/job.schema.json and
// tests/fuzz/job.dict are written from it by scripts/generate-kind-lists (`aeroresp kinds`), and
// api/openapi.yaml's Kind enum by scripts/bundle-openapi from the schema files.
//
// A kind lives in its own folder api/jobs/<kind>/ (run, estimate and row, plots, tables); its request and result
// schemas are schemas/<kind>.job.schema.json and schemas/<kind>.result.schema.json.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/csv_writer.hpp"
#include "api/jobs/job_context.hpp"
#include "api/jobs/job_cost.hpp"
#include "api/outputs/plots/plot_info.hpp"
#include "api/outputs/plots/svg_plot.hpp"

namespace aeroresp::api {

// A kind's handler: takes the schema-valid job, returns its result; reports progress and uses
// the cache through `context`.
using JobHandler = nlohmann::json (*)(const nlohmann::json& job, JobContext& context);

struct JobKind {
  std::string_view name;   // the job's "kind"
  std::string_view title;  // one line, as listings show it
  JobHandler run = nullptr;
  // The figures of a result (GET /v1/jobs/{id}/plots) and one of them drawn.
  std::vector<plots::PlotInfo> (*plots)(const nlohmann::json& result) = nullptr;
  std::optional<plots::Figure> (*figure)(const nlohmann::json& request, const nlohmann::json& result,
                                         std::string_view name) = nullptr;
  // The CSV tables of a result, the default first.
  std::vector<csv::Table> (*tables)(const nlohmann::json& result) = nullptr;
  // Example jobs, api/examples/<name>.json; the first is the kind's own (<kind>.json).
  std::vector<std::string_view> examples;
  // The work and result size of a schema-valid job, with every range check its run makes, before
  // it is queued (api/jobs/job_cost.hpp). A kind without one is admitted at its schema. A kind
  // whose work splits says into how many units (JobEstimate::shard_units): the service queues
  // shard jobs of them (api::shard_jobs) and the parent runs with their results in
  // "shard_results".
  JobEstimate (*estimate)(const nlohmann::json& job) = nullptr;

  std::string job_schema() const { return "schemas/" + std::string(name) + ".job.schema.json"; }
  std::string result_schema() const { return "schemas/" + std::string(name) + ".result.schema.json"; }
};

// A figure drawn from the result alone, in the registry's signature (the request unused).
template <std::optional<plots::Figure> (*Draw)(const nlohmann::json&, std::string_view)>
std::optional<plots::Figure> figure_from_result(const nlohmann::json& /*request*/, const nlohmann::json& result,
                                                std::string_view name) {
  return Draw(result, name);
}

// Each kind's row, written in its folder (api/jobs/<kind>/<kind>_job.cpp); job_kind_registry()
// lists them.
JobKind growth_functions_job_kind();
JobKind impulse_response_job_kind();
JobKind extremes_job_kind();
JobKind wind_response_job_kind();
JobKind gust_sweep_job_kind();
JobKind flutter_job_kind();
JobKind lifting_surface_job_kind();
JobKind wind_ensemble_job_kind();
JobKind turbulence_response_job_kind();
JobKind trajectory_response_job_kind();

// Every kind, in the order listings and problems name them.
const std::vector<JobKind>& job_kind_registry();

// The kind called `name`; nothing when there is none.
const JobKind* find_job_kind(std::string_view name);

// "growth_functions, impulse_response, ..." for messages.
std::string job_kind_names_text();

}  // namespace aeroresp::api
