#pragma once
// Generalized wind forces N, M, Q_m on a slender body of revolution entering a unit step or
// unit impulse side wind: the growth functions of CR-326 §III.B and App. II, for the three
// aerodynamic representations PWLG, PP and II, by two routes that must agree.
//
// Conventions (CR-326 App. II, docs/design.md §2): x from the nose, positive aft; the nose meets
// the gust front at tau = 0 and station x at tau = x/U; wind along +z; N is the normal force
// (+z), M the moment about the c.g. with M = -int (x - x_g) dN, Q_m = int Y_m dN. Step input:
// per (m/s) of wind. Impulse input: per (m/s)*s of wind (the tau-derivative of the step forces).

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "core/aero/lift_growth_integrals.hpp"
#include "core/geometry/body_of_revolution.hpp"
#include "core/geometry/mode_shape.hpp"

namespace aeroresp::aero {

enum class Representation {
  PenetrationWithLiftGrowth,  // "PWLG": delays x/U and lift growth f0
  PurePenetration,            // "PP": delays x/U, quasi-steady (f0 -> Heaviside)
  InstantaneousImmersion,     // "II": every station sees the nose's crossflow at once
};
std::string_view representation_code(Representation r);
std::optional<Representation> parse_representation(std::string_view code);

enum class WindInput { Step, Impulse };

enum class GrowthMethod {
  ClosedForm,  // CR-326 (II-18), (II-25), (II-36) etc. with per-region quadratic mode fits
  Quadrature,  // direct integration of (II-6)-(II-12) over x with the tabulated mode shapes
};

struct FlowCondition {
  double mach = 0.0;
  double velocity_mps = 0.0;
  double dynamic_pressure_pa = 0.0;
};

struct GeneralizedForces {
  double normal_force = 0.0;
  double moment = 0.0;
  std::vector<double> modal;  // Q_1 .. Q_n
};

struct GrowthSeries {
  std::vector<double> normal_force;
  std::vector<double> moment;
  std::vector<std::vector<double>> modal;  // [mode][time]
};

struct GrowthEvents {
  std::vector<double> region_entry_s;  // nose of each lifting (conic) region meets the gust
  std::vector<double> region_exit_s;   // its aft end does
  double total_immersion_s = 0.0;      // L / U
};

class GrowthFunctions {
 public:
  // Throws std::invalid_argument for a non-physical flow, or for ClosedForm on a body with a
  // contracting (boat-tail) lifting region, whose closed form CR-326 does not give.
  GrowthFunctions(geometry::BodyOfRevolution body, FlowCondition flow, double cg_station_m,
                  std::vector<geometry::ModeShape> modes, GrowthMethod method = GrowthMethod::ClosedForm);

  // True when every lifting region expands aft (R' > 0), so the closed form applies.
  static bool closed_form_applies(const geometry::BodyOfRevolution& body);

  // Forces at ascending times tau >= 0. For II with impulse input the forces at tau > 0 are
  // zero: the whole impulse is the delta of immersion_impulse_weights().
  // PWLG's lift-growth integrals are carried along the times (RunningGrowthIntegrals), with f0
  // carried from one increment to the next where they repeat (a uniform grid): IncrementPattern
  // {1, true}.
  GrowthSeries series(Representation representation, WindInput input, std::span<const double> times_s) const;
  // The same, with the increments repeating as `pattern` says (lift_growth_integrals.hpp); the
  // same values to rounding.
  GrowthSeries series(Representation representation, WindInput input, std::span<const double> times_s,
                      IncrementPattern pattern) const;
  GeneralizedForces at(Representation representation, WindInput input, double tau_s) const;

  // The tables of a penetration kernel (core/response/distance_growth_kernel.hpp): the step
  // forces at ascending `nodes` and at ascending `interior` times, and the impulse forces on
  // either side of every node, at tau -+ eps, eps = 1e-12 max(1, tau) (the one below clamped at
  // 0): the one-sided limits at the penetration events. series() at those times, but for PWLG's
  // closed form the impulse above each node, which comes from the step's pass over the nodes
  // (G, H, I there and one evaluation of their integrands and slopes, expanded to first order
  // in eps; the second order is far below rounding) instead of a pass of its own.
  // `interior_per_interval`: how many interior times each node interval holds (a quadrature's
  // nodes), so that the passes carry f0 from interval to interval (IncrementPattern) where the
  // nodes are evenly spaced. Throws std::invalid_argument as series() does.
  struct KernelTables {
    GrowthSeries step_at_nodes, impulse_below, impulse_above, step_at_interior;
  };
  KernelTables kernel_tables(Representation representation, std::span<const double> nodes,
                             std::span<const double> interior, std::size_t interior_per_interval) const;

  // Weights of delta(tau) in the II impulse forces, (II-69)-(II-71); equal to the steady state.
  GeneralizedForces immersion_impulse_weights() const { return steady_state(); }
  // Step forces as tau -> infinity; the same for all three representations (CR-326 App. III).
  GeneralizedForces steady_state() const;

  GrowthEvents events() const;
  // Where lift starts growing (a region's fore end, and its aft end once the front has passed
  // it) and the time scale M R / U of that growth there; an integrator resolves the forcing
  // by taking steps well below the scale for some tens of scales after each onset.
  struct GrowthOnset {
    double time_s = 0.0;
    double time_scale_s = 0.0;
  };
  std::vector<GrowthOnset> growth_onsets() const;
  // First time after which the step normal force stays within `tolerance` of its final value.
  double steady_time_s(Representation representation, double tolerance = 1e-3) const;

  // A time after which the step forces differ from their final values by less than
  // `tolerance` of them (and the impulse forces have died out to that level): the end of the
  // forcing for the equations of motion. From the 0.0405 exp(-0.21 s) tail of 1 - f0 (II-4).
  double settle_time_s(Representation representation, double tolerance = 1e-10) const;

  GrowthMethod method() const { return method_; }
  std::size_t mode_count() const { return modes_.size(); }
  const FlowCondition& flow() const { return flow_; }
  const geometry::BodyOfRevolution& body() const { return body_; }
  // Quadratic fits (II-27)-(II-30) of each mode over each lifting region: [mode][region].
  const std::vector<std::vector<geometry::QuadraticModeFit>>& mode_fits() const { return fits_; }

 private:
  // One lifting conic region, with what the closed form needs of it.
  struct Region {
    geometry::ConicSegment segment;
    double beta = 0.0;         // R'
    double apex_m = 0.0;       // x_a, where the cone meets the axis
    double alpha = 0.0;        // M beta
    std::optional<LiftGrowthIntegrals> integrals;  // closed form only
    std::vector<double> mode_at_apex, mode_slope_at_apex, mode_curvature_coefficient;  // fit about x_a
  };
  // P_k = int (x - x_a)^k S'(x) f0 dx over the penetrated part of a region, k = 0, 1, 2
  // (or their tau-derivatives for impulse input).
  struct Moments {
    double p[3] = {0.0, 0.0, 0.0};
  };
  // `rates_start`, `rates_front`: the integrands at the impulse's arguments when the caller has
  // them (none: evaluated here).
  Moments region_moments(const Region& region, Representation rep, WindInput input, double tau,
                         const GrowthIntegralValues* k_start, const GrowthIntegralValues* k_front,
                         const GrowthIntegralValues* rates_start = nullptr,
                         const GrowthIntegralValues* rates_front = nullptr) const;
  GeneralizedForces assemble(const std::vector<Moments>& moments) const;
  // The same sums appended to a series (`modal` scratch of one entry per mode).
  void append_assembled(const std::vector<Moments>& moments, std::vector<double>& modal, GrowthSeries& out) const;
  GeneralizedForces quadrature_at(Representation rep, WindInput input, double tau) const;

  geometry::BodyOfRevolution body_;
  FlowCondition flow_;
  double cg_station_m_;
  std::vector<geometry::ModeShape> modes_;
  GrowthMethod method_;
  std::vector<Region> regions_;
  std::vector<std::vector<geometry::QuadraticModeFit>> fits_;
};

}  // namespace aeroresp::aero
