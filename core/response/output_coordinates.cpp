#include "core/response/output_coordinates.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace aeroresp::response {

const std::vector<std::string>& load_indicator_names() {
  static const std::vector<std::string> names{"alpha", "alpha_sensor", "alpha_wind", "q_alpha"};
  return names;
}

namespace {

std::string coordinate_unit(std::string_view name) {
  if (name == "y0" || name.starts_with("xi")) return "m";
  if (name.starts_with("eta")) return "m at the gimbal";
  return "rad";  // phi, beta_e, beta_c
}

constexpr std::string_view kDisplacement = "lateral_displacement@", kAcceleration = "lateral_acceleration@",
                           kMoment = "bending_moment@";

bool modes_give_moments(const vehicle::VehicleBand& band) {
  for (const auto& m : band.bending_modes) {
    if (m.bending_moment_nm.knots().empty()) return false;
  }
  return true;
}

}  // namespace

std::optional<std::string> load_indicator_unit(std::string_view name) {
  if (name == "alpha" || name == "alpha_sensor" || name == "alpha_wind") return "rad";
  if (name == "q_alpha") return "Pa rad";
  if (name.starts_with(kDisplacement)) return "m";
  if (name.starts_with(kAcceleration)) return "m/s^2";
  if (name.starts_with(kMoment)) return "N m";
  return std::nullopt;
}

std::optional<std::string> coordinate_unit_symbol(std::string_view name) {
  if (const auto unit = load_indicator_unit(name)) return unit;
  if (name == "y0" || name.starts_with("xi") || name.starts_with("eta")) return "m";
  if (name == "phi" || name == "beta_e" || name == "beta_c") return "rad";
  return std::nullopt;
}

const std::vector<std::pair<std::string, std::string>>& model_coordinate_unit_groups() {
  static const std::vector<std::pair<std::string, std::string>> groups{
      {"y0", "m"}, {"angles", "rad"}, {"eta", "m at the gimbal"}, {"xi", "m"}};
  return groups;
}

std::optional<double> station_of(const std::vector<vehicle::NamedStation>& stations, std::string_view spec) {
  for (const auto& s : stations) {
    if (s.name == spec) return s.station_m;
  }
  double x = 0.0;
  const auto [end, error] = std::from_chars(spec.data(), spec.data() + spec.size(), x);
  if (error == std::errc() && end == spec.data() + spec.size() && std::isfinite(x)) return x;
  return std::nullopt;
}

std::optional<std::string> coordinate_problem(const dynamics::SecondOrderModel& model, const vehicle::VehicleBand& band,
                                              const std::vector<vehicle::NamedStation>& stations, std::string_view name) {
  if (output_coordinate(model, band, name, stations)) return std::nullopt;
  const std::string quoted = "'" + std::string(name) + "'";
  for (const auto prefix : {kDisplacement, kAcceleration, kMoment}) {
    if (!name.starts_with(prefix)) continue;
    const std::string_view spec = name.substr(prefix.size());
    if (!station_of(stations, spec)) {
      std::string known;
      for (const auto& s : stations) known += (known.empty() ? "" : ", ") + s.name;
      return "no station '" + std::string(spec) + "' in " + quoted + ": a number of metres from the nose or one of the vehicle's stations (" +
             (known.empty() ? "it names none" : known) + ")";
    }
    if (prefix == kMoment && !modes_give_moments(band)) {
      return quoted + " needs every bending mode's bending_moment (EI Y'' per unit deflection), which this vehicle does not give";
    }
  }
  if (name == "alpha_sensor") return "'alpha_sensor' needs a control law (its flow sensor); this band has none";
  return "no coordinate " + quoted + " in this band's model";
}

std::optional<OutputCoordinate> output_coordinate(const dynamics::SecondOrderModel& model,
                                                  const vehicle::VehicleBand& band, std::string_view name,
                                                  const std::vector<vehicle::NamedStation>& stations) {
  const auto n = static_cast<Eigen::Index>(model.size());
  OutputCoordinate out;
  out.name = std::string(name);
  out.state_row = Eigen::RowVectorXd::Zero(2 * n);
  if (name.starts_with(kDisplacement) || name.starts_with(kAcceleration)) {
    const bool acceleration = name.starts_with(kAcceleration);
    const auto x = station_of(stations, name.substr(acceleration ? kAcceleration.size() : kDisplacement.size()));
    if (!x) return std::nullopt;
    // y(x) = y0 - (x - x_g) phi + sum Y_i(x) eta_i: the structure's lateral displacement at x (the
    // flow sensor's alpha_i reads its rate, CR-326 I-9).
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(n);
    row[model.index_of("y0")] = 1.0;
    row[model.index_of("phi")] = -(*x - band.cg_station_m);
    for (std::size_t m = 0; m < band.bending_modes.size(); ++m) {
      row[model.index_of("eta" + std::to_string(m + 1))] = band.bending_modes[m].shape.value(*x);
    }
    if (acceleration) {
      out.unit = "m/s^2";
      out.acceleration_row = row;
    } else {
      out.unit = "m";
      out.state_row.head(n) = row;
    }
    return out;
  }
  if (name.starts_with(kMoment)) {
    const auto x = station_of(stations, name.substr(kMoment.size()));
    if (!x || !modes_give_moments(band)) return std::nullopt;
    out.unit = "N m";
    for (std::size_t m = 0; m < band.bending_modes.size(); ++m) {
      out.state_row[model.index_of("eta" + std::to_string(m + 1))] = band.bending_modes[m].bending_moment_nm.value(*x);
    }
    return out;
  }
  if (name == "beta_c_dd" || name == "beta_c_4d") return std::nullopt;  // scaled auxiliaries, not responses
  if (const int i = model.index_of(name); i >= 0) {
    out.unit = coordinate_unit(name);
    out.state_row[i] = 1.0;
    return out;
  }
  const double u = band.velocity_mps;
  const Eigen::Index iy = model.index_of("y0"), iphi = model.index_of("phi");
  if (name == "alpha" || name == "q_alpha") {
    const double scale = name == "alpha" ? 1.0 : band.dynamic_pressure_pa;
    out.unit = name == "alpha" ? "rad" : "Pa rad";
    out.state_row[iphi] = scale;
    out.state_row[n + iy] = -scale / u;
    out.wind_feedthrough = scale / u;
    return out;
  }
  if (name == "alpha_wind") {
    out.unit = "rad";
    out.wind_feedthrough = 1.0 / u;
    return out;
  }
  if (name == "alpha_sensor") {
    if (!model.has_control) return std::nullopt;
    out.unit = "rad";
    const double xv = band.control.flow_sensor_station_m, xg = band.cg_station_m;
    out.state_row[n + iy] = -1.0 / u;
    out.state_row[n + iphi] = (xv - xg) / u;
    out.state_row[iphi] = 1.0;
    for (std::size_t m = 0; m < band.bending_modes.size(); ++m) {
      const Eigen::Index ie = model.index_of("eta" + std::to_string(m + 1));
      const auto& shape = band.bending_modes[m].shape;
      out.state_row[n + ie] = -shape.value(xv) / u;
      out.state_row[ie] = -shape.slope(xv);
    }
    out.wind_feedthrough = 1.0 / u;
    return out;
  }
  return std::nullopt;
}

OutputMap output_map(const dynamics::SecondOrderModel& model, const vehicle::VehicleBand& band,
                     const std::vector<std::string>& names, const std::vector<vehicle::NamedStation>& stations) {
  OutputMap map;
  const auto p = static_cast<Eigen::Index>(names.size());
  const auto n = static_cast<Eigen::Index>(model.size());
  map.state_rows = Eigen::MatrixXd::Zero(p, 2 * n);
  map.acceleration_rows = Eigen::MatrixXd::Zero(p, n);
  map.wind_feedthrough = Eigen::VectorXd::Zero(p);
  for (Eigen::Index k = 0; k < p; ++k) {
    const auto c = output_coordinate(model, band, names[k], stations);
    if (!c) throw std::invalid_argument(*coordinate_problem(model, band, stations, names[k]));
    if (c->acceleration_row.size() == n) map.acceleration_rows.row(k) = c->acceleration_row;
    map.names.push_back(c->name);
    map.units.push_back(c->unit);
    map.state_rows.row(k) = c->state_row;
    map.wind_feedthrough[k] = c->wind_feedthrough;
  }
  return map;
}

bool has_accelerations(const OutputMap& map) {
  return map.acceleration_rows.size() > 0 && !map.acceleration_rows.isZero(0.0);
}

OutputMap velocity_form(const OutputMap& map) {
  const auto p = map.state_rows.rows(), states = map.state_rows.cols(), n = states / 2;
  OutputMap out;
  out.names = map.names;
  out.units = map.units;
  out.state_rows = Eigen::MatrixXd::Zero(2 * p, states);
  out.state_rows.topRows(p) = map.state_rows;
  if (map.acceleration_rows.rows() == p) out.state_rows.bottomRightCorner(p, n) = map.acceleration_rows;
  out.wind_feedthrough = Eigen::VectorXd::Zero(2 * p);
  out.wind_feedthrough.head(p) = map.wind_feedthrough;
  out.acceleration_rows = Eigen::MatrixXd::Zero(2 * p, n);
  return out;
}

Eigen::MatrixXcd combine_velocity_form(const Eigen::MatrixXcd& stacked, std::span<const double> f) {
  const auto p = stacked.rows() / 2;
  Eigen::MatrixXcd h = stacked.topRows(p);
  for (Eigen::Index k = 0; k < h.cols(); ++k) {
    h.col(k) += std::complex<double>(0.0, 2.0 * std::numbers::pi * f[static_cast<std::size_t>(k)]) * stacked.col(k).tail(p);
  }
  return h;
}

}  // namespace aeroresp::response
