#pragma once
// Figures of a growth_functions result (CR-326 Figs. 1-6): the normal force N, the moment M
// about the c.g. and each generalized bending force Q_m against time after the nose meets the
// gust, the representations PWLG, PP and II overlaid.

#include <optional>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/plots/plot_info.hpp"
#include "api/outputs/plots/svg_plot.hpp"

namespace aeroresp::api::plots {

std::vector<PlotInfo> growth_function_plots(const nlohmann::json& result);
std::optional<Figure> growth_function_figure(const nlohmann::json& result, std::string_view name);

}  // namespace aeroresp::api::plots
