#pragma once
// Indicial (unit step wind) and impulsive (unit impulse wind) responses of every coordinate of
// a band's equations of motion, for one aerodynamic representation (CR-326 §III.C, App. III).
//
// The forcing u(t) = [N, M, Q_1..Q_n, alpha_w] comes from the growth functions; a unit step
// wind also feeds alpha_w = 1/U to the flow-angle sensor, a unit impulse wind a delta of weight
// 1/U. Deltas (the flow sensor's, and every force of II's impulse) make the jump
// x(0+) = G w (Tables IX, X). The growth forces are smooth between the penetration events
// (a region's fore or aft end meeting the gust front) and may jump there, so each integrator
// runs interval by interval between those events with one-sided forcing at the ends; after
// the forcing has settled it is constant (step) or zero (impulse).

#include <Eigen/Core>
#include <optional>

#include "core/aero/growth_functions.hpp"
#include "core/dynamics/equations_of_motion.hpp"
#include "core/dynamics/exact_integrator.hpp"
#include "core/dynamics/linear_system.hpp"
#include "core/vehicle/vehicle.hpp"

namespace aeroresp::dynamics {

enum class Integrator {
  Exact,     // matrix exponential + quadratic hold; fine steps through the forcing, coarse after
  Rk4Paper,  // classical RK4 on CR-326 Table I's step schedule (a reproduction mode)
};

// How the exact integrator holds the forcing between grid points.
enum class ForcingHold {
  Quadratic,    // parabola through the step's ends and middle (default; third order)
  FirstOrder,   // straight line (exact for piecewise-linear forcing; second order otherwise)
};

struct GustEntryOptions {
  Integrator integrator = Integrator::Exact;
  ForcingHold hold = ForcingHold::Quadratic;
  double duration_s = 20.0;
  double fine_dt_s = 0.002;    // exact: while the growth forces change (quadratic hold)
  double coarse_dt_s = 0.004;  // exact: after they have settled
  // exact: after each lift-growth onset, steps of onset_step_fraction * (M R/U) for
  // onset_window scales (first-order hold then resolves the f0 transients).
  double onset_step_fraction = 0.5;
  double onset_window = 20.0;
  vehicle::StepSchedule schedule;  // rk4-paper
  int rk4_refinement = 1;          // divide every Table I step by this

  // An upper estimate of the integration steps (the grid's length): the record at the coarse
  // step plus the forcing at the fine one (exact), or Table I's schedule refined (rk4-paper).
  double integration_steps() const;
  // Throws ParameterError at "/duration_s" unless 1e-3 s <= duration_s (a record at least half
  // the finest step of Table I: shorter ones hold no step at all) and the grid has at most
  // kMaxIntegrationSteps steps; at "/output_dt_s" for a coarse step that is not > 0 (the api sets
  // it from output_dt_s); at "/rk4_refinement" unless it is 1..1000.
  void validate() const;
  // The hold and the steps it needs: a straight-line hold takes Table I's first step (0.5 ms)
  // through the forcing and quarter-scale steps for 40 scales after each lift-growth onset,
  // where the quadratic hold's defaults (2 ms; half scales for 20) suffice.
  void set_hold(ForcingHold h);
};

// 2e7 steps: about a minute of work per representation (and 2e7 x 2n doubles of trajectory).
inline constexpr double kMaxIntegrationSteps = 2e7;

struct GustEntryResponse {
  // x = [z; z'] at the integration times (fine where the forcing acts) and the rates
  // x' = F x + G u there (the accelerations of load indicators).
  Trajectory trajectory;
  double forcing_end_s = 0.0;
  Eigen::VectorXd initial_state;  // x(0+)
};

// The band's growth functions: closed form when the body allows it (CR-326's route),
// quadrature otherwise (a contracting region).
aero::GrowthFunctions band_growth_functions(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band);

// Delta weights of u at tau = 0 for this representation and input.
Eigen::VectorXd input_delta_weights(const SecondOrderModel& model, const aero::GrowthFunctions& growth,
                                    aero::Representation representation, aero::WindInput input);

// `steps`: the exact integrator's discretizations of `system`, shared with other calls (the
// representations of a band: one matrix exponential per exactly equal step for all; the
// response is bit for bit the one computed without it); a cache of another system is not used.
GustEntryResponse gust_entry_response(const SecondOrderModel& model, const LinearSystem& system,
                                      const aero::GrowthFunctions& growth, aero::Representation representation,
                                      aero::WindInput input, const GustEntryOptions& settings,
                                      QuadraticHoldCache* steps = nullptr);

// s -> 0 limits (CR-326 App. III, Tables XI-XII), the same for every representation. With the
// translation written in y0' (its drift has no stiffness), `coordinates` holds y0' in place of
// y0. Impulse input: all zero. Step input: the solution of K' z = E u_inf, K' = K with its y0
// column replaced by D's. Empty when that system is singular.
std::optional<Eigen::VectorXd> steady_state(const SecondOrderModel& model, const aero::GrowthFunctions& growth,
                                            aero::WindInput input);

}  // namespace aeroresp::dynamics
