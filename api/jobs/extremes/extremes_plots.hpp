#pragma once
// Figures of extreme-excursion statistics (CR-326 §IV): the probability plot of the ordered
// excursions against the reduced variate with the fitted line (Figs. 34-35, 42-89), and the
// selected envelope points on the response record (Figs. 25-33). The builders are shared with
// the wind_response figures; extremes_plots/extremes_figure serve an extremes result, whose
// sampled records come from the job request.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/plots/plot_info.hpp"
#include "api/outputs/plots/svg_plot.hpp"

namespace aeroresp::api::plots {

// One representation's statistics, as excursion_statistics_json writes them
// ({"points", "excursions", "gumbel": {"a", "b"}, "count", ...}).
struct LabelledStatistics {
  std::string code;
  const nlohmann::json* statistics;
};

// Ordered excursions x_m at the reduced variate y_m = -ln(-ln(m/(n+1))), each representation's
// line x = a + b y from y_1 to y_n, and the cumulative probability along the top.
Figure excursion_probability_figure(std::string title, std::string subtitle, std::string unit,
                                    const std::vector<LabelledStatistics>& sets);

// One representation's record (may be empty when only the points are known) and its selected
// envelope points.
struct LabelledRecord {
  std::string code;
  std::vector<double> altitude_m, values;
  const nlohmann::json* statistics = nullptr;  // null: no points to mark
};

// Responses against altitude, the selected maxima and minima marked.
Figure envelope_figure(std::string title, std::string subtitle, std::string y_label,
                       std::string unit, const std::vector<LabelledRecord>& records);

std::vector<PlotInfo> extremes_plots(const nlohmann::json& result);
std::optional<Figure> extremes_figure(const nlohmann::json& job_request, const nlohmann::json& result,
                                      std::string_view name);

}  // namespace aeroresp::api::plots
