#pragma once
// The response quantities a job may ask for, defined once: the model's own coordinates and the
// load indicators built from them, each a row over the state x = [z; z'] plus a feedthrough of
// the wind v at the nose (m/s) — y = c x + d v — with its unit.
//
// Load indicators (docs/physics/turbulence.md):
//   alpha         rigid-body angle of attack at the c.g.:   phi - y0'/U + v/U            rad
//   alpha_sensor  flexible, at the flow sensor x_v: the control law's indicated angle of attack
//                 alpha_i = -y0'/U + (x_v - x_g) phi'/U - sum Y_i(x_v) eta_i'/U
//                           + phi - sum Y_i'(x_v) eta_i + v/U   (CR-326 I-9, I-17)        rad
//   alpha_wind    the wind's part v/U (the flow sensor's input alpha_w, Table VII)        rad
//   q_alpha       q alpha (the rigid-body angle of attack times the band's q)            Pa rad
//   lateral_displacement@S   the structure's lateral displacement at station S (a vehicle's
//                 named station or a number of metres from the nose):
//                 y(x) = y0 - (x - x_g) phi + sum Y_i(x) eta_i                                m
//   lateral_acceleration@S   its acceleration y''(x)                                          m/s^2
//   bending_moment@S         the bending moment at S by the mode-displacement method:
//                 M(x) = sum M_i(x) eta_i, M_i = EI Y_i'' per unit eta_i from the vehicle     N m
// An acceleration is a row over z'' (x' = F x + G u: the forcing enters it directly; the jump
// x(0+) of an impulse makes a delta in it, which a convolution carries as an instantaneous
// term, see output_kernel.hpp).
// The wind's part is the wind at the nose, as the flow sensor's input of the model is (the
// growth functions carry the penetration of the forces, not of this indicator).

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <complex>

#include "core/dynamics/equations_of_motion.hpp"
#include "core/vehicle/vehicle.hpp"

namespace aeroresp::response {

struct OutputCoordinate {
  std::string name;
  std::string unit;
  Eigen::RowVectorXd state_row;   // c, over x = [z; z']
  double wind_feedthrough = 0.0;  // d, per (m/s) of wind
  Eigen::RowVectorXd acceleration_row;  // a, over z'' (n); empty for none

  bool has_acceleration() const { return acceleration_row.size() > 0 && !acceleration_row.isZero(0.0); }
};

// The unit of a load indicator by its name ("m/s^2" for lateral_acceleration@S ...); nothing for
// a model coordinate or an unknown name.
std::optional<std::string> load_indicator_unit(std::string_view name);

// The unit symbol of a model coordinate (y0, eta_i, xi_j: m; phi, beta_e, beta_c: rad) or of a
// load indicator, for axes and column headers; nothing for an unknown name.
std::optional<std::string> coordinate_unit_symbol(std::string_view name);

// The model coordinates' units by group as the results state them: y0, angles, eta (a mode's
// coordinate is its deflection at the gimbal), xi.
const std::vector<std::pair<std::string, std::string>>& model_coordinate_unit_groups();

// The station of "name" among `stations`, or a number of metres ("45.2"); nothing otherwise.
std::optional<double> station_of(const std::vector<vehicle::NamedStation>& stations, std::string_view spec);

// Why `name` is no coordinate of this band (for an error message), or nothing when it is one.
std::optional<std::string> coordinate_problem(const dynamics::SecondOrderModel& model, const vehicle::VehicleBand& band,
                                              const std::vector<vehicle::NamedStation>& stations, std::string_view name);

// The names of the load indicators above, in that order.
const std::vector<std::string>& load_indicator_names();

// A model coordinate (y0, phi, eta1.., xi1.., beta_e, beta_c; not the scaled control
// auxiliaries) or a load indicator; nothing for an unknown name (or alpha_sensor without a
// control law, whose flow sensor does not exist).
std::optional<OutputCoordinate> output_coordinate(const dynamics::SecondOrderModel& model,
                                                  const vehicle::VehicleBand& band, std::string_view name,
                                                  const std::vector<vehicle::NamedStation>& stations = {});

// Rows stacked: C (p x 2n), A (p x n) and d (p). Throws std::invalid_argument("no coordinate '<name>' ...").
struct OutputMap {
  std::vector<std::string> names;
  std::vector<std::string> units;
  Eigen::MatrixXd state_rows;
  Eigen::VectorXd wind_feedthrough;
  Eigen::MatrixXd acceleration_rows;
};
OutputMap output_map(const dynamics::SecondOrderModel& model, const vehicle::VehicleBand& band,
                     const std::vector<std::string>& names, const std::vector<vehicle::NamedStation>& stations = {});

// For transforms: an acceleration's Fourier transform is i 2 pi f times its velocity's (z' is 0
// before the impulse, so its jump is the acceleration's delta). The map with rows [C; 0 A] and
// feedthrough [d; 0], whose responses combine_velocity_form turns back into the p outputs:
// H = H_C + i 2 pi f H_A. True when some row reads an acceleration.
bool has_accelerations(const OutputMap& map);
OutputMap velocity_form(const OutputMap& map);
Eigen::MatrixXcd combine_velocity_form(const Eigen::MatrixXcd& stacked, std::span<const double> f);

}  // namespace aeroresp::response
