#include "core/dynamics/gust_entry_response.hpp"

#include "core/parameter_error.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "core/dynamics/exact_integrator.hpp"
#include "core/dynamics/rk4_integrator.hpp"

namespace aeroresp::dynamics {
namespace {

using aero::Representation;
using aero::WindInput;

Eigen::VectorXd forces_to_input(const SecondOrderModel& model, const aero::GeneralizedForces& f, double alpha_w) {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.inputs.size()));
  u[0] = f.normal_force;
  u[1] = f.moment;
  for (std::size_t m = 0; m < f.modal.size(); ++m) u[2 + static_cast<Eigen::Index>(m)] = f.modal[m];
  u[u.size() - 1] = alpha_w;
  return u;
}

// The forcing at ascending times; `one_sided` evaluates the last time from below and the first
// from above (penetration events bound the interval, and the forces may jump there).
Eigen::MatrixXd forcing(const SecondOrderModel& model, const aero::GrowthFunctions& growth, Representation rep,
                        WindInput input, std::vector<double> times, bool one_sided, double settle_s) {
  const auto m = static_cast<Eigen::Index>(model.inputs.size());
  Eigen::MatrixXd u(m, static_cast<Eigen::Index>(times.size()));
  const double alpha_w = input == WindInput::Step ? 1.0 / growth.flow().velocity_mps : 0.0;
  const Eigen::VectorXd settled =
      input == WindInput::Step ? forces_to_input(model, growth.steady_state(), alpha_w) : Eigen::VectorXd::Zero(m);
  // One-sided limits at the ends: x_e/U times U need not round back to x_e, so evaluating at
  // an event time exactly could land on either side of it.
  if (one_sided && times.size() > 1) {
    times.back() -= 1e-12 * std::max(1.0, times.back());
    times.front() += 1e-12 * std::max(1.0, times.front());
  }
  std::vector<double> active;
  for (double t : times) {
    if (t < settle_s) active.push_back(t);
  }
  const bool immersion_impulse = rep == Representation::InstantaneousImmersion && input == WindInput::Impulse;
  aero::GrowthSeries s;
  if (!active.empty() && !immersion_impulse) s = growth.series(rep, input, active);
  for (Eigen::Index k = 0; k < u.cols(); ++k) {
    if (static_cast<std::size_t>(k) < active.size() && !immersion_impulse) {
      u(0, k) = s.normal_force[k];
      u(1, k) = s.moment[k];
      for (std::size_t q = 0; q < s.modal.size(); ++q) u(2 + static_cast<Eigen::Index>(q), k) = s.modal[q][k];
      u(m - 1, k) = alpha_w;
    } else {
      u.col(k) = settled;
    }
  }
  return u;
}

// Joins consecutive pieces, each starting where the previous ended, in one allocation.
Trajectory concatenate(const std::vector<Trajectory>& parts) {
  Trajectory all;
  if (parts.empty()) return all;
  const auto n = parts.front().states.rows();
  Eigen::Index total = 1;
  for (const auto& p : parts) total += static_cast<Eigen::Index>(p.time_s.size()) - 1;
  all.time_s.reserve(static_cast<std::size_t>(total));
  all.states.resize(n, total);
  all.time_s.push_back(parts.front().time_s.front());
  all.states.col(0) = parts.front().states.col(0);
  const bool rates = std::all_of(parts.begin(), parts.end(), [&](const Trajectory& p) { return p.rates.cols() == p.states.cols(); });
  if (rates) {
    all.rates.resize(n, total);
    all.rates.col(0) = parts.front().rates.col(0);
  }
  Eigen::Index at = 1;
  for (const auto& p : parts) {
    const auto add = static_cast<Eigen::Index>(p.time_s.size()) - 1;
    all.time_s.insert(all.time_s.end(), p.time_s.begin() + 1, p.time_s.end());
    all.states.middleCols(at, add) = p.states.rightCols(add);
    // At an event between parts the forcing may jump; the rate kept there is the earlier part's
    // (its left limit), as the state is.
    if (rates) all.rates.middleCols(at, add) = p.rates.rightCols(add);
    at += add;
  }
  return all;
}

// Steps of a free response per block: the first block from the stacked powers of Phi, each
// further one from the columns before it by a power of Phi (one matrix-matrix product a block).
constexpr Eigen::Index kFreeResponseBlock = 32;
constexpr Eigen::Index kLargestFreeBlock = 512;

// Columns start..stop of `states` (column start given) under the quadratic hold: the forced
// steps x_{k+1} = Phi x_k + Gamma [u_k; u_mid; u_{k+1}], u the interval's half-step inputs.
// Within each run of one step length the forcing's part Gamma [...] of every step is one
// matrix-matrix product (the windows [u_k; u_mid; u_{k+1}] overlap by one input: a stride of
// 2m over the 3m rows), written into the states' columns; the recurrence then adds Phi x_k.
void advance_forced(QuadraticHoldSteps& steps, const std::vector<double>& grid, std::size_t start, std::size_t stop,
                    const Eigen::MatrixXd& u, Eigen::MatrixXd& states) {
  const Eigen::Index m = u.rows();
  std::size_t k = start;
  while (k < stop) {
    const double h = grid[k + 1] - grid[k];
    double t_max = std::max(std::abs(grid[k]), std::abs(grid[k + 1]));
    std::size_t end = k + 1;  // the run's last column
    while (end < stop && same_step_length(h, grid[end + 1] - grid[end], std::abs(grid[end + 1]))) ++end;
    t_max = std::max(t_max, std::abs(grid[end]));
    const QuadraticHoldDiscretization& d = steps.at(h, t_max);
    const auto col = static_cast<Eigen::Index>(k), run = static_cast<Eigen::Index>(end - k);
    auto next = states.middleCols(col + 1, run);
    if (m > 0) {
      const Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> windows(
          u.data() + 2 * static_cast<Eigen::Index>(k - start) * m, 3 * m, run, Eigen::OuterStride<>(2 * m));
      next.noalias() = d.gamma() * windows;
    } else {
      next.setZero();
    }
    for (Eigen::Index j = 0; j < run; ++j) states.col(col + j + 1).noalias() += d.phi() * states.col(col + j);
    k = end;
  }
}

// The same without forcing (an impulse's response after the forces have settled): each run of
// equal steps in blocks, x_{k+1..k+B} = [Phi; ...; Phi^B] x_k for the first and
// x_{j+B} = Phi^B x_j for each block after it (the columns of a block are contiguous).
void advance_free(QuadraticHoldSteps& steps, const std::vector<double>& grid, std::size_t start, std::size_t stop,
                  Eigen::MatrixXd& states) {
  const Eigen::Index n = states.rows();
  std::size_t k = start;
  while (k < stop) {
    const double h = grid[k + 1] - grid[k];
    double t_max = std::max(std::abs(grid[k]), std::abs(grid[k + 1]));
    std::size_t end = k + 1;  // the run's last column
    while (end < stop && same_step_length(h, grid[end + 1] - grid[end], std::abs(grid[end + 1]))) ++end;
    t_max = std::max(t_max, std::abs(grid[end]));
    const auto run = static_cast<Eigen::Index>(end - k);
    if (run < 2 * kFreeResponseBlock) {
      const Eigen::MatrixXd& phi = steps.at(h, t_max).phi();
      for (; k < end; ++k) states.col(static_cast<Eigen::Index>(k) + 1).noalias() = phi * states.col(static_cast<Eigen::Index>(k));
      continue;
    }
    const Eigen::MatrixXd& powers = steps.stacked_powers(h, t_max, kFreeResponseBlock);
    const auto col = static_cast<Eigen::Index>(k);
    Eigen::Map<Eigen::VectorXd> first(states.col(col + 1).data(), n * kFreeResponseBlock);
    first.noalias() = powers * states.col(col);
    // Then block after block, x_{j+B} = Phi^B x_j; B doubles (Phi^2B = Phi^B Phi^B) once 2B
    // columns lie behind, up to kLargestFreeBlock, so most of a long run is a few wide products.
    Eigen::MatrixXd power = powers.bottomRows(n), squared(n, n);
    Eigen::Index block = kFreeResponseBlock;
    for (Eigen::Index j = col + 1 + block; j <= static_cast<Eigen::Index>(end);) {
      const Eigen::Index cols = std::min<Eigen::Index>(block, static_cast<Eigen::Index>(end) + 1 - j);
      states.middleCols(j, cols).noalias() = power * states.middleCols(j - block, cols);
      j += cols;
      if (cols == block && block < kLargestFreeBlock) {
        squared.noalias() = power * power;
        power.swap(squared);
        block *= 2;
      }
    }
    k = end;
  }
}

// Whether F = [0 I; A] and G = [0; B] exactly (a second-order model's state space).
bool is_second_order(const LinearSystem& sys) {
  const Eigen::Index n = sys.F.rows();
  if (n % 2 != 0 || n == 0) return false;
  const Eigen::Index h = n / 2;
  return sys.F.topLeftCorner(h, h).isZero(0.0) && sys.F.topRightCorner(h, h).isIdentity(0.0) &&
         sys.G.topRows(h).isZero(0.0);
}

// Columns col..col+cols-1 of the rates F x + G u of a second-order system: the upper half is
// the velocities themselves, the lower half A x + B u, two matrix-matrix products over the
// columns (the upper half's products would be with 0 and 1). `u` (m x cols, column stride
// `u_stride`) or none.
void second_order_rates(const LinearSystem& sys, const Eigen::MatrixXd& states, Eigen::Index col, Eigen::Index cols,
                        const double* u, Eigen::Index u_stride, Eigen::MatrixXd& rates) {
  const Eigen::Index n = sys.F.rows(), h = n / 2, m = sys.G.cols();
  const auto x = states.middleCols(col, cols);
  auto r = rates.middleCols(col, cols);
  r.topRows(h) = x.bottomRows(h);
  r.bottomRows(h).noalias() = sys.F.bottomRows(h) * x;
  if (u != nullptr && m > 0) {
    const Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> inputs(u, m, cols, Eigen::OuterStride<>(u_stride));
    r.bottomRows(h).noalias() += sys.G.bottomRows(h) * inputs;
  }
}

}  // namespace

aero::GrowthFunctions band_growth_functions(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band) {
  const auto method = aero::GrowthFunctions::closed_form_applies(vehicle.body) ? aero::GrowthMethod::ClosedForm
                                                                             : aero::GrowthMethod::Quadrature;
  return aero::GrowthFunctions(vehicle.body, {band.mach, band.velocity_mps, band.dynamic_pressure_pa},
                               band.cg_station_m, band.mode_shapes(), method);
}

Eigen::VectorXd input_delta_weights(const SecondOrderModel& model, const aero::GrowthFunctions& growth,
                                    Representation rep, WindInput input) {
  const auto m = static_cast<Eigen::Index>(model.inputs.size());
  if (input == WindInput::Step) return Eigen::VectorXd::Zero(m);
  const double alpha_w = 1.0 / growth.flow().velocity_mps;
  if (rep == Representation::InstantaneousImmersion) {
    return forces_to_input(model, growth.immersion_impulse_weights(), alpha_w);  // (II-69)-(II-71)
  }
  Eigen::VectorXd w = Eigen::VectorXd::Zero(m);
  w[m - 1] = alpha_w;
  return w;
}

void GustEntryOptions::set_hold(ForcingHold h) {
  const bool first_order = h == ForcingHold::FirstOrder;
  hold = h;
  fine_dt_s = first_order ? 0.0005 : 0.002;
  onset_step_fraction = first_order ? 0.25 : 0.5;
  onset_window = first_order ? 40.0 : 20.0;
}

double GustEntryOptions::integration_steps() const {
  if (integrator == Integrator::Exact) {
    // The forcing lasts at most the body's transit plus the lift growth: well under 2 s.
    return duration_s / coarse_dt_s + std::min(duration_s, 2.0) / std::min(fine_dt_s, coarse_dt_s);
  }
  const double b1 = std::min(schedule.t1_s, duration_s), b2 = std::min(schedule.t2_s, duration_s);
  return static_cast<double>(rk4_refinement) *
         (b1 / schedule.dt1_s + (b2 - b1) / schedule.dt2_s + (duration_s - b2) / schedule.dt3_s);
}

void GustEntryOptions::validate() const {
  require_parameter(duration_s >= 1e-3 && std::isfinite(duration_s), "/duration_s",
                    "the record duration_s must be at least 0.001 s");
  require_parameter(coarse_dt_s > 0.0 && fine_dt_s > 0.0 && std::isfinite(coarse_dt_s), "/output_dt_s",
                    "the integration steps must be > 0");
  require_parameter(rk4_refinement >= 1 && rk4_refinement <= 1000, "/rk4_refinement",
                    "rk4_refinement must lie in 1..1000");
  if (!(integration_steps() <= kMaxIntegrationSteps)) {
    throw ParameterError("/duration_s", "the record needs " + std::to_string(integration_steps()) +
                                            " integration steps; at most 2e7 (a shorter duration_s or a coarser step)");
  }
}

namespace {

// Penetration events inside the forcing (the forces are smooth between them), the forcing's end
// and the record's end, ascending and distinct.
std::vector<double> gust_entry_events(const aero::GrowthFunctions& growth, Representation rep, double settle,
                                      const GustEntryOptions& settings) {
  std::vector<double> events;
  if (rep != Representation::InstantaneousImmersion) {
    const auto e = growth.events();
    for (double t : e.region_entry_s) events.push_back(t);
    for (double t : e.region_exit_s) events.push_back(t);
  }
  events.push_back(settle);
  events.push_back(settings.duration_s);
  std::erase_if(events, [&](double t) { return !(t > 0.0) || t > settings.duration_s; });
  std::sort(events.begin(), events.end());
  events.erase(std::unique(events.begin(), events.end(), [](double a, double b) { return std::abs(a - b) < 1e-12; }),
               events.end());
  return events;
}

// The integration grid, the events among its points.
std::vector<double> gust_entry_grid(const aero::GrowthFunctions& growth, Representation rep, double settle,
                                    const std::vector<double>& events, const GustEntryOptions& settings) {
  std::vector<double> grid;
  if (settings.integrator == Integrator::Exact) {
    // Fine steps through the forcing, refined after each lift-growth onset so that the
    // quadratic hold resolves the f0 transients.
    std::vector<aero::GrowthFunctions::GrowthOnset> onsets;
    if (rep == Representation::PenetrationWithLiftGrowth) onsets = growth.growth_onsets();
    for (double t = 0.0; t < settle - 1e-12;) {
      grid.push_back(t);
      double h = settings.fine_dt_s;
      for (const auto& o : onsets) {
        if (t >= o.time_s - 1e-12 && t < o.time_s + settings.onset_window * o.time_scale_s) {
          h = std::min(h, settings.onset_step_fraction * o.time_scale_s);
        }
      }
      // Land on the next penetration event rather than stepping over it, so the refined
      // steps start right at an onset.
      double next = t + h;
      for (double e : events) {
        if (e > t + 1e-12 && e < next) next = e;
      }
      t = next;
    }
    const double coarse_from = settle;
    const auto coarse_steps = static_cast<long>(std::ceil((settings.duration_s - coarse_from) / settings.coarse_dt_s - 1e-9));
    for (long k = 0; k <= coarse_steps; ++k) grid.push_back(std::min(settings.duration_s, coarse_from + k * settings.coarse_dt_s));
  } else {
    const StepSchedule schedule{settings.schedule.dt1_s, settings.schedule.t1_s, settings.schedule.dt2_s,
                                settings.schedule.t2_s, settings.schedule.dt3_s};
    grid = schedule_times(schedule, settings.duration_s, settings.rk4_refinement);
  }
  grid.insert(grid.end(), events.begin(), events.end());
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end(), [](double a, double b) { return std::abs(a - b) < 1e-10; }),
             grid.end());
  return grid;
}

// The exact discretization with the quadratic hold, interval by interval into one trajectory
// allocated once (no pieces to join).
void march_quadratic_hold(const SecondOrderModel& model, const LinearSystem& sys, const aero::GrowthFunctions& growth,
                          Representation rep, WindInput input, double settle, const std::vector<double>& events,
                          const std::vector<double>& grid, QuadraticHoldCache* shared_steps, GustEntryResponse& out) {
  // The discretizations are shared across intervals and, for exactly equal steps, with the other
  // representations through `shared_steps` (QuadraticHoldSteps: this response's own matching
  // of steps within the tolerance, so it is bit for bit the one computed alone; a cached
  // kernel must equal a fresh one). A cache of another system is not used.
  const bool shareable = shared_steps != nullptr && shared_steps->system().F.rows() == sys.F.rows() &&
                         shared_steps->system().G.cols() == sys.G.cols() && shared_steps->system().F == sys.F &&
                         shared_steps->system().G == sys.G;
  std::optional<QuadraticHoldCache> own;
  if (!shareable) own.emplace(sys);
  QuadraticHoldSteps steps(shareable ? *shared_steps : *own);
  Trajectory& tr = out.trajectory;
  const auto n = sys.F.rows(), m = sys.G.cols();
  tr.time_s = grid;
  tr.states.resize(n, static_cast<Eigen::Index>(grid.size()));
  tr.rates.resize(n, static_cast<Eigen::Index>(grid.size()));
  tr.states.col(0) = out.initial_state;
  const bool immersion_impulse = rep == Representation::InstantaneousImmersion && input == WindInput::Impulse;
  const bool second_order = is_second_order(sys);
  std::size_t start = 0;
  bool first = true;
  for (double stop_time : events) {
    std::size_t stop = start;
    while (stop + 1 < grid.size() && grid[stop + 1] <= stop_time + 1e-10) ++stop;
    if (stop == start) continue;
    // An impulse's forces are zero once settled (forcing() evaluates the first time from
    // above), and II's are deltas only: nothing to hold.
    const double from = grid[start] + 1e-12 * std::max(1.0, grid[start]);
    const bool free = input == WindInput::Impulse && (immersion_impulse || from >= settle);
    Eigen::MatrixXd u;
    if (free) {
      advance_free(steps, grid, start, stop, tr.states);
    } else {
      std::vector<double> half;  // t_0, t_0 + h/2, t_1, ..., t_end
      half.reserve(2 * (stop - start) + 1);
      for (std::size_t k = start; k < stop; ++k) {
        half.push_back(grid[k]);
        half.push_back(0.5 * (grid[k] + grid[k + 1]));
      }
      half.push_back(grid[stop]);
      u = forcing(model, growth, rep, input, std::move(half), true, settle);
      advance_forced(steps, grid, start, stop, u, tr.states);
    }
    // The rates F x + G u: at an event the interval before's (its left limit), as the state.
    const auto lead = static_cast<Eigen::Index>(first ? 0 : 1);
    const auto col = static_cast<Eigen::Index>(start) + lead, cols = static_cast<Eigen::Index>(stop - start) + 1 - lead;
    if (second_order) {
      // u at the grid times: every other column of the half-step inputs.
      second_order_rates(sys, tr.states, col, cols, !free && m > 0 ? u.data() + 2 * lead * m : nullptr, 2 * m, tr.rates);
    } else {
      auto rates = tr.rates.middleCols(col, cols);
      rates.noalias() = sys.F * tr.states.middleCols(col, cols);
      if (!free && m > 0) {  // u at the grid times: every other column of the half-step inputs
        const Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> at_times(u.data() + 2 * lead * m, m, cols,
                                                                                   Eigen::OuterStride<>(2 * m));
        rates.noalias() += sys.G * at_times;
      }
    }
    first = false;
    start = stop;
  }
}

// The other integrators (first-order hold, RK4 on the schedule) event interval by event
// interval, the pieces joined.
Trajectory march_by_pieces(const SecondOrderModel& model, const LinearSystem& sys, const aero::GrowthFunctions& growth,
                           Representation rep, WindInput input, double settle, const std::vector<double>& events,
                           const std::vector<double>& grid, const GustEntryOptions& settings,
                           const Eigen::VectorXd& initial_state) {
  Eigen::VectorXd x = initial_state;
  std::size_t start = 0;
  std::vector<Trajectory> parts;
  for (double stop_time : events) {
    std::size_t stop = start;
    while (stop + 1 < grid.size() && grid[stop + 1] <= stop_time + 1e-10) ++stop;
    if (stop == start) continue;
    const std::vector<double> times(grid.begin() + static_cast<std::ptrdiff_t>(start),
                                    grid.begin() + static_cast<std::ptrdiff_t>(stop) + 1);
    std::vector<double> half;  // t_0, t_0 + h/2, t_1, ..., t_end
    for (std::size_t k = 0; k + 1 < times.size(); ++k) {
      half.push_back(times[k]);
      half.push_back(0.5 * (times[k] + times[k + 1]));
    }
    half.push_back(times.back());
    Trajectory part;
    if (settings.integrator == Integrator::Exact && settings.hold == ForcingHold::FirstOrder) {
      part = integrate_exact(sys, x, times, forcing(model, growth, rep, input, times, true, settle));
    } else {
      const Eigen::MatrixXd u = forcing(model, growth, rep, input, half, true, settle);
      part = settings.integrator == Integrator::Exact ? integrate_exact_quadratic_hold(sys, x, times, u, true)
                                                      : integrate_rk4_sampled(sys, x, times, u);
    }
    x = part.states.col(part.states.cols() - 1);
    parts.push_back(std::move(part));
    start = stop;
  }
  return concatenate(parts);
}

}  // namespace

GustEntryResponse gust_entry_response(const SecondOrderModel& model, const LinearSystem& sys,
                                      const aero::GrowthFunctions& growth, Representation rep, WindInput input,
                                      const GustEntryOptions& settings, QuadraticHoldCache* shared_steps) {
  settings.validate();
  GustEntryResponse out;
  out.initial_state = sys.G * input_delta_weights(model, growth, rep, input);
  const double settle = std::min(growth.settle_time_s(rep), settings.duration_s);
  out.forcing_end_s = settle;
  const std::vector<double> events = gust_entry_events(growth, rep, settle, settings);
  const std::vector<double> grid = gust_entry_grid(growth, rep, settle, events, settings);
  if (settings.integrator == Integrator::Exact && settings.hold == ForcingHold::Quadratic) {
    march_quadratic_hold(model, sys, growth, rep, input, settle, events, grid, shared_steps, out);
  } else {
    out.trajectory = march_by_pieces(model, sys, growth, rep, input, settle, events, grid, settings, out.initial_state);
  }
  return out;
}

std::optional<Eigen::VectorXd> steady_state(const SecondOrderModel& model, const aero::GrowthFunctions& growth,
                                            WindInput input) {
  const auto n = static_cast<Eigen::Index>(model.size());
  if (input == WindInput::Impulse) return Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd k = model.stiffness;
  k.col(0) = model.damping.col(0);  // y0 enters only through y0'
  const Eigen::VectorXd u =
      forces_to_input(model, growth.steady_state(), 1.0 / growth.flow().velocity_mps);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(k);
  if (!lu.isInvertible()) return std::nullopt;
  return Eigen::VectorXd(lu.solve(model.input * u));
}

}  // namespace aeroresp::dynamics
