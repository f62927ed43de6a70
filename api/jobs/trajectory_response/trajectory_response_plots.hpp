#pragma once
// Figures of a trajectory_response result: each coordinate's histories against flight time and
// against altitude, one line per representation, the bands' times (or altitudes) marked, and
// the frozen bands' responses overlaid when the job asked for them (compare_frozen); the frozen
// state matrix's largest real part at the band times.

#include <optional>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/plots/plot_info.hpp"
#include "api/outputs/plots/svg_plot.hpp"

namespace aeroresp::api::plots {

std::vector<PlotInfo> trajectory_response_plots(const nlohmann::json& result);
std::optional<Figure> trajectory_response_figure(const nlohmann::json& result, std::string_view name);

}  // namespace aeroresp::api::plots
