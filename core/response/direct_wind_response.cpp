#include "core/response/direct_wind_response.hpp"

#include <algorithm>
#include <cmath>

#include "core/dynamics/exact_integrator.hpp"
#include "core/numerics/gauss_legendre.hpp"
#include "core/response/output_coordinates.hpp"

namespace aeroresp::response {

std::map<std::string, std::vector<double>> direct_wind_response(const vehicle::Vehicle& vehicle,
                                                                 const vehicle::VehicleBand& band,
                                                                 const wind::WindProfile& wind,
                                                                 aero::Representation rep,
                                                                 const std::vector<std::string>& coordinates,
                                                                 const WindResponseOptions& settings) {
  const auto w = band_window(band);
  const auto grid = convolution_grid(band, w, wind, settings.max_step_s);
  const auto& map = grid.map;
  const double dt = grid.step_s;
  const std::size_t samples = grid.samples;
  const auto wind_at = [&](double t) { return t < 0.0 ? 0.0 : wind.at(std::min(map.altitude_m(t), wind.max_altitude_m())); };

  const auto model = dynamics::assemble_equations_of_motion(band, vehicle.body);
  const auto sys = model.state_space();
  const aero::GrowthFunctions growth = dynamics::band_growth_functions(vehicle, band);
  const auto m = static_cast<Eigen::Index>(model.inputs.size());
  const auto modes = band.bending_modes.size();

  // Quadrature nodes in s over [0, settle], panels split at the penetration events.
  std::vector<double> nodes, weights;
  if (rep != aero::Representation::InstantaneousImmersion) {
    const double settle = growth.settle_time_s(rep);
    std::vector<double> breaks{0.0, settle};
    const auto e = growth.events();
    for (double t : e.region_entry_s) breaks.push_back(t);
    for (double t : e.region_exit_s) breaks.push_back(t);
    std::sort(breaks.begin(), breaks.end());
    breaks.erase(std::unique(breaks.begin(), breaks.end(), [](double a, double b) { return b - a < 1e-12; }),
                 breaks.end());
    const auto& rule = numerics::gauss_legendre(8);
    for (std::size_t b = 0; b + 1 < breaks.size() && breaks[b] < settle; ++b) {
      const double lo = breaks[b], hi = std::min(breaks[b + 1], settle);
      const int panels = std::max(1, static_cast<int>(std::ceil((hi - lo) / (0.5 * dt))));
      for (int p = 0; p < panels; ++p) {
        const double a = lo + (hi - lo) * p / panels, c = lo + (hi - lo) * (p + 1) / panels;
        for (std::size_t q = 0; q < rule.nodes.size(); ++q) {
          nodes.push_back(0.5 * (a + c) + 0.5 * (c - a) * rule.nodes[q]);
          weights.push_back(0.5 * (c - a) * rule.weights[q]);
        }
      }
    }
  }
  {  // the growth series wants ascending times (Gauss nodes come in descending order)
    std::vector<std::size_t> order(nodes.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return nodes[a] < nodes[b]; });
    std::vector<double> n2, w2;
    for (auto i : order) { n2.push_back(nodes[i]); w2.push_back(weights[i]); }
    nodes = std::move(n2);
    weights = std::move(w2);
  }
  const auto kernel = growth.series(rep, aero::WindInput::Impulse, nodes);
  const auto immersed = growth.immersion_impulse_weights();

  // u at t_0, t_0 + dt/2, t_1, ... (the quadratic hold's layout).
  std::vector<double> times(samples);
  for (std::size_t k = 0; k < samples; ++k) times[k] = k * dt;
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(m, static_cast<Eigen::Index>(2 * samples - 1));
  for (Eigen::Index c = 0; c < u.cols(); ++c) {
    const double t = 0.5 * dt * static_cast<double>(c);
    if (rep == aero::Representation::InstantaneousImmersion) {
      const double v = wind_at(t);
      u(0, c) = immersed.normal_force * v;
      u(1, c) = immersed.moment * v;
      for (std::size_t q = 0; q < modes; ++q) u(2 + static_cast<Eigen::Index>(q), c) = immersed.modal[q] * v;
    } else {
      for (std::size_t j = 0; j < nodes.size() && nodes[j] <= t; ++j) {
        const double wv = weights[j] * wind_at(t - nodes[j]);
        u(0, c) += kernel.normal_force[j] * wv;
        u(1, c) += kernel.moment[j] * wv;
        for (std::size_t q = 0; q < modes; ++q) u(2 + static_cast<Eigen::Index>(q), c) += kernel.modal[q][j] * wv;
      }
    }
    u(m - 1, c) = wind_at(t) / band.velocity_mps;  // the flow sensor's alpha_w (Table VII row 18)
  }
  const auto tr = dynamics::integrate_exact_quadratic_hold(sys, Eigen::VectorXd::Zero(sys.F.rows()), times, u, true);

  // Any output coordinate: y = c x + a z'' + d v, z'' from the rates x' = F x + G u (the forcing
  // enters the accelerations directly here: no delta to carry, unlike the Duhamel route).
  const auto window_samples = grid.window_samples();
  const auto n = static_cast<Eigen::Index>(model.size());
  std::map<std::string, std::vector<double>> out;
  for (const auto& name : coordinates) {
    const auto c = output_coordinate(model, band, name, vehicle.stations);
    if (!c) throw std::invalid_argument(*coordinate_problem(model, band, vehicle.stations, name));
    auto& series = out[name];
    for (std::size_t k : window_samples) {
      const auto col = static_cast<Eigen::Index>(k);
      double y = c->state_row.dot(tr.states.col(col)) + c->wind_feedthrough * wind_at(times[k]);
      if (c->has_acceleration()) y += c->acceleration_row.dot(tr.rates.col(col).tail(n));
      series.push_back(y);
    }
  }
  return out;
}

}  // namespace aeroresp::response
