#pragma once
// Figures of a lifting_surface result (docs/physics/lifting-surface.md): chordwise pressure
// jump Delta p/q at five strips (one figure per motion, at the first reduced frequency, real
// and imaginary parts), the steady span load c c_l per rad, and Q_ij against k.

#include <optional>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/plots/plot_info.hpp"
#include "api/outputs/plots/svg_plot.hpp"

namespace aeroresp::api::plots {

std::vector<PlotInfo> lifting_surface_plots(const nlohmann::json& result);
std::optional<Figure> lifting_surface_figure(const nlohmann::json& result, std::string_view name);

}  // namespace aeroresp::api::plots
