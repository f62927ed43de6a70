#include "core/response/trajectory_response.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "core/dynamics/equations_of_motion.hpp"
#include "core/dynamics/gust_entry_response.hpp"
#include "core/dynamics/time_varying_response.hpp"
#include "core/parameter_error.hpp"
#include "core/response/distance_growth_kernel.hpp"
#include "core/response/output_coordinates.hpp"

namespace aeroresp::response {
namespace {

std::string seconds_text(double t) {
  std::ostringstream s;
  s << t;
  return s.str();
}

// The vehicle's bands in flight-time order.
std::vector<const vehicle::VehicleBand*> bands_in_time_order(const vehicle::Vehicle& vehicle) {
  std::vector<const vehicle::VehicleBand*> bands;
  for (const auto& b : vehicle.bands) bands.push_back(&b);
  std::sort(bands.begin(), bands.end(), [](const auto* a, const auto* b) { return a->flight_time_s < b->flight_time_s; });
  if (bands.empty()) throw ParameterError("/vehicle", "the vehicle has no bands");
  return bands;
}

// A piecewise-linear function of flight time through the bands (clamped beyond the ends).
template <typename Value>
double through_bands(const std::vector<const vehicle::VehicleBand*>& bands, double t, Value value) {
  std::vector<double> times;
  for (const auto* b : bands) times.push_back(b->flight_time_s);
  const auto blend = dynamics::blend_between_nodes(times, t);
  return (1.0 - blend.weight) * value(*bands[blend.lower]) + blend.weight * value(*bands[blend.upper]);
}

// int_a^b U dt with U linear between the bands (trapezoids between the band times are exact).
double distance_flown_m(const std::vector<const vehicle::VehicleBand*>& bands, double a, double b) {
  const auto velocity = [&](double t) { return through_bands(bands, t, [](const auto& band) { return band.velocity_mps; }); };
  std::vector<double> cuts{a};
  for (const auto* band : bands) {
    if (band->flight_time_s > a && band->flight_time_s < b) cuts.push_back(band->flight_time_s);
  }
  cuts.push_back(b);
  double d = 0.0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) d += 0.5 * (velocity(cuts[k]) + velocity(cuts[k + 1])) * (cuts[k + 1] - cuts[k]);
  return d;
}

}  // namespace

// One band's model in the flight's common state units (named, not anonymous: the prepared
// flight of the header holds them).
struct TrajectoryFlightNode {
  const vehicle::VehicleBand* band = nullptr;
  Eigen::MatrixXd f, g;                  // common units
  dynamics::RowMajorMatrixXd a, b;       // their bottom blocks: z'' = A x + B u
  Eigen::MatrixXd state_rows, acceleration_rows;
  Eigen::VectorXd feedthrough;
  Eigen::VectorXd force_scale;           // P on N, M, Q_i (a flipped mode's force)
  std::vector<DistanceGrowthKernel> kernels;  // per representation
  double max_real_part = 0.0;
};

namespace {

// The inner products of mode shapes over the stations both are given on, 401 samples; each
// shape sampled once per range (the spline evaluations were most of the modes' matching).
class ShapeInnerProducts {
 public:
  double operator()(const geometry::ModeShape& a, const geometry::ModeShape& b) {
    const double lo = std::max(a.stations_m().front(), b.stations_m().front());
    const double hi = std::min(a.stations_m().back(), b.stations_m().back());
    const auto& sa = samples(a, lo, hi);
    const auto& sb = samples(b, lo, hi);
    double sum = 0.0;
    for (int k = 0; k <= kSamples; ++k) sum += sa[static_cast<std::size_t>(k)] * sb[static_cast<std::size_t>(k)];
    return sum;
  }

 private:
  static constexpr int kSamples = 400;
  struct Sampled {
    const geometry::ModeShape* shape;
    double lo, hi;
    std::vector<double> values;
  };
  const std::vector<double>& samples(const geometry::ModeShape& shape, double lo, double hi) {
    for (const auto& s : sampled_) {
      if (s.shape == &shape && s.lo == lo && s.hi == hi) return s.values;
    }
    std::vector<double> values;
    values.reserve(kSamples + 1);
    for (int k = 0; k <= kSamples; ++k) values.push_back(shape.value(lo + (hi - lo) * k / kSamples));
    sampled_.push_back({&shape, lo, hi, std::move(values)});
    return sampled_.back().values;
  }
  std::deque<Sampled> sampled_;  // stable references
};

// The largest real part of F's roots, the translation drift's root at zero excepted.
double max_real_part_without_drift(const Eigen::MatrixXd& f) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(f, false);
  const auto& roots = solver.eigenvalues();
  Eigen::Index drift = -1;
  double smallest = 1e-9;
  for (Eigen::Index i = 0; i < roots.size(); ++i) {
    if (std::abs(roots[i]) < smallest) {
      smallest = std::abs(roots[i]);
      drift = i;
    }
  }
  double worst = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < roots.size(); ++i) {
    if (i != drift) worst = std::max(worst, roots[i].real());
  }
  return worst;
}

}  // namespace

double table_altitude_m(const vehicle::Vehicle& vehicle, double t) {
  return through_bands(bands_in_time_order(vehicle), t, [](const auto& band) { return band.altitude_m; });
}

double flown_altitude_m(const vehicle::Vehicle& vehicle, const TrajectorySettings& settings, double t) {
  const auto bands = bands_in_time_order(vehicle);
  const double start = settings.start_altitude_m ? *settings.start_altitude_m : table_altitude_m(vehicle, settings.from_s);
  if (settings.frozen_at_s) {
    const auto* band = vehicle.band_at(*settings.frozen_at_s);
    if (band == nullptr) throw ParameterError("/coefficients/frozen_at_s", "no band at flight time " + seconds_text(*settings.frozen_at_s) + " s");
    return start + band->velocity_mps * (t - settings.from_s);
  }
  return start + distance_flown_m(bands, settings.from_s, t);
}

TrajectorySize trajectory_size(const TrajectorySettings& s) {
  if (!(s.to_s > s.from_s) || !std::isfinite(s.to_s - s.from_s)) {
    throw ParameterError("/flight_time_s/to", "the flight must end after it starts (to > from)");
  }
  if (!(s.output_dt_s > 0.0) || !std::isfinite(s.output_dt_s) || s.output_dt_s > s.to_s - s.from_s) {
    throw ParameterError("/output_dt_s", "output_dt_s must be > 0 and at most the flight's duration");
  }
  if (!(s.max_step_s > 0.0)) throw ParameterError("/max_step_s", "the integration step must be > 0");
  TrajectorySize size;
  const auto per_output = static_cast<std::size_t>(std::max(1.0, std::ceil(s.output_dt_s / s.max_step_s - 1e-9)));
  size.step_s = s.output_dt_s / static_cast<double>(per_output);
  const auto intervals = static_cast<std::size_t>(std::floor((s.to_s - s.from_s) / s.output_dt_s + 1e-9));
  size.outputs = intervals + 1;
  size.steps = intervals * per_output;
  return size;
}

// Everything of a flight but the wind.
struct TrajectoryFlight::Prepared {
  TrajectorySettings settings;
  TrajectorySize size;
  std::vector<aero::Representation> reps;
  std::vector<std::string> coordinates, units;
  std::vector<TrajectoryFlightNode> nodes;
  std::vector<double> node_times;  // frozen: the start only (every time blends to its one node)
  Eigen::Index n = 0, m = 0, c = 0, p = 0;  // coordinates z, inputs, representations, outputs
  // U(t) linear between all the vehicle's bands and the distance flown from the first band's
  // time, tabulated once at the band times (the integrator asks for them at every stage).
  std::vector<double> all_times, all_velocity, distance_at_band;
  double frozen_velocity = 0.0, distance_at_start = 0.0;
  double start_altitude = 0.0, end_altitude = 0.0;
  std::vector<BandStability> stability;
  std::vector<double> band_times;
  const vehicle::Vehicle* vehicle = nullptr;  // for a refusal's wording; it outlives the flight

  bool frozen() const { return settings.frozen_at_s.has_value(); }
  double velocity_at(double t) const {
    if (frozen()) return frozen_velocity;
    const auto blend = dynamics::blend_between_nodes(all_times, t);
    return (1.0 - blend.weight) * all_velocity[blend.lower] + blend.weight * all_velocity[blend.upper];
  }
  // Distance from the first band's time to t (U linear: a trapezoid from the band below).
  double distance_from_first(double t) const {
    const auto blend = dynamics::blend_between_nodes(all_times, t);
    const double t0 = all_times[blend.lower];
    return distance_at_band[blend.lower] + 0.5 * (all_velocity[blend.lower] + velocity_at(t)) * (t - t0);
  }
  double altitude_at(double t) const {
    if (frozen()) return start_altitude + frozen_velocity * (t - settings.from_s);
    return start_altitude + distance_from_first(t) - distance_at_start;
  }
};

namespace {

// The flight's times and bands checked; its start altitude, and the altitude at its last step.
struct CheckedFlight {
  std::vector<const vehicle::VehicleBand*> all, used;
  TrajectorySize size;
  double start_altitude = 0.0, end_altitude = 0.0;
};

CheckedFlight check_flight(const vehicle::Vehicle& vehicle, const TrajectorySettings& settings) {
  CheckedFlight out;
  out.all = bands_in_time_order(vehicle);
  const auto& all = out.all;
  out.size = trajectory_size(settings);
  const double first = all.front()->flight_time_s, last = all.back()->flight_time_s;
  if (settings.from_s < first - 1e-9 || settings.from_s > last) {
    throw ParameterError("/flight_time_s/from", "the flight starts at " + seconds_text(settings.from_s) +
                                                   " s, outside the vehicle's bands (" + seconds_text(first) + "-" +
                                                   seconds_text(last) + " s): coefficients are interpolated, never extrapolated");
  }
  if (settings.to_s > last + 1e-9) {
    throw ParameterError("/flight_time_s/to", "the flight ends at " + seconds_text(settings.to_s) +
                                                 " s, after the vehicle's last band (" + seconds_text(last) + " s)");
  }
  // The bands the coefficients come from.
  if (settings.frozen_at_s) {
    const auto* band = vehicle.band_at(*settings.frozen_at_s);
    if (band == nullptr) {
      throw ParameterError("/coefficients/frozen_at_s", "vehicle '" + vehicle.name + "' has no band at flight time " +
                                                            seconds_text(*settings.frozen_at_s) + " s");
    }
    out.used.push_back(band);
  } else {
    // From the last band at or before the start to the first at or after the end.
    std::size_t lo = 0, hi = all.size() - 1;
    for (std::size_t b = 0; b < all.size(); ++b) {
      if (all[b]->flight_time_s <= settings.from_s + 1e-9) lo = b;
    }
    for (std::size_t b = all.size(); b-- > 0;) {
      if (all[b]->flight_time_s >= settings.to_s - 1e-9) hi = b;
    }
    for (std::size_t b = lo; b <= hi; ++b) out.used.push_back(all[b]);
    if (out.used.empty()) out.used.push_back(all.back());
  }
  out.start_altitude = settings.start_altitude_m ? *settings.start_altitude_m : table_altitude_m(vehicle, settings.from_s);
  TrajectorySettings resolved = settings;
  resolved.start_altitude_m = out.start_altitude;
  const double end_time = settings.from_s + static_cast<double>(out.size.steps) * out.size.step_s;
  out.end_altitude = flown_altitude_m(vehicle, resolved, end_time);
  return out;
}

// The wind must cover the altitudes flown: refused naming the end (or the start) of the flight,
// both altitudes and, when the flight leaves the wind's top, the last flight time it supports.
void check_wind_coverage(const vehicle::Vehicle& vehicle, const TrajectorySettings& settings, double start_altitude,
                         double end_altitude, const TrajectorySize& size, const wind::WindProfile& wind) {
  const bool below = start_altitude < wind.min_altitude_m() - 1e-9;
  const bool above = end_altitude > wind.max_altitude_m() + 1e-9;
  if (!below && !above) return;
  std::ostringstream msg;
  msg << "the flight climbs from " << start_altitude << " m at " << settings.from_s << " s to " << end_altitude << " m at "
      << settings.to_s << " s (vertical flight at the bands' velocity), but the wind covers " << wind.min_altitude_m()
      << "-" << wind.max_altitude_m() << " m";
  if (!above) {
    msg << ": start the flight where the wind is given";
  } else {
    // The altitude flown rises with t: bisect for where it reaches the wind's top.
    TrajectorySettings resolved = settings;
    resolved.start_altitude_m = start_altitude;
    double lo = settings.from_s, hi = settings.from_s + static_cast<double>(size.steps) * size.step_s;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      (flown_altitude_m(vehicle, resolved, mid) <= wind.max_altitude_m() ? lo : hi) = mid;
    }
    msg << ": the flight reaches the wind's top at " << std::floor(lo * 10.0) / 10.0
        << " s; end it by then, or give a wind that reaches " << end_altitude << " m";
  }
  throw ParameterError(above ? "/flight_time_s/to" : "/flight_time_s/from", msg.str());
}

}  // namespace

namespace {

// What each band's node is checked and scaled against: the first band's sizes and control time
// scale, and the signs that carry each mode from band to band (chained).
struct ModeChain {
  const vehicle::VehicleBand* previous = nullptr;
  std::size_t states = 0, inputs = 0, modes = 0;
  double reference_time_scale = 0.0;
  std::vector<double> mode_signs;
};

// Adds a band to the chain: the first sets the sizes; each later one must have the same and its
// modes are matched to the previous band's by the shapes' inner products.
void chain_band(ModeChain& chain, const dynamics::SecondOrderModel& model, const vehicle::VehicleBand& band) {
  const std::size_t modes = chain.modes;
  if (chain.previous == nullptr) {
    chain.states = model.size();
    chain.inputs = model.inputs.size();
    chain.modes = band.bending_modes.size();
    chain.reference_time_scale = model.control_time_scale_s;
    chain.mode_signs.assign(chain.modes, 1.0);
  } else if (model.size() != chain.states || model.inputs.size() != chain.inputs || band.bending_modes.size() != modes) {
    throw ParameterError("/vehicle", "the bands at " + seconds_text(chain.previous->flight_time_s) + " s and " +
                                         seconds_text(band.flight_time_s) +
                                         " s have models of different sizes: their coefficients cannot be interpolated");
  } else {
    const auto* previous = chain.previous;
    ShapeInnerProducts shape_inner_product;
    for (std::size_t i = 0; i < modes; ++i) {
      std::size_t best = i;
      double best_cosine = 0.0, own = 0.0;
      for (std::size_t j = 0; j < modes; ++j) {
        const auto& a = previous->bending_modes[i].shape;
        const auto& b = band.bending_modes[j].shape;
        const double cosine = shape_inner_product(a, b) / std::sqrt(shape_inner_product(a, a) * shape_inner_product(b, b));
        if (std::abs(cosine) > std::abs(best_cosine)) {
          best_cosine = cosine;
          best = j;
        }
        if (j == i) own = cosine;
      }
      if (best != i) {
        throw ParameterError("/vehicle", "bending mode " + std::to_string(i + 1) + " of the band at " +
                                             seconds_text(previous->flight_time_s) + " s is most like mode " +
                                             std::to_string(best + 1) + " of the band at " +
                                             seconds_text(band.flight_time_s) +
                                             " s: the modes exchange order, and interpolating them by number would mix them");
      }
      if (own < 0.0) chain.mode_signs[i] = -chain.mode_signs[i];
    }
  }
  chain.previous = &band;
}

// State scale S: a flipped mode's coordinate and rate, the control auxiliaries in the first
// band's time scale (T^2 beta_c'' and T^4 beta_c'''').
Eigen::VectorXd flight_state_scale(const dynamics::SecondOrderModel& model, const ModeChain& chain) {
  const auto n = static_cast<Eigen::Index>(model.size());
  Eigen::VectorXd s = Eigen::VectorXd::Ones(2 * n);
  for (std::size_t i = 0; i < chain.modes; ++i) {
    const Eigen::Index k = 2 + static_cast<Eigen::Index>(i);
    s[k] = s[n + k] = chain.mode_signs[i];
  }
  if (model.has_control && model.control_time_scale_s > 0.0) {
    const double r = chain.reference_time_scale / model.control_time_scale_s;
    const int dd = model.index_of("beta_c_dd"), d4 = model.index_of("beta_c_4d");
    if (dd >= 0) s[dd] = s[n + dd] = r * r;
    if (d4 >= 0) s[d4] = s[n + d4] = r * r * r * r;
  }
  return s;
}

// One band's model, outputs and kernels in the flight's common units.
TrajectoryFlightNode prepare_flight_node(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
                                         const std::vector<aero::Representation>& reps,
                                         const std::vector<std::string>& coordinates, const TrajectorySettings& settings,
                                         ModeChain& chain) {
  TrajectoryFlightNode node;
  node.band = &band;
  const auto model = dynamics::assemble_equations_of_motion(band, vehicle.body);
  const auto sys = model.state_space();
  const auto n = static_cast<Eigen::Index>(model.size());
  chain_band(chain, model, band);
  const Eigen::VectorXd s = flight_state_scale(model, chain);
  node.force_scale = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(chain.inputs));
  for (std::size_t i = 0; i < chain.modes; ++i) node.force_scale[2 + static_cast<Eigen::Index>(i)] = chain.mode_signs[i];
  node.f = s.asDiagonal() * sys.F * s.cwiseInverse().asDiagonal();
  node.g = s.asDiagonal() * sys.G * node.force_scale.cwiseInverse().asDiagonal();
  // F = [0 I; A], G = [0; B] (S scales z and z' alike): the integrator takes A and B.
  node.a = node.f.bottomRows(n);
  node.b = node.g.bottomRows(n);
  OutputMap map;
  try {
    map = output_map(model, band, coordinates, vehicle.stations);
  } catch (const std::invalid_argument&) {
    for (std::size_t c = 0; c < coordinates.size(); ++c) {
      if (const auto problem = coordinate_problem(model, band, vehicle.stations, coordinates[c])) {
        throw ParameterError("/coordinates/" + std::to_string(c), *problem);
      }
    }
    throw;
  }
  node.state_rows = map.state_rows * s.cwiseInverse().asDiagonal();
  node.acceleration_rows = map.acceleration_rows * s.head(n).cwiseInverse().asDiagonal();
  node.feedthrough = map.wind_feedthrough;
  const aero::GrowthFunctions growth = dynamics::band_growth_functions(vehicle, band);
  for (const auto rep : reps) node.kernels.emplace_back(growth, rep, settings.kernel_tolerance);
  return node;
}

}  // namespace

TrajectoryFlight::TrajectoryFlight(const vehicle::Vehicle& vehicle, const std::vector<aero::Representation>& reps,
                                   const std::vector<std::string>& coordinates, const TrajectorySettings& settings) {
  const CheckedFlight checked = check_flight(vehicle, settings);
  const auto& all = checked.all;
  auto prepared = std::make_unique<Prepared>();
  Prepared& flight = *prepared;
  flight.settings = settings;
  flight.size = checked.size;
  flight.reps = reps;
  flight.coordinates = coordinates;
  flight.start_altitude = checked.start_altitude;
  flight.end_altitude = checked.end_altitude;
  // The altitudes and the wind are checked by fly(): the preparation does not depend on them.
  flight.settings.start_altitude_m = checked.start_altitude;

  // Each band's model, outputs and kernels in common units.
  auto& nodes = flight.nodes;
  ModeChain chain;
  for (const auto* band : checked.used) {
    nodes.push_back(prepare_flight_node(vehicle, *band, reps, coordinates, settings, chain));
    flight.node_times.push_back(band->flight_time_s);
  }
  const std::size_t states = chain.states, inputs = chain.inputs;

  if (settings.frozen_at_s) flight.node_times = {settings.from_s};

  flight.n = static_cast<Eigen::Index>(states);
  flight.m = static_cast<Eigen::Index>(inputs);
  flight.c = static_cast<Eigen::Index>(reps.size());
  flight.p = static_cast<Eigen::Index>(coordinates.size());
  for (const auto* b : all) {
    flight.all_times.push_back(b->flight_time_s);
    flight.all_velocity.push_back(b->velocity_mps);
  }
  flight.distance_at_band.assign(all.size(), 0.0);
  for (std::size_t b = 0; b < all.size(); ++b) {
    flight.distance_at_band[b] = distance_flown_m(all, flight.all_times.front(), flight.all_times[b]);
  }
  flight.frozen_velocity = settings.frozen_at_s ? nodes.front().band->velocity_mps : 0.0;
  flight.distance_at_start = flight.distance_from_first(settings.from_s);

  for (const auto* band : checked.used) flight.band_times.push_back(band->flight_time_s);
  for (const auto& name : coordinates) {
    const auto unit = coordinate_unit_symbol(name);
    flight.units.push_back(unit ? *unit : "");
  }
  // The frozen state matrix at each band time of the flight.
  for (auto& node : nodes) node.max_real_part = max_real_part_without_drift(node.f);
  for (const auto& node : nodes) {
    const double t = node.band->flight_time_s;
    const bool inside = settings.frozen_at_s || (t >= settings.from_s - 1e-9 && t <= settings.to_s + 1e-9);
    if (!inside) continue;
    BandStability row;
    row.flight_time_s = t;
    row.max_real_part_per_s = node.max_real_part;
    row.altitude_m = flight.altitude_at(t);
    row.table_altitude_m = node.band->altitude_m;
    flight.stability.push_back(row);
  }
  // The vehicle is kept for the refusal's wording only (fly's wind check).
  flight.vehicle = &vehicle;
  prepared_ = std::move(prepared);
}

TrajectoryFlight::~TrajectoryFlight() = default;
TrajectoryFlight::TrajectoryFlight(TrajectoryFlight&&) noexcept = default;
TrajectoryFlight& TrajectoryFlight::operator=(TrajectoryFlight&&) noexcept = default;

double TrajectoryFlight::start_altitude_m() const { return prepared_->start_altitude; }
double TrajectoryFlight::end_altitude_m() const { return prepared_->end_altitude; }

namespace {

// The coefficients A, B of z'' = A x + B u at t: the bands' nodes blended linearly in time.
dynamics::SecondOrderCoefficientsAt blended_coefficients(const TrajectoryFlight::Prepared& flight) {
  return [&flight](double t, dynamics::RowMajorMatrixXd& a, dynamics::RowMajorMatrixXd& b) {
    const auto& nodes = flight.nodes;
    const auto blend = dynamics::blend_between_nodes(flight.node_times, t);
    if (blend.weight == 0.0) {
      a = nodes[blend.lower].a;
      b = nodes[blend.lower].b;
      return;
    }
    a = (1.0 - blend.weight) * nodes[blend.lower].a + blend.weight * nodes[blend.upper].a;
    b = (1.0 - blend.weight) * nodes[blend.lower].b + blend.weight * nodes[blend.upper].b;
  };
}

// What the forcing keeps from one call to the next: each kernel's search hints against this
// wind (per node and representation) and the forces of the nodes below and above.
struct WindForcingScratch {
  explicit WindForcingScratch(const TrajectoryFlight::Prepared& flight)
      : hints(flight.nodes.size(), std::vector<DistanceGrowthKernel::SearchHints>(static_cast<std::size_t>(flight.c))),
        forces(flight.m - 1),
        other(flight.m - 1) {}
  std::vector<std::vector<DistanceGrowthKernel::SearchHints>> hints;
  Eigen::VectorXd forces, other;
};

// The inputs u at t, one column per representation: the generalized wind forces of the
// distance growth kernels at the altitude flown, blended between the bands' nodes (a flipped
// mode's force flipped), and the flow sensor's wind angle w / U.
dynamics::ForcingAt flight_wind_forcing(const TrajectoryFlight::Prepared& flight, const wind::WindProfile& wind,
                                 WindForcingScratch& scratch) {
  return [&flight, &wind, &scratch](double t, Eigen::MatrixXd& u) {
    const auto& nodes = flight.nodes;
    const Eigen::Index m = flight.m, c = flight.c;
    const double start_altitude = flight.start_altitude;
    auto& hints = scratch.hints;
    Eigen::VectorXd &forces = scratch.forces, &other = scratch.other;
    u.resize(m, c);
    const double h = std::min(flight.altitude_at(t), wind.max_altitude_m());
    const double w = h < start_altitude ? 0.0 : wind.at(std::max(h, wind.min_altitude_m()));
    const double alpha_w = w / flight.velocity_at(t);  // the flow sensor's
    const auto blend = dynamics::blend_between_nodes(flight.node_times, t);
    for (Eigen::Index r = 0; r < c; ++r) {
      const auto k = static_cast<std::size_t>(r);
      const auto& lo = nodes[blend.lower];
      lo.kernels[k].forces(wind, start_altitude, h, forces, &hints[blend.lower][k]);
      u.col(r).head(m - 1) = (1.0 - blend.weight) * forces.cwiseProduct(lo.force_scale.head(m - 1));
      if (blend.weight != 0.0) {
        const auto& hi = nodes[blend.upper];
        hi.kernels[k].forces(wind, start_altitude, h, other, &hints[blend.upper][k]);
        u.col(r).head(m - 1) += blend.weight * other.cwiseProduct(hi.force_scale.head(m - 1));
      }
      u(m - 1, r) = alpha_w;
    }
  };
}

// The response's record before the flight: its grid, and room for its output times.
TrajectoryResponse empty_flight_response(const TrajectoryFlight::Prepared& flight) {
  TrajectoryResponse out;
  out.step_s = flight.size.step_s;
  out.steps = flight.size.steps;
  out.band_times_s = flight.band_times;
  out.time_s.reserve(flight.size.outputs);
  out.altitude_m.reserve(flight.size.outputs);
  return out;
}

// [representation][coordinate] -> history at the output times.
using FlightHistories = std::vector<std::vector<std::vector<double>>>;

FlightHistories reserved_flight_histories(const TrajectoryFlight::Prepared& flight) {
  FlightHistories histories(static_cast<std::size_t>(flight.c),
                            std::vector<std::vector<double>>(static_cast<std::size_t>(flight.p)));
  for (auto& per_rep : histories) {
    for (auto& history : per_rep) history.reserve(flight.size.outputs);
  }
  return histories;
}

// At each output time its altitude and the outputs y = C x + D z'' + d w of every
// representation, each band node's rows blended linearly in time.
dynamics::OutputAt recorded_outputs(const TrajectoryFlight::Prepared& flight, const wind::WindProfile& wind,
                                    FlightHistories& histories, TrajectoryResponse& out) {
  return [&flight, &wind, &histories, &out](std::size_t, double t, const Eigen::MatrixXd& x, const Eigen::MatrixXd& rate) {
    const Eigen::Index n = flight.n, c = flight.c, p = flight.p;
    const double start_altitude = flight.start_altitude;
    const auto blend = dynamics::blend_between_nodes(flight.node_times, t);
    const auto& lo = flight.nodes[blend.lower];
    const auto& hi = flight.nodes[blend.upper];
    const double a = 1.0 - blend.weight, b = blend.weight;
    const double h = flight.altitude_at(t);
    const double w = h < start_altitude ? 0.0 : wind.at(std::clamp(h, wind.min_altitude_m(), wind.max_altitude_m()));
    out.time_s.push_back(t);
    out.altitude_m.push_back(h);
    for (Eigen::Index r = 0; r < c; ++r) {
      const auto zdd = rate.col(r).tail(n);
      for (Eigen::Index k = 0; k < p; ++k) {
        double y = a * (lo.state_rows.row(k).dot(x.col(r)) + lo.acceleration_rows.row(k).dot(zdd) + lo.feedthrough[k] * w);
        if (b != 0.0) {
          y += b * (hi.state_rows.row(k).dot(x.col(r)) + hi.acceleration_rows.row(k).dot(zdd) + hi.feedthrough[k] * w);
        }
        out.finite = out.finite && std::isfinite(y);
        histories[static_cast<std::size_t>(r)][static_cast<std::size_t>(k)].push_back(y);
      }
    }
  };
}

// The integration steps of the flight and the outputs among them.
dynamics::TimeVaryingGrid flight_grid(const TrajectoryFlight::Prepared& flight) {
  dynamics::TimeVaryingGrid grid;
  grid.start_s = flight.settings.from_s;
  grid.step_s = flight.size.step_s;
  grid.steps = flight.size.steps;
  grid.steps_per_output = flight.size.outputs > 1 ? flight.size.steps / (flight.size.outputs - 1) : 1;
  return grid;
}

// The histories into the response, by representation code and coordinate.
void move_flight_histories(const TrajectoryFlight::Prepared& flight, FlightHistories& histories, TrajectoryResponse& out) {
  for (Eigen::Index r = 0; r < flight.c; ++r) {
    const std::string code(aero::representation_code(flight.reps[static_cast<std::size_t>(r)]));
    for (Eigen::Index k = 0; k < flight.p; ++k) {
      out.responses[code][flight.coordinates[static_cast<std::size_t>(k)]] =
          std::move(histories[static_cast<std::size_t>(r)][static_cast<std::size_t>(k)]);
    }
  }
}

}  // namespace

TrajectoryResponse TrajectoryFlight::fly(const wind::WindProfile& wind) const {
  const Prepared& flight = *prepared_;
  check_wind_coverage(*flight.vehicle, flight.settings, flight.start_altitude, flight.end_altitude, flight.size, wind);
  WindForcingScratch scratch(flight);
  TrajectoryResponse out = empty_flight_response(flight);
  FlightHistories histories = reserved_flight_histories(flight);
  dynamics::integrate_second_order_rk4(blended_coefficients(flight), flight_wind_forcing(flight, wind, scratch),
                                       Eigen::MatrixXd::Zero(2 * flight.n, flight.c), flight_grid(flight),
                                       recorded_outputs(flight, wind, histories, out));
  move_flight_histories(flight, histories, out);
  out.units = flight.units;
  out.stability = flight.stability;
  return out;
}

void check_trajectory_wind(const vehicle::Vehicle& vehicle, const wind::WindProfile& wind, const TrajectorySettings& settings) {
  const CheckedFlight checked = check_flight(vehicle, settings);
  check_wind_coverage(vehicle, settings, checked.start_altitude, checked.end_altitude, checked.size, wind);
}

TrajectoryResponse trajectory_response(const vehicle::Vehicle& vehicle, const wind::WindProfile& wind,
                                       const std::vector<aero::Representation>& reps,
                                       const std::vector<std::string>& coordinates, const TrajectorySettings& settings) {
  // The times, the bands and the wind's coverage first (cheap), then the preparation.
  check_trajectory_wind(vehicle, wind, settings);
  return TrajectoryFlight(vehicle, reps, coordinates, settings).fly(wind);
}

}  // namespace aeroresp::response
