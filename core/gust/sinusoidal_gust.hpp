#pragma once
// A finite train of sinusoidal gusts (N-3C-70-2 eqs. 4.16, 4.36): after the nose enters at
// t = 0 the gust met at penetration time s is W_g(s) = dW sin(omega_g s) for 0 <= s <= nu L_g/U,
// zero otherwise, with omega_g = 2 pi U / L_g. Station loads answer it their delays later, so
// the gust-induced generalized force is a sum of delayed, truncated sinusoids.

#include <vector>

#include "core/gust_aero/lumped_gust_forces.hpp"

namespace aeroresp::gust {

struct SinusoidalGust {
  double amplitude_mps = 0.0;   // dW_g
  double wavelength_m = 0.0;    // L_g
  double cycles = 1.0;          // nu
  double velocity_mps = 0.0;    // U

  double frequency_rad_s() const;  // omega_g
  double duration_s() const;       // nu L_g / U
  double at(double s) const;       // W_g(s)
};

// Throws ParameterError ("/wavelength_m", "/cycles", "/amplitude_mps", the gust_sweep job's
// names) for a non-positive wavelength or cycle count or a negative amplitude, and
// std::invalid_argument for a non-positive velocity (the band's, validated with it).
void validate(const SinusoidalGust& gust);

// One term of the modal forcing g(t) of eq. (4.34): a_n sin(omega_g (t - dt_n)) while station n
// is in the gust, a_n = C_n dW/(U m~) (m/s^2 per unit of the mode's coordinate).
struct ModalGustLoad {
  double delay_s = 0.0;
  double amplitude = 0.0;
};
std::vector<ModalGustLoad> modal_gust_loads(const std::vector<LumpedGustForce>& forces, const SinusoidalGust& gust,
                                            double generalized_mass_kg);
double modal_forcing(const std::vector<ModalGustLoad>& loads, const SinusoidalGust& gust, double t_s);

struct Extremum {
  double value = 0.0;  // the largest magnitude
  double time_s = 0.0;
};

// max_t |P(t)| exactly: between load events P is one sinusoid Im(F e^{i omega_g t}), whose
// peaks are |F| where the phase allows, else an end of the interval.
Extremum max_abs_generalized_force(const std::vector<LumpedGustForce>& forces, const SinusoidalGust& gust);

}  // namespace aeroresp::gust
