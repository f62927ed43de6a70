#pragma once
// Figures of a wind_ensemble result: per band and coordinate, the distribution of each ratio
// over the profiles (empirical cumulative probability m/(n+1), as the percentiles are read), and
// the exceedance curves of the observed maxima with the reference's distribution-free confidence
// band (docs/physics/ensembles.md).

#include <optional>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/plots/plot_info.hpp"
#include "api/outputs/plots/svg_plot.hpp"

namespace aeroresp::api::plots {

std::vector<PlotInfo> wind_ensemble_plots(const nlohmann::json& result);
std::optional<Figure> wind_ensemble_figure(const nlohmann::json& result, std::string_view name);

}  // namespace aeroresp::api::plots
