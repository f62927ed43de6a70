#pragma once
// The figures the service draws for a job's result, by result kind: which exist (for
// GET /v1/jobs/{id}/plots) and one drawn as SVG (GET /v1/jobs/{id}/plots/{name}.svg).
// Pure functions of the stored request and result.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/plots/plot_info.hpp"

namespace aeroresp::api::plots {

// Empty for a result kind without figures (or not a result object).
std::vector<PlotInfo> plots_for(const nlohmann::json& job_request, const nlohmann::json& result);

// The SVG text of the plot `name`; nothing when the result has no such plot.
std::optional<std::string> render_plot(const nlohmann::json& job_request, const nlohmann::json& result,
                                       std::string_view name);

}  // namespace aeroresp::api::plots
