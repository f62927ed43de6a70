#include "core/vehicle/plausibility.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/number_text.hpp"

namespace aeroresp::vehicle {
namespace {

// Simpson's rule of f over [a, b] with `intervals` (even) steps.
template <class F>
double plausibility_simpson(F f, double a, double b, int intervals) {
  if (!(b > a)) return 0.0;
  const double h = (b - a) / intervals;
  double sum = f(a) + f(b);
  for (int k = 1; k < intervals; ++k) sum += (k % 2 == 1 ? 4.0 : 2.0) * f(a + k * h);
  return sum * h / 3.0;
}

double max_radius_m(const geometry::BodyOfRevolution& body) {
  return *std::max_element(body.radii_m().begin(), body.radii_m().end());
}

}  // namespace

double envelope_volume_m3(const geometry::BodyOfRevolution& body) {
  double v = 0.0;
  for (const auto& s : body.segments()) {
    // Frustum: pi h (R1^2 + R1 R2 + R2^2) / 3.
    const double a = s.radius_start_m, b = s.radius_end_m;
    v += std::numbers::pi * s.length_m() * (a * a + a * b + b * b) / 3.0;
  }
  return v;
}

namespace {

// What every check measures: the band in its body, with the body's length, largest radius and
// envelope volume, and the words that name the band in a finding.
struct PlausibilitySubject {
  const VehicleBand& band;
  const PlausibilityLimits& limits;
  double length = 0.0, radius = 0.0, mass = 0.0, volume = 0.0;
  std::string band_words;
};

// The band's mass and inertia against the body's size.

// Mean envelope density rho = m / V.
void check_envelope_density(const PlausibilitySubject& subject, std::vector<PlausibilityFinding>& out) {
  const auto& limits = subject.limits;
  const double mass = subject.mass, volume = subject.volume;
  if (volume > 0.0 && mass > 0.0) {
    const double density = mass / volume;
    if (density < limits.min_density_kgpm3 || density > limits.max_density_kgpm3) {
      out.push_back({"mass_kg", "mass " + number_text(mass) + " kg in the body's envelope of " +
                                    number_text(volume) + " m^3 is a mean density of " +
                                    number_text(density) + " kg/m^3, outside " +
                                    number_text(limits.min_density_kgpm3) + "-" +
                                    number_text(limits.max_density_kgpm3) +
                                    " kg/m^3 for a vehicle: is the mass in kg (not tonnes)?" + subject.band_words});
    }
  }
}

// Radius of gyration k = sqrt(I / m) between a fraction of the length and the farthest point
// of the body from the c.g.
void check_radius_of_gyration(const PlausibilitySubject& subject, std::vector<PlausibilityFinding>& out) {
  const auto& band = subject.band;
  const double length = subject.length, radius = subject.radius, mass = subject.mass;
  if (mass > 0.0 && band.pitch_inertia_kgm2 > 0.0) {
    const double k = std::sqrt(band.pitch_inertia_kgm2 / mass);
    const double arm = std::max(band.cg_station_m, length - band.cg_station_m);
    const double k_max = std::hypot(arm, radius), k_min = subject.limits.min_gyration_fraction * length;
    if (k > k_max || k < k_min) {
      out.push_back({"pitch_inertia_kgm2",
                     "pitch inertia " + number_text(band.pitch_inertia_kgm2) + " kg m^2 over mass " +
                         number_text(mass) + " kg is a radius of gyration of " + number_text(k) +
                         " m; a body " + number_text(length) + " m long with its c.g. at " +
                         number_text(band.cg_station_m) + " m allows " + number_text(k_min) + "-" +
                         number_text(k_max) + " m: are the inertia (kg m^2) and the mass (kg) in SI units?" +
                         subject.band_words});
    }
  }
}

// The bending modes against the body's size and the band's mass.

// The lowest bending frequency against a thin-walled free-free tube's (see the header).
void check_lowest_bending_frequency(const PlausibilitySubject& subject, std::vector<PlausibilityFinding>& out) {
  const auto& band = subject.band;
  const auto& limits = subject.limits;
  const double length = subject.length, radius = subject.radius;
  std::size_t lowest = band.bending_modes.size();
  for (std::size_t i = 0; i < band.bending_modes.size(); ++i) {
    if (lowest == band.bending_modes.size() || band.bending_modes[i].frequency_hz < band.bending_modes[lowest].frequency_hz) {
      lowest = i;
    }
  }
  if (lowest < band.bending_modes.size() && radius > 0.0) {
    const double f = band.bending_modes[lowest].frequency_hz;
    const double c = f * length * length / radius;
    if (c < limits.min_bending_speed_mps || c > limits.max_bending_speed_mps) {
      const double f_min = limits.min_bending_speed_mps * radius / (length * length);
      const double f_max = limits.max_bending_speed_mps * radius / (length * length);
      out.push_back({"bending_modes/" + std::to_string(lowest) + "/frequency_hz",
                     "the lowest bending frequency " + number_text(f) + " Hz is outside " +
                         number_text(f_min) + "-" + number_text(f_max) + " Hz for a body " +
                         number_text(length) + " m long of radius " + number_text(radius) +
                         " m (f_1 L^2 / R_max = " + number_text(c) + " m/s, a free-free tube gives " +
                         number_text(limits.min_bending_speed_mps) + "-" +
                         number_text(limits.max_bending_speed_mps) + "): is it in Hz (not rad/s)?" +
                         subject.band_words});
    }
  }
}

// Each generalized mass T_m = int Y_m^2 dm at most the band's mass times the shape's largest square.
void check_generalized_masses(const PlausibilitySubject& subject, std::vector<PlausibilityFinding>& out) {
  const auto& band = subject.band;
  const double length = subject.length, mass = subject.mass;
  for (std::size_t i = 0; i < band.bending_modes.size(); ++i) {
    const auto& mode = band.bending_modes[i];
    if (mode.shape.empty() || mass <= 0.0) continue;
    double y_max = 0.0;
    for (int k = 0; k <= 400; ++k) y_max = std::max(y_max, std::abs(mode.shape.value(length * k / 400.0)));
    const double bound = mass * y_max * y_max;
    if (mode.generalized_mass_kg > bound * 1.0001) {
      out.push_back({"bending_modes/" + std::to_string(i) + "/generalized_mass_kg",
                     "generalized mass " + number_text(mode.generalized_mass_kg) + " kg exceeds the band's mass " +
                         number_text(mass) + " kg times the shape's largest square " +
                         number_text(y_max * y_max) + " (T = int Y^2 dm): is the band's mass_kg in kg?" +
                         subject.band_words});
    }
  }
}

// The propellant's and the engine's masses each below the band's, and the slosh masses' sum too.
void check_component_masses(const PlausibilitySubject& subject, std::vector<PlausibilityFinding>& out) {
  const auto& band = subject.band;
  const double mass = subject.mass;
  const std::string& band_words = subject.band_words;
  double slosh_total = 0.0;
  for (std::size_t i = 0; i < band.slosh_modes.size(); ++i) {
    slosh_total += band.slosh_modes[i].mass_kg;
    if (band.slosh_modes[i].mass_kg >= mass) {
      out.push_back({"slosh_modes/" + std::to_string(i) + "/mass_kg",
                     "slosh mass " + number_text(band.slosh_modes[i].mass_kg) + " kg is not below the band's mass " +
                         number_text(mass) + " kg" + band_words});
    }
  }
  if (band.slosh_modes.size() > 1 && slosh_total >= mass &&
      std::none_of(band.slosh_modes.begin(), band.slosh_modes.end(), [&](const SloshMode& s) { return s.mass_kg >= mass; })) {
    out.push_back({"slosh_modes", "the slosh masses sum to " + number_text(slosh_total) +
                                      " kg, not below the band's mass " + number_text(mass) + " kg" + band_words});
  }
  if (band.engine.mass_kg >= mass && band.engine.mass_kg > 0.0) {
    out.push_back({"engine/mass_kg", "engine mass " + number_text(band.engine.mass_kg) +
                                         " kg is not below the band's mass " + number_text(mass) + " kg" +
                                         band_words});
  }
}

}  // namespace

std::vector<PlausibilityFinding> implausible_band_data(const geometry::BodyOfRevolution& body, const VehicleBand& band,
                                                       const PlausibilityLimits& limits) {
  const PlausibilitySubject subject{band, limits, body.length_m(), max_radius_m(body), band.mass_kg,
                                    envelope_volume_m3(body), " (band " + number_text(band.flight_time_s) + " s)"};
  std::vector<PlausibilityFinding> out;
  check_envelope_density(subject, out);
  check_radius_of_gyration(subject, out);
  check_lowest_bending_frequency(subject, out);
  check_generalized_masses(subject, out);
  check_component_masses(subject, out);
  return out;
}

double moment_table_stiffness(const geometry::BodyOfRevolution& body, const BendingMode& mode) {
  const auto& knots = mode.bending_moment_nm.knots();
  if (knots.empty() || mode.shape.empty()) return 0.0;
  const double from = std::max(0.0, knots.front()), to = std::min(body.length_m(), knots.back());
  return plausibility_simpson(
      [&](double x) { return mode.bending_moment_nm.value(x) * mode.shape.curvature(x); }, from, to, 4000);
}

std::vector<PlausibilityFinding> inconsistent_mode_data(const geometry::BodyOfRevolution& body, const VehicleBand& band,
                                                        const PlausibilityLimits& limits) {
  std::vector<PlausibilityFinding> out;
  for (std::size_t i = 0; i < band.bending_modes.size(); ++i) {
    const auto& mode = band.bending_modes[i];
    if (mode.bending_moment_nm.knots().empty()) continue;
    const double omega = 2.0 * std::numbers::pi * mode.frequency_hz;
    const double stiffness = omega * omega * mode.generalized_mass_kg;
    const double from_table = moment_table_stiffness(body, mode);
    const double ratio = from_table / stiffness;
    if (std::abs(ratio - 1.0) > limits.mode_stiffness_tolerance) {
      // The frequency the table and the generalized mass imply (where the table's stiffness is positive).
      const std::string implied =
          from_table > 0.0
              ? ", the frequency of " + number_text(std::sqrt(from_table / mode.generalized_mass_kg) /
                                                            (2.0 * std::numbers::pi)) + " Hz"
              : "";
      out.push_back({"bending_modes/" + std::to_string(i) + "/bending_moment",
                     "mode " + std::to_string(i + 1) + "'s moment table gives a generalized stiffness int M Y'' dx = " +
                         number_text(from_table) + " N/m, " + number_text(ratio) +
                         " times omega^2 T = " + number_text(stiffness) + " N/m of its frequency " +
                         number_text(mode.frequency_hz) + " Hz and generalized mass" + implied +
                         ": the table belongs to another frequency or shape, so bending_moment@ of this mode is "
                         "inconsistent (give the table that goes with the frequency, M = EI Y'')" +
                         " (band " + number_text(band.flight_time_s) + " s)"});
    }
  }
  return out;
}

}  // namespace aeroresp::vehicle
