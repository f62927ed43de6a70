#include "core/response/direct_wind_response.hpp"

#include <algorithm>
#include <cmath>

#include "core/dynamics/exact_integrator.hpp"
#include "core/numerics/gauss_legendre.hpp"
#include "core/response/output_coordinates.hpp"

namespace aeroresp::response {
namespace {

// The wind as the record sees it: zero before t = 0, held at the table's top above it.
struct DirectRecordWind {
  const wind::WindProfile* wind = nullptr;
  AltitudeTime map;
  double operator()(double t) const {
    return t < 0.0 ? 0.0 : wind->at(std::min(map.altitude_m(t), wind->max_altitude_m()));
  }
};

// Gauss-Legendre nodes and weights in s over [0, settle] (ascending, as the growth series wants
// them), eight per panel of at most dt/2, the panels split at the penetration events (the
// impulsive growth functions are smooth between them). None for II, whose impulse is a delta.
struct DirectQuadrature {
  std::vector<double> nodes, weights;
};

DirectQuadrature direct_impulse_quadrature(const aero::GrowthFunctions& growth, aero::Representation rep, double dt) {
  DirectQuadrature quadrature;
  if (rep == aero::Representation::InstantaneousImmersion) return quadrature;
  const double settle = growth.settle_time_s(rep);
  std::vector<double> breaks{0.0, settle};
  const auto events = growth.events();
  for (double t : events.region_entry_s) breaks.push_back(t);
  for (double t : events.region_exit_s) breaks.push_back(t);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end(), [](double a, double b) { return b - a < 1e-12; }), breaks.end());
  const auto& rule = numerics::gauss_legendre(8);
  for (std::size_t b = 0; b + 1 < breaks.size() && breaks[b] < settle; ++b) {
    const double lo = breaks[b], hi = std::min(breaks[b + 1], settle);
    const int panels = std::max(1, static_cast<int>(std::ceil((hi - lo) / (0.5 * dt))));
    for (int p = 0; p < panels; ++p) {
      const double a = lo + (hi - lo) * p / panels, c = lo + (hi - lo) * (p + 1) / panels;
      for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
        quadrature.nodes.push_back(0.5 * (a + c) + 0.5 * (c - a) * rule.nodes[k]);
        quadrature.weights.push_back(0.5 * (c - a) * rule.weights[k]);
      }
    }
  }
  // Gauss nodes come in descending order within a panel.
  std::vector<std::size_t> order(quadrature.nodes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return quadrature.nodes[a] < quadrature.nodes[b]; });
  DirectQuadrature sorted;
  for (auto i : order) {
    sorted.nodes.push_back(quadrature.nodes[i]);
    sorted.weights.push_back(quadrature.weights[i]);
  }
  return sorted;
}

// u = [N, M, Q_1..Q_n, alpha_w] at t_0, t_0 + dt/2, t_1, ... (the quadratic hold's layout):
// the wind convolved with the impulsive growth functions by the quadrature (II: the steady
// forces times the wind), and the flow sensor's alpha_w = v / U (Table VII row 18).
Eigen::MatrixXd direct_wind_forces(const aero::GrowthFunctions& growth, aero::Representation rep,
                                   const DirectQuadrature& quadrature, const DirectRecordWind& wind_at,
                                   const vehicle::VehicleBand& band, Eigen::Index inputs, std::size_t samples, double dt) {
  const auto modes = band.bending_modes.size();
  const auto& nodes = quadrature.nodes;
  const auto& weights = quadrature.weights;
  const auto kernel = growth.series(rep, aero::WindInput::Impulse, nodes);
  const auto immersed = growth.immersion_impulse_weights();
  const Eigen::Index m = inputs;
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
    u(m - 1, c) = wind_at(t) / band.velocity_mps;
  }
  return u;
}

// Any output coordinate at the window's samples: y = c x + a z'' + d v, z'' from the rates
// x' = F x + G u (the forcing enters the accelerations directly here: no delta to carry,
// unlike the Duhamel route).
std::map<std::string, std::vector<double>> direct_window_outputs(const vehicle::Vehicle& vehicle,
                                                                 const vehicle::VehicleBand& band,
                                                                 const dynamics::SecondOrderModel& model,
                                                                 const dynamics::Trajectory& tr,
                                                                 const std::vector<std::string>& coordinates,
                                                                 const ConvolutionGrid& grid, const DirectRecordWind& wind_at) {
  const auto window_samples = grid.window_samples();
  const auto n = static_cast<Eigen::Index>(model.size());
  std::map<std::string, std::vector<double>> out;
  for (const auto& name : coordinates) {
    const auto c = output_coordinate(model, band, name, vehicle.stations);
    if (!c) throw std::invalid_argument(*coordinate_problem(model, band, vehicle.stations, name));
    auto& series = out[name];
    for (std::size_t k : window_samples) {
      const auto col = static_cast<Eigen::Index>(k);
      double y = c->state_row.dot(tr.states.col(col)) + c->wind_feedthrough * wind_at(tr.time_s[k]);
      if (c->has_acceleration()) y += c->acceleration_row.dot(tr.rates.col(col).tail(n));
      series.push_back(y);
    }
  }
  return out;
}

}  // namespace

std::map<std::string, std::vector<double>> direct_wind_response(const vehicle::Vehicle& vehicle,
                                                                 const vehicle::VehicleBand& band,
                                                                 const wind::WindProfile& wind,
                                                                 aero::Representation rep,
                                                                 const std::vector<std::string>& coordinates,
                                                                 const WindResponseOptions& settings) {
  const auto grid = convolution_grid(band, band_window(band), wind, settings.max_step_s);
  const double dt = grid.step_s;
  const DirectRecordWind wind_at{&wind, grid.map};

  const auto model = dynamics::assemble_equations_of_motion(band, vehicle.body);
  const auto sys = model.state_space();
  const aero::GrowthFunctions growth = dynamics::band_growth_functions(vehicle, band);

  const DirectQuadrature quadrature = direct_impulse_quadrature(growth, rep, dt);
  const Eigen::MatrixXd u = direct_wind_forces(growth, rep, quadrature, wind_at, band,
                                               static_cast<Eigen::Index>(model.inputs.size()), grid.samples, dt);
  std::vector<double> times(grid.samples);
  for (std::size_t k = 0; k < grid.samples; ++k) times[k] = k * dt;
  const auto tr = dynamics::integrate_exact_quadratic_hold(sys, Eigen::VectorXd::Zero(sys.F.rows()), times, u, true);
  return direct_window_outputs(vehicle, band, model, tr, coordinates, grid, wind_at);
}

}  // namespace aeroresp::response
