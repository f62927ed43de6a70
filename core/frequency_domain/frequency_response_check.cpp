#include "core/frequency_domain/frequency_response_check.hpp"

#include <algorithm>

#include "core/dynamics/equations_of_motion.hpp"
#include "core/dynamics/gust_entry_response.hpp"
#include "core/frequency_domain/forcing_transform.hpp"
#include "core/frequency_domain/frequency_response.hpp"
#include "core/frequency_domain/impulse_response_transform.hpp"
#include "core/response/output_coordinates.hpp"
#include "core/frequency_domain/turbulence_response.hpp"

namespace aeroresp::response {

std::vector<double> frequency_check_points(const std::vector<double>& grid) {
  const double top = std::min(grid.back(), 12.0) > grid.front() ? std::min(grid.back(), 12.0) : grid.back();
  return frequency_grid(grid.front(), top, 16, true);
}

FrequencyResponseCheck check_frequency_response(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
                                                const std::vector<aero::Representation>& representations,
                                                const std::vector<std::string>& coordinates,
                                                const std::vector<double>& grid, const ImpulseResponses& kernels) {
  const auto model = dynamics::assemble_equations_of_motion(band, vehicle.body);
  const auto sys = model.state_space();
  const auto growth = dynamics::band_growth_functions(vehicle, band);
  const auto outputs = output_map(model, band, coordinates, vehicle.stations);
  FrequencyResponseCheck check;
  check.frequency_hz = frequency_check_points(grid);
  const auto& f = check.frequency_hz;
  check.agrees = true;
  for (const auto rep : representations) {
    const auto u = impulsive_forcing_transform(model, growth, rep, f);
    const auto modal = frequency_response(sys, outputs, u, f);
    const auto lu = resolvent_frequency_response(sys, outputs, u, f);
    const auto td = impulsive_response_transform(model, sys, growth, rep, kernels.at(rep), outputs, f);
    double worst_td = 0.0, worst_lu = 0.0;
    for (Eigen::Index i = 0; i < modal.rows(); ++i) {
      const double scale = modal.row(i).cwiseAbs().maxCoeff();
      if (!(scale > 0.0)) continue;
      worst_td = std::max(worst_td, (td.response.row(i) - modal.row(i)).cwiseAbs().maxCoeff() / scale);
      worst_lu = std::max(worst_lu, (lu.row(i) - modal.row(i)).cwiseAbs().maxCoeff() / scale);
    }
    check.impulsive_response_transform[rep] = worst_td;
    check.lu_resolvent[rep] = worst_lu;
    check.agrees = check.agrees && worst_td <= FrequencyResponseCheck::kTolerance &&
                   worst_lu <= FrequencyResponseCheck::kTolerance;
  }
  check.record_s = kernels.begin()->second.trajectory.time_s.back();
  return check;
}

}  // namespace aeroresp::response
