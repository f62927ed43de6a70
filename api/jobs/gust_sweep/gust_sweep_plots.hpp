#pragma once
// Figures of a gust_sweep result (Lockheed N-3C-70-2 Figs. 10-11): the maximum gust-induced
// generalized force and the maximum response of the bending mode against the sinusoidal gust
// wavelength, with the resonant wavelength marked; for a coupled sweep also each coordinate's
// maximum per representation.

#include <optional>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/plots/plot_info.hpp"
#include "api/outputs/plots/svg_plot.hpp"

namespace aeroresp::api::plots {

std::vector<PlotInfo> gust_sweep_plots(const nlohmann::json& result);
std::optional<Figure> gust_sweep_figure(const nlohmann::json& result, std::string_view name);

}  // namespace aeroresp::api::plots
