#include "api/outputs/plots/plot_catalog.hpp"

#include "api/jobs/job_kinds.hpp"
#include "api/outputs/plots/svg_plot.hpp"

namespace aeroresp::api::plots {
namespace {

// The registered kind a result says it is; nothing for anything else.
const JobKind* kind_of(const nlohmann::json& result) {
  if (!result.is_object()) return nullptr;
  const auto it = result.find("kind");
  if (it == result.end() || !it->is_string()) return nullptr;
  return find_job_kind(it->get<std::string>());
}

}  // namespace

std::vector<PlotInfo> plots_for(const nlohmann::json& /*job_request*/, const nlohmann::json& result) {
  const JobKind* kind = kind_of(result);
  if (kind == nullptr || kind->plots == nullptr) return {};
  return kind->plots(result);
}

std::optional<std::string> render_plot(const nlohmann::json& job_request, const nlohmann::json& result,
                                       std::string_view name) {
  const JobKind* kind = kind_of(result);
  if (kind == nullptr || kind->figure == nullptr) return std::nullopt;
  const std::optional<Figure> figure = kind->figure(job_request, result, name);
  if (!figure) return std::nullopt;
  return render_svg(*figure);
}

}  // namespace aeroresp::api::plots
