#pragma once
// Figures of an impulse_response result (CR-326 Figs. 7-24): the impulsive or indicial response
// of each coordinate over the record, the representations II, PP and PWLG overlaid.

#include <optional>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/plots/plot_info.hpp"
#include "api/outputs/plots/svg_plot.hpp"

namespace aeroresp::api::plots {

std::vector<PlotInfo> response_plots(const nlohmann::json& result);
std::optional<Figure> response_figure(const nlohmann::json& result, std::string_view name);

}  // namespace aeroresp::api::plots
