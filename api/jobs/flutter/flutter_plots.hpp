#pragma once
// Figures of a flutter result (MIT/WADC report Figs. 9-13): the V-g diagram (damping needed
// for neutral oscillation of each branch against speed; flutter where a branch crosses g = 0),
// the V-f diagram, and the flutter speed against Mach number when several Mach numbers ran.

#include <optional>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/plots/plot_info.hpp"
#include "api/outputs/plots/svg_plot.hpp"

namespace aeroresp::api::plots {

std::vector<PlotInfo> flutter_plots(const nlohmann::json& result);
std::optional<Figure> flutter_figure(const nlohmann::json& result, std::string_view name);

}  // namespace aeroresp::api::plots
