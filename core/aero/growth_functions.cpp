#include "core/aero/growth_functions.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/aero/indicial_lift.hpp"
#include "core/numerics/adaptive_quadrature.hpp"

namespace aeroresp::aero {
namespace {


double ipow(double x, int n) {
  double r = 1.0;
  for (int i = 0; i < n; ++i) r *= x;
  return r;
}

double integral_k(const GrowthIntegralValues& v, int k) { return k == 0 ? v.g : (k == 1 ? v.h : v.i); }

}  // namespace

std::string_view representation_code(Representation r) {
  switch (r) {
    case Representation::PenetrationWithLiftGrowth: return "PWLG";
    case Representation::PurePenetration: return "PP";
    case Representation::InstantaneousImmersion: return "II";
  }
  return "?";
}

std::optional<Representation> parse_representation(std::string_view code) {
  if (code == "PWLG") return Representation::PenetrationWithLiftGrowth;
  if (code == "PP") return Representation::PurePenetration;
  if (code == "II") return Representation::InstantaneousImmersion;
  return std::nullopt;
}

bool GrowthFunctions::closed_form_applies(const geometry::BodyOfRevolution& body) {
  const auto lifting = body.lifting_segments();
  return std::all_of(lifting.begin(), lifting.end(), [](const geometry::ConicSegment& s) { return s.slope() > 0.0; });
}

GrowthFunctions::GrowthFunctions(geometry::BodyOfRevolution body, FlowCondition flow, double cg_station_m,
                                 std::vector<geometry::ModeShape> modes, GrowthMethod method)
    : body_(std::move(body)), flow_(flow), cg_station_m_(cg_station_m), modes_(std::move(modes)), method_(method) {
  if (!(flow_.mach > 0.0) || !std::isfinite(flow_.mach)) throw std::invalid_argument("Mach number must be > 0");
  if (!(flow_.velocity_mps > 0.0) || !std::isfinite(flow_.velocity_mps)) {
    throw std::invalid_argument("velocity must be > 0");
  }
  if (!(flow_.dynamic_pressure_pa >= 0.0) || !std::isfinite(flow_.dynamic_pressure_pa)) {
    throw std::invalid_argument("dynamic pressure must be >= 0");
  }
  if (method_ == GrowthMethod::ClosedForm && !closed_form_applies(body_)) {
    throw std::invalid_argument(
        "the closed form of CR-326 App. II covers expanding conic regions only; use the quadrature method for a "
        "body with a contracting region");
  }
  for (std::size_t i = 1; i < body_.radii_m().size(); ++i) {
    if (body_.radii_m()[i] <= 0.0) {
      throw std::invalid_argument("body radius must be > 0 aft of the nose (station " + std::to_string(i) + ")");
    }
  }
  fits_.assign(modes_.size(), {});
  for (const auto& segment : body_.lifting_segments()) {
    Region region;
    region.segment = segment;
    region.beta = segment.slope();
    region.apex_m = segment.apex_station_m();
    region.alpha = flow_.mach * region.beta;
    if (method_ == GrowthMethod::ClosedForm) region.integrals.emplace(region.alpha);
    for (std::size_t m = 0; m < modes_.size(); ++m) {
      const auto fit = geometry::fit_quadratic(modes_[m], segment);
      fits_[m].push_back(fit);
      // Y = a + b x + c x^2 re-expanded about the apex: Y(x_a) + Y'(x_a) (x - x_a) + c (x - x_a)^2.
      region.mode_at_apex.push_back(fit.value(region.apex_m));
      region.mode_slope_at_apex.push_back(fit.b + 2.0 * fit.c * region.apex_m);
      region.mode_curvature_coefficient.push_back(fit.c);
    }
    regions_.push_back(std::move(region));
  }
}

// Closed form of one region (CR-326 II-18, II-25, II-36 and their derivatives II-41..43),
// written for the moments P_k about the apex. With R = beta (x - x_a), the substitution
// gamma = U(tau - x/U)/(M R) gives (x - x_a) = (U tau - x_a)/(1 + M beta gamma), so
//   P_k = 2 pi beta^2/(k+2) [(x_f - x_a)^(k+2) - (x_s - x_a)^(k+2)]            (geometry, = PP)
//       - 2 pi beta^2 (M beta) (U tau - x_a)^(k+2) [K_(k+3)(g_s) - K_(k+3)(g_f)]   (lift growth)
// with K_3, K_4, K_5 = G, H, I, g_s the argument at the region's fore end and g_f at the
// penetrated front (0 while the front is inside the region).
GrowthFunctions::Moments GrowthFunctions::region_moments(const Region& r, Representation rep, WindInput input,
                                                         double tau, const GrowthIntegralValues* k_start,
                                                         const GrowthIntegralValues* k_front,
                                                         const GrowthIntegralValues* given_rates_start,
                                                         const GrowthIntegralValues* given_rates_front) const {
  Moments out;
  const double u = flow_.velocity_mps;
  const auto& s = r.segment;
  const double front_position = u * tau;
  const bool immersed = rep == Representation::InstantaneousImmersion;
  if (!immersed && front_position < s.x_start_m) return out;
  const bool inside = !immersed && front_position < s.x_end_m;
  const double front = inside ? front_position : s.x_end_m;
  const double c = 2.0 * std::numbers::pi * r.beta * r.beta;
  const double xi_f = front - r.apex_m, xi_s = s.x_start_m - r.apex_m;
  for (int k = 0; k < 3; ++k) {
    if (input == WindInput::Step) {
      out.p[k] = c / (k + 2) * (ipow(xi_f, k + 2) - ipow(xi_s, k + 2));
    } else {
      // d/dtau of the geometric part: the front sweeps the region at speed U. II's impulse is
      // a pure delta (handled by the caller), so nothing here.
      out.p[k] = (inside ? c * ipow(xi_f, k + 1) * u : 0.0);
      if (immersed) out.p[k] = 0.0;
    }
  }
  if (rep != Representation::PenetrationWithLiftGrowth) return out;

  const double w = front_position - r.apex_m;  // U (tau - b_n) of CR-326
  const double e_start = flow_.mach * s.radius_start_m / u;
  const double e_front = flow_.mach * s.radius_end_m / u;
  const double mb = r.alpha;
  GrowthIntegralValues rates_start, rates_front;
  if (input == WindInput::Impulse) {
    if (s.radius_start_m > 0.0) {
      rates_start = given_rates_start ? *given_rates_start : r.integrals->integrand((tau - s.x_start_m / u) / e_start);
    }
    if (!inside) rates_front = given_rates_front ? *given_rates_front : r.integrals->integrand((tau - s.x_end_m / u) / e_front);
  }
  const GrowthIntegralValues difference = *k_start - *k_front;
  for (int k = 0; k < 3; ++k) {
    const double d = integral_k(difference, k);
    if (input == WindInput::Step) {
      out.p[k] -= c * mb * ipow(w, k + 2) * d;
    } else {
      double d_rate = 0.0;
      if (s.radius_start_m > 0.0) d_rate += integral_k(rates_start, k) / e_start;
      if (!inside) d_rate -= integral_k(rates_front, k) / e_front;
      out.p[k] -= c * mb * ((k + 2) * ipow(w, k + 1) * u * d + ipow(w, k + 2) * d_rate);
    }
  }
  return out;
}

void GrowthFunctions::append_assembled(const std::vector<Moments>& moments, std::vector<double>& modal,
                                       GrowthSeries& out) const {
  // assemble()'s sums, term by term in its order (the same values), without a GeneralizedForces.
  double normal_force = 0.0, moment = 0.0;
  std::fill(modal.begin(), modal.end(), 0.0);
  const double scale = 2.0 * flow_.dynamic_pressure_pa / flow_.velocity_mps;
  for (std::size_t n = 0; n < regions_.size(); ++n) {
    const auto& r = regions_[n];
    const auto& p = moments[n].p;
    normal_force += scale * p[0];
    moment -= scale * (p[1] + (r.apex_m - cg_station_m_) * p[0]);
    for (std::size_t m = 0; m < modes_.size(); ++m) {
      modal[m] += scale * (r.mode_at_apex[m] * p[0] + r.mode_slope_at_apex[m] * p[1] + r.mode_curvature_coefficient[m] * p[2]);
    }
  }
  out.normal_force.push_back(normal_force);
  out.moment.push_back(moment);
  for (std::size_t m = 0; m < modes_.size(); ++m) out.modal[m].push_back(modal[m]);
}

// N = (2q/U) sum P0; M = -(2q/U) sum [P1 + (x_a - x_g) P0]; Q_m = (2q/U) sum [Y(x_a) P0 + Y'(x_a) P1 + c P2].
GeneralizedForces GrowthFunctions::assemble(const std::vector<Moments>& moments) const {
  GeneralizedForces f;
  f.modal.assign(modes_.size(), 0.0);
  const double scale = 2.0 * flow_.dynamic_pressure_pa / flow_.velocity_mps;
  for (std::size_t n = 0; n < regions_.size(); ++n) {
    const auto& r = regions_[n];
    const auto& p = moments[n].p;
    f.normal_force += scale * p[0];
    f.moment -= scale * (p[1] + (r.apex_m - cg_station_m_) * p[0]);
    for (std::size_t m = 0; m < modes_.size(); ++m) {
      f.modal[m] += scale * (r.mode_at_apex[m] * p[0] + r.mode_slope_at_apex[m] * p[1] +
                             r.mode_curvature_coefficient[m] * p[2]);
    }
  }
  return f;
}

GeneralizedForces GrowthFunctions::at(Representation rep, WindInput input, double tau) const {
  if (method_ == GrowthMethod::Quadrature) return quadrature_at(rep, input, tau);
  if (rep == Representation::InstantaneousImmersion && input == WindInput::Impulse) {
    GeneralizedForces zero;
    zero.modal.assign(modes_.size(), 0.0);
    return zero;
  }
  std::vector<Moments> moments;
  const double u = flow_.velocity_mps;
  for (const auto& r : regions_) {
    GrowthIntegralValues k_start, k_front;
    if (rep == Representation::PenetrationWithLiftGrowth && u * tau >= r.segment.x_start_m) {
      k_start = r.segment.radius_start_m > 0.0
                    ? r.integrals->at((tau - r.segment.x_start_m / u) * u / (flow_.mach * r.segment.radius_start_m))
                    : r.integrals->at_infinity();
      if (u * tau >= r.segment.x_end_m) {
        k_front = r.integrals->at((tau - r.segment.x_end_m / u) * u / (flow_.mach * r.segment.radius_end_m));
      }
    }
    moments.push_back(region_moments(r, rep, input, tau, &k_start, &k_front));
  }
  return assemble(moments);
}

GrowthSeries GrowthFunctions::series(Representation rep, WindInput input, std::span<const double> times) const {
  return series(rep, input, times, IncrementPattern{1, true});
}

GrowthSeries GrowthFunctions::series(Representation rep, WindInput input, std::span<const double> times,
                                     IncrementPattern pattern) const {
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!(times[i] >= 0.0) || (i > 0 && times[i] < times[i - 1])) {
      throw std::invalid_argument("growth-function times must be >= 0 and ascending");
    }
  }
  GrowthSeries out;
  out.normal_force.reserve(times.size());
  out.moment.reserve(times.size());
  out.modal.assign(modes_.size(), {});
  for (auto& q : out.modal) q.reserve(times.size());
  auto push = [&](const GeneralizedForces& f) {
    out.normal_force.push_back(f.normal_force);
    out.moment.push_back(f.moment);
    for (std::size_t m = 0; m < modes_.size(); ++m) out.modal[m].push_back(f.modal[m]);
  };
  if (method_ == GrowthMethod::Quadrature) {
    for (double t : times) push(at(rep, input, t));
    return out;
  }
  // The closed form: at()'s sums time by time, into the series without a GeneralizedForces
  // or a vector of moments per time.
  std::vector<Moments> moments(regions_.size());
  std::vector<double> modal(modes_.size());
  if (rep != Representation::PenetrationWithLiftGrowth) {
    if (rep == Representation::InstantaneousImmersion && input == WindInput::Impulse) {  // a pure delta
      out.normal_force.assign(times.size(), 0.0);
      out.moment.assign(times.size(), 0.0);
      for (auto& q : out.modal) q.assign(times.size(), 0.0);
      return out;
    }
    const GrowthIntegralValues none;
    for (double t : times) {
      for (std::size_t n = 0; n < regions_.size(); ++n) moments[n] = region_moments(regions_[n], rep, input, t, &none, &none);
      append_assembled(moments, modal, out);
    }
    return out;
  }
  // PWLG closed form: the integral arguments grow with tau, so accumulate G, H, I along the
  // series instead of integrating from zero at every time.
  const double u = flow_.velocity_mps;
  std::vector<RunningGrowthIntegrals> start, front;
  // An impulse's moments also take the integrands at the region's ends (region_moments' rates),
  // carried along the series the same way, at region_moments' own arguments.
  std::vector<RunningGrowthIntegrand> start_rate, front_rate;
  for (const auto& r : regions_) {
    start.emplace_back(*r.integrals, pattern);
    front.emplace_back(*r.integrals, pattern);
    start_rate.emplace_back(*r.integrals);
    front_rate.emplace_back(*r.integrals);
  }
  for (double t : times) {
    for (std::size_t n = 0; n < regions_.size(); ++n) {
      const auto& r = regions_[n];
      const auto& s = r.segment;
      GrowthIntegralValues k_start, k_front, rate_start, rate_front;
      const GrowthIntegralValues* given_start = nullptr;
      const GrowthIntegralValues* given_front = nullptr;
      if (u * t >= s.x_start_m) {
        k_start = s.radius_start_m > 0.0 ? start[n].advance_to((t - s.x_start_m / u) * u / (flow_.mach * s.radius_start_m))
                                         : r.integrals->at_infinity();
        if (u * t >= s.x_end_m) {
          k_front = front[n].advance_to((t - s.x_end_m / u) * u / (flow_.mach * s.radius_end_m));
        }
        if (input == WindInput::Impulse) {
          if (s.radius_start_m > 0.0) {
            rate_start = start_rate[n].at((t - s.x_start_m / u) / (flow_.mach * s.radius_start_m / u));
            given_start = &rate_start;
          }
          if (u * t >= s.x_end_m) {
            rate_front = front_rate[n].at((t - s.x_end_m / u) / (flow_.mach * s.radius_end_m / u));
            given_front = &rate_front;
          }
        }
      }
      moments[n] = region_moments(r, rep, input, t, &k_start, &k_front, given_start, given_front);
    }
    append_assembled(moments, modal, out);
  }
  return out;
}

namespace {

// The times just below and just above each node, tau -+ eps with eps = 1e-12 max(1, tau) (the
// one below clamped at 0): the one-sided limits at the penetration events.
void kernel_table_one_sided_times(std::span<const double> nodes, std::vector<double>& below, std::vector<double>& above) {
  below.resize(nodes.size());
  above.resize(nodes.size());
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    const double eps = 1e-12 * std::max(1.0, nodes[j]);
    below[j] = std::max(0.0, nodes[j] - eps);
    above[j] = nodes[j] + eps;
  }
}

// Every table by series() at its own times: the quadrature, and the closed form of PP and II.
GrowthFunctions::KernelTables kernel_tables_by_series(const GrowthFunctions& growth, Representation rep,
                                                      std::span<const double> nodes, std::span<const double> below,
                                                      std::span<const double> above, std::span<const double> interior) {
  GrowthFunctions::KernelTables out;
  out.step_at_nodes = growth.series(rep, WindInput::Step, nodes);
  out.impulse_below = growth.series(rep, WindInput::Impulse, below);
  out.impulse_above = growth.series(rep, WindInput::Impulse, above);
  out.step_at_interior = growth.series(rep, WindInput::Step, interior);
  return out;
}

// series()'s check of its times, for the nodes the pass of kernel_tables() takes itself.
void check_kernel_nodes(std::span<const double> nodes) {
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (!(nodes[i] >= 0.0) || (i > 0 && nodes[i] < nodes[i - 1])) {
      throw std::invalid_argument("growth-function times must be >= 0 and ascending");
    }
  }
}

// An empty series of `modes` modal forces with room for `times` values.
void reserve_kernel_series(GrowthSeries& series, std::size_t modes, std::size_t times) {
  series.normal_force.reserve(times);
  series.moment.reserve(times);
  series.modal.assign(modes, {});
  for (auto& q : series.modal) q.reserve(times);
}

// One region's G, H, I at the present time: at the fore end's and the front's arguments, from
// the running integrals along the nodes (`start_on`, `front_on`: the front has passed that end).
struct RegionEndIntegrals {
  bool start_on = false, front_on = false;
  GrowthIntegralValues k_start, k_front;
};

RegionEndIntegrals region_end_integrals_at(const geometry::ConicSegment& segment, const LiftGrowthIntegrals& integrals,
                                           RunningGrowthIntegrals& start, RunningGrowthIntegrals& front, double t,
                                           double u, double mach) {
  RegionEndIntegrals out;
  if (u * t >= segment.x_start_m) {
    out.start_on = true;
    out.k_start = segment.radius_start_m > 0.0
                      ? start.advance_to((t - segment.x_start_m / u) * u / (mach * segment.radius_start_m))
                      : integrals.at_infinity();
    if (u * t >= segment.x_end_m) {
      out.front_on = true;
      out.k_front = front.advance_to((t - segment.x_end_m / u) * u / (mach * segment.radius_end_m));
    }
  }
  return out;
}

// G, H, I and the integrands at an end's arguments at tb next to t, where the end (fore end
// of radius `radius` at `x`) has `k_at_t` when `on_at_t`: expanded from t when both
// arguments lie in the smooth part (f0 jumps at 0), directly otherwise.
void end_integrals_next_to(const LiftGrowthIntegrals& integrals, double x, double radius, double t, double tb,
                           bool on_at_t, const GrowthIntegralValues& k_at_t, double u, double mach,
                           GrowthIntegralValues& k, GrowthIntegralValues& rate) {
  const double g_t = (t - x / u) * u / (mach * radius), g_b = (tb - x / u) * u / (mach * radius);
  const double e = mach * radius / u;
  const double y_t = (t - x / u) / e, y_b = (tb - x / u) / e;  // region_moments' arguments
  if (on_at_t && g_t > 0.0 && g_b > 0.0 && y_t > 0.0 && y_b > 0.0) {
    GrowthIntegralValues value, slope;
    integrals.integrand_and_slope(y_t, value, slope);
    const double dg = g_b - g_t, dy = y_b - y_t;
    k = {k_at_t.g + dg * value.g, k_at_t.h + dg * value.h, k_at_t.i + dg * value.i};
    rate = {value.g + dy * slope.g, value.h + dy * slope.h, value.i + dy * slope.i};
  } else {
    k = integrals.at(g_b);
    rate = integrals.integrand(y_b);
  }
}

// One region's G, H, I and their integrands at tb just above the node t, from the region's
// values at t (region_end_integrals_at): what region_moments() takes for the impulse there.
struct RegionImpulseIntegrals {
  GrowthIntegralValues k_start, k_front, rate_start, rate_front;
};

RegionImpulseIntegrals region_impulse_integrals_next_to(const geometry::ConicSegment& seg,
                                                        const LiftGrowthIntegrals& integrals,
                                                        const RegionEndIntegrals& at_node, double t, double tb,
                                                        double u, double mach) {
  RegionImpulseIntegrals out;
  if (u * tb >= seg.x_start_m) {
    if (seg.radius_start_m > 0.0) {
      end_integrals_next_to(integrals, seg.x_start_m, seg.radius_start_m, t, tb, at_node.start_on, at_node.k_start, u, mach,
                            out.k_start, out.rate_start);
    } else {
      out.k_start = integrals.at_infinity();
    }
    if (u * tb >= seg.x_end_m) {
      end_integrals_next_to(integrals, seg.x_end_m, seg.radius_end_m, t, tb, at_node.front_on, at_node.k_front, u, mach,
                            out.k_front, out.rate_front);
    }
  }
  return out;
}

}  // namespace

GrowthFunctions::KernelTables GrowthFunctions::kernel_tables(Representation rep, std::span<const double> nodes,
                                                             std::span<const double> interior,
                                                             std::size_t interior_per_interval) const {
  std::vector<double> below, above;
  kernel_table_one_sided_times(nodes, below, above);
  if (method_ == GrowthMethod::Quadrature || rep != Representation::PenetrationWithLiftGrowth) {
    return kernel_tables_by_series(*this, rep, nodes, below, above, interior);
  }
  check_kernel_nodes(nodes);
  // The impulse below each node and the step at the interior times follow their own paths of
  // G, H, I, as series() takes them. Not one path through nodes and interior times, nor the
  // value below a node expanded from the node's: the closed form's moments cancel at long
  // times (the modal forces and the impulse forces by factors of hundreds to thousands, where
  // the kernel has decayed to 1e-8 of its peak), so each path's own rounding and quadrature
  // error shows there, and a trajectory through those kernels moves by up to 3e-10 of its
  // peak with the path (docs/performance.md); the impulse above a node agrees with its own
  // path's to 1e-14 of the kernel's peak.
  KernelTables out;
  // Node to node the increments are full panels; between a quadrature's nodes, short ones.
  const IncrementPattern along_nodes{1, true}, along_interior{std::max<std::size_t>(1, interior_per_interval), true};
  out.impulse_below = series(rep, WindInput::Impulse, below, along_nodes);
  out.step_at_interior = series(rep, WindInput::Step, interior, along_interior);
  reserve_kernel_series(out.step_at_nodes, modes_.size(), nodes.size());
  reserve_kernel_series(out.impulse_above, modes_.size(), nodes.size());
  const double u = flow_.velocity_mps, mach = flow_.mach;
  std::vector<RunningGrowthIntegrals> start, front;
  for (const auto& r : regions_) {
    start.emplace_back(*r.integrals, along_nodes);
    front.emplace_back(*r.integrals, along_nodes);
  }
  // Per region at the present node: G, H, I at the fore end's and the front's arguments.
  std::vector<RegionEndIntegrals> now(regions_.size());
  std::vector<Moments> moments(regions_.size());
  std::vector<double> modal(modes_.size());
  const auto step_forces_at = [&](double t, GrowthSeries& into) {
    for (std::size_t n = 0; n < regions_.size(); ++n) {
      const auto& r = regions_[n];
      now[n] = region_end_integrals_at(r.segment, *r.integrals, start[n], front[n], t, u, mach);
      moments[n] = region_moments(r, rep, WindInput::Step, t, &now[n].k_start, &now[n].k_front);
    }
    append_assembled(moments, modal, into);
  };
  std::vector<Moments> impulse(regions_.size());
  const auto impulse_forces_at = [&](double t, double tb, GrowthSeries& into) {
    for (std::size_t n = 0; n < regions_.size(); ++n) {
      const auto& r = regions_[n];
      const RegionImpulseIntegrals ends = region_impulse_integrals_next_to(r.segment, *r.integrals, now[n], t, tb, u, mach);
      impulse[n] = region_moments(r, rep, WindInput::Impulse, tb, &ends.k_start, &ends.k_front, &ends.rate_start,
                                  &ends.rate_front);
    }
    append_assembled(impulse, modal, into);
  };
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    step_forces_at(nodes[j], out.step_at_nodes);
    impulse_forces_at(nodes[j], above[j], out.impulse_above);
  }
  return out;
}

// Direct quadrature of (II-6)-(II-8) and (II-10)-(II-12) with the interpolated mode shapes.
GeneralizedForces GrowthFunctions::quadrature_at(Representation rep, WindInput input, double tau) const {
  GeneralizedForces f;
  f.modal.assign(modes_.size(), 0.0);
  if (rep == Representation::InstantaneousImmersion && input == WindInput::Impulse) return f;
  const double u = flow_.velocity_mps, mach = flow_.mach, q = flow_.dynamic_pressure_pa;
  const double front_position = u * tau;
  const std::size_t channels = 2 + modes_.size();
  auto weight = [&](std::size_t ch, double x) {
    if (ch == 0) return 1.0;
    if (ch == 1) return -(x - cg_station_m_);
    return modes_[ch - 2].value(x);
  };
  std::vector<double> total(channels, 0.0);
  for (const auto& r : regions_) {
    const auto& s = r.segment;
    const bool immersed = rep == Representation::InstantaneousImmersion;
    if (!immersed && front_position < s.x_start_m) continue;
    const double upper = immersed ? s.x_end_m : std::min(front_position, s.x_end_m);
    // Break points: the spline knots inside the region, so each panel integrand is smooth.
    std::vector<double> breaks{s.x_start_m};
    if (!modes_.empty()) {
      for (double k : modes_.front().stations_m()) {
        if (k > s.x_start_m && k < upper) breaks.push_back(k);
      }
    }
    for (std::size_t m = 1; m < modes_.size(); ++m) {
      for (double k : modes_[m].stations_m()) {
        if (k > s.x_start_m && k < upper) breaks.push_back(k);
      }
    }
    breaks.push_back(upper);
    std::sort(breaks.begin(), breaks.end());
    breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
    for (std::size_t ch = 0; ch < channels; ++ch) {
      std::function<double(double)> integrand;
      double factor = 0.0;
      if (rep == Representation::PenetrationWithLiftGrowth) {
        if (input == WindInput::Step) {
          factor = 2.0 * q / u;
          integrand = [&, ch](double x) {
            const double radius = s.radius_m(x);
            const double gamma = (front_position - x) / (mach * radius);
            return weight(ch, x) * 2.0 * std::numbers::pi * radius * r.beta * indicial_lift(gamma);
          };
        } else {
          factor = 2.0 * q / mach;  // (II-10): (2q/M) int S'/R f0' dx + q S'(U tau)
          integrand = [&, ch](double x) {
            const double radius = s.radius_m(x);
            const double gamma = (front_position - x) / (mach * radius);
            return weight(ch, x) * 2.0 * std::numbers::pi * r.beta * indicial_lift_derivative(gamma);
          };
        }
      } else if (input == WindInput::Step) {
        factor = 2.0 * q / u;
        integrand = [&, ch](double x) { return weight(ch, x) * 2.0 * std::numbers::pi * s.radius_m(x) * r.beta; };
      }
      if (integrand) {
        double sum = 0.0;
        for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
          sum += numerics::integrate_adaptive(integrand, breaks[b], breaks[b + 1], 1e-15, 1e-13).value;
        }
        total[ch] += factor * sum;
      }
      // The front term of the impulse forces: the section just entering carries f0(0) = 1/2 of
      // its quasi-steady lift in PWLG and all of it in PP.
      if (input == WindInput::Impulse && !immersed && front_position < s.x_end_m) {
        const double front_lift = 2.0 * std::numbers::pi * s.radius_m(front_position) * r.beta;
        const double share = rep == Representation::PenetrationWithLiftGrowth ? 1.0 : 2.0;
        total[ch] += share * q * weight(ch, front_position) * front_lift;
      }
    }
  }
  f.normal_force = total[0];
  f.moment = total[1];
  for (std::size_t m = 0; m < modes_.size(); ++m) f.modal[m] = total[2 + m];
  return f;
}

GeneralizedForces GrowthFunctions::steady_state() const {
  return at(Representation::InstantaneousImmersion, WindInput::Step, 0.0);
}

GrowthEvents GrowthFunctions::events() const {
  GrowthEvents e;
  for (const auto& r : regions_) {
    e.region_entry_s.push_back(r.segment.x_start_m / flow_.velocity_mps);
    e.region_exit_s.push_back(r.segment.x_end_m / flow_.velocity_mps);
  }
  e.total_immersion_s = body_.length_m() / flow_.velocity_mps;
  return e;
}

std::vector<GrowthFunctions::GrowthOnset> GrowthFunctions::growth_onsets() const {
  std::vector<GrowthOnset> out;
  const double u = flow_.velocity_mps;
  for (const auto& r : regions_) {
    if (r.segment.radius_start_m > 0.0) out.push_back({r.segment.x_start_m / u, flow_.mach * r.segment.radius_start_m / u});
    out.push_back({r.segment.x_end_m / u, flow_.mach * r.segment.radius_end_m / u});
  }
  return out;
}

double GrowthFunctions::settle_time_s(Representation rep, double tolerance) const {
  if (rep == Representation::InstantaneousImmersion || regions_.empty()) return 0.0;
  const double u = flow_.velocity_mps;
  double horizon = regions_.back().segment.x_end_m / u;
  if (rep == Representation::PenetrationWithLiftGrowth) {
    const double tail_argument = std::log(0.0405 / tolerance) / 0.21005;
    for (const auto& r : regions_) {
      horizon = std::max(horizon, r.segment.x_end_m / u + tail_argument * flow_.mach * r.segment.radius_end_m / u);
    }
  }
  return horizon;
}

double GrowthFunctions::steady_time_s(Representation rep, double tolerance) const {
  if (rep == Representation::InstantaneousImmersion || regions_.empty()) return 0.0;
  // The normal force does not depend on the mode shapes, so the closed form (thousands of
  // times cheaper than quadrature) gives it whenever it applies.
  if (method_ == GrowthMethod::Quadrature && closed_form_applies(body_)) {
    return GrowthFunctions(body_, flow_, cg_station_m_, {}, GrowthMethod::ClosedForm).steady_time_s(rep, tolerance);
  }
  const double u = flow_.velocity_mps;
  const double last_exit = regions_.back().segment.x_end_m / u;
  // Past this time even the slowest region's remaining transient is far below the tolerance.
  const double horizon = settle_time_s(rep, 0.01 * tolerance);
  const double final_value = steady_state().normal_force;
  const double step = std::min(1e-4, last_exit / 2000.0);
  const auto count = static_cast<std::size_t>(std::ceil(horizon / step)) + 1;
  std::vector<double> times(count);
  for (std::size_t i = 0; i < count; ++i) times[i] = step * static_cast<double>(i);
  const auto s = series(rep, WindInput::Step, times);
  double steady = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    if (std::abs(s.normal_force[i] - final_value) > tolerance * std::abs(final_value)) {
      steady = i + 1 < count ? times[i + 1] : times[i];
    }
  }
  return steady;
}

}  // namespace aeroresp::aero
