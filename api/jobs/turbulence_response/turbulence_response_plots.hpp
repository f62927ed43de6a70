#pragma once
// Figures of a turbulence_response result, per band and coordinate: |H(f)| of every
// representation (log-log), the response PSDs with the input spectrum's shape, and Rice's
// exceedance curves N(y) = N0 exp(-y^2 / 2 sigma^2) with the level exceeded marked.
// Names: "h_<coordinate>_<t>s", "psd_<coordinate>_<t>s", "exceedance_<coordinate>_<t>s".

#include <optional>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/plots/plot_info.hpp"
#include "api/outputs/plots/svg_plot.hpp"

namespace aeroresp::api::plots {

std::vector<PlotInfo> turbulence_response_plots(const nlohmann::json& result);
std::optional<Figure> turbulence_response_figure(const nlohmann::json& result, std::string_view name);

}  // namespace aeroresp::api::plots
