#include "api/jobs/job_kinds.hpp"

#include "api/jobs/extremes/extremes_job.hpp"
#include "api/jobs/extremes/extremes_plots.hpp"
#include "api/jobs/extremes/extremes_tables.hpp"
#include "api/jobs/flutter/flutter_job.hpp"
#include "api/jobs/flutter/flutter_plots.hpp"
#include "api/jobs/flutter/flutter_tables.hpp"
#include "api/jobs/growth_functions/growth_functions_job.hpp"
#include "api/jobs/growth_functions/growth_functions_plots.hpp"
#include "api/jobs/growth_functions/growth_functions_tables.hpp"
#include "api/jobs/gust_sweep/gust_sweep_job.hpp"
#include "api/jobs/gust_sweep/gust_sweep_plots.hpp"
#include "api/jobs/gust_sweep/gust_sweep_tables.hpp"
#include "api/jobs/impulse_response/impulse_response_job.hpp"
#include "api/jobs/impulse_response/impulse_response_plots.hpp"
#include "api/jobs/impulse_response/impulse_response_tables.hpp"
#include "api/jobs/lifting_surface/lifting_surface_job.hpp"
#include "api/jobs/lifting_surface/lifting_surface_plots.hpp"
#include "api/jobs/lifting_surface/lifting_surface_tables.hpp"
#include "api/jobs/turbulence_response/turbulence_response_job.hpp"
#include "api/jobs/turbulence_response/turbulence_response_plots.hpp"
#include "api/jobs/turbulence_response/turbulence_response_tables.hpp"
#include "api/jobs/trajectory_response/trajectory_response_job.hpp"
#include "api/jobs/trajectory_response/trajectory_response_plots.hpp"
#include "api/jobs/trajectory_response/trajectory_response_tables.hpp"
#include "api/jobs/wind_ensemble/wind_ensemble_job.hpp"
#include "api/jobs/wind_ensemble/wind_ensemble_plots.hpp"
#include "api/jobs/wind_ensemble/wind_ensemble_tables.hpp"
#include "api/jobs/wind_response/wind_response_job.hpp"
#include "api/jobs/wind_response/wind_response_plots.hpp"
#include "api/jobs/wind_response/wind_response_tables.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

// Figures that need only the result, in the registry's signature.
template <std::optional<plots::Figure> (*Draw)(const json&, std::string_view)>
std::optional<plots::Figure> from_result(const json& /*request*/, const json& result, std::string_view name) {
  return Draw(result, name);
}

std::vector<JobKind> make_registry() {
  // Adding a kind: its folder api/jobs/<kind>/, its two schemas, its example, and a row here.
  return {
      {"growth_functions", "Growth functions of N, M and Q_m for a unit step or impulse wind (CR-326 §III.B)",
       &run_growth_functions_job, &plots::growth_function_plots, &from_result<plots::growth_function_figure>,
       &growth_functions_tables, {"growth_functions", "growth_functions_impulse"}, &estimate_growth_functions_job},
      {"impulse_response", "Impulsive or indicial responses of a band's coupled model (CR-326 §III.C)",
       &run_impulse_response_job, &plots::response_plots, &from_result<plots::response_figure>,
       &impulse_response_tables, {"impulse_response"}, &estimate_impulse_response_job},
      {"extremes", "Envelope extremes and ratios of given response points (CR-326 §IV)", &run_extremes_job,
       &plots::extremes_plots, &plots::extremes_figure, &extremes_tables, {"extremes"}, &estimate_extremes_job},
      {"wind_response", "Responses to a wind profile over Table II's windows, extremes and ratios (CR-326 §III.D, §IV)",
       &run_wind_response_job, &plots::wind_response_plots, &from_result<plots::wind_response_figure>,
       &wind_response_tables, {"wind_response"}, &estimate_wind_response_job},
      {"gust_sweep", "Sinusoidal gust wavelength sweeps for resonance (Lockheed N-3C-70-2)", &run_gust_sweep_job,
       &plots::gust_sweep_plots, &from_result<plots::gust_sweep_figure>, &gust_sweep_tables,
       {"gust_sweep", "gust_sweep_coupled"}, &estimate_gust_sweep_job},
      {"flutter", "Flutter of typical sections and swept surfaces, k and p-k (MIT/WADC 1957)", &run_flutter_job,
       &plots::flutter_plots, &from_result<plots::flutter_figure>, &flutter_tables,
       {"flutter", "flutter_flap", "flutter_surface"}, &estimate_flutter_job},
      {"lifting_surface", "Unsteady supersonic lifting-surface aerodynamics by the Mach box method", &run_lifting_surface_job,
       &plots::lifting_surface_plots, &from_result<plots::lifting_surface_figure>, &lifting_surface_tables,
       {"lifting_surface"}, &estimate_lifting_surface_job},
      {"wind_ensemble", "Penetration statistics over many wind profiles: summaries, percentiles, ratio distributions",
       &run_wind_ensemble_job, &plots::wind_ensemble_plots, &from_result<plots::wind_ensemble_figure>,
       &wind_ensemble_tables, {"wind_ensemble", "wind_ensemble_trajectory"}, &estimate_wind_ensemble_job},
      {"turbulence_response", "Continuous turbulence (von Karman, Dryden) with penetration: |H|, PSDs, rms, N0, exceedance",
       &run_turbulence_response_job, &plots::turbulence_response_plots,
       &from_result<plots::turbulence_response_figure>, &turbulence_response_tables, {"turbulence_response"},
       &estimate_turbulence_response_job},
      {"trajectory_response", "Flight through a wind with coefficients interpolated along the trajectory (or frozen at a band)",
       &run_trajectory_response_job, &plots::trajectory_response_plots,
       &from_result<plots::trajectory_response_figure>, &trajectory_response_tables, {"trajectory_response"},
       &estimate_trajectory_response_job},
  };
}

}  // namespace

const std::vector<JobKind>& job_kind_registry() {
  static const std::vector<JobKind> registry = make_registry();
  return registry;
}

const JobKind* find_job_kind(std::string_view name) {
  for (const JobKind& kind : job_kind_registry()) {
    if (kind.name == name) return &kind;
  }
  return nullptr;
}

std::string job_kind_names_text() {
  std::string text;
  for (const JobKind& kind : job_kind_registry()) {
    if (!text.empty()) text += ", ";
    text += kind.name;
  }
  return text;
}

}  // namespace aeroresp::api
