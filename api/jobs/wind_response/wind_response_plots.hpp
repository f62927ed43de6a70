#pragma once
// Figures of a wind_response result: each band's responses against altitude with the selected
// envelope extremes marked (CR-326 Figs. 25-33), each band's extreme-excursion probability plot
// (Figs. 34-35, 42-89), and the local average and maximum responses against flight time over
// the bands (Figs. 90-99).

#include <optional>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/plots/plot_info.hpp"
#include "api/outputs/plots/svg_plot.hpp"

namespace aeroresp::api::plots {

std::vector<PlotInfo> wind_response_plots(const nlohmann::json& result);
std::optional<Figure> wind_response_figure(const nlohmann::json& result, std::string_view name);

}  // namespace aeroresp::api::plots
