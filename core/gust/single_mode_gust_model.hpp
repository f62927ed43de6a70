#pragma once
// One bending mode of a vehicle band set up for the sinusoidal gust analysis of
// N-3C-70-2 §4.2: its lumped gust forces, its generalized mass and frequency, and its total
// damping zeta_T = structural + quasi-steady aerodynamic (eq. 4.34). The aerodynamic
// stiffness is left out of the response, as the report does; its ratio to the structural
// stiffness, B sum K / omega^2 (eq. 4.33), is kept so a result can show it is small.

#include <vector>

#include "core/geometry/body_of_revolution.hpp"
#include "core/gust_aero/aerodynamic_damping.hpp"
#include "core/gust_aero/aerodynamic_stiffness.hpp"
#include "core/gust_aero/lumped_gust_forces.hpp"
#include "core/gust/sinusoidal_gust_response.hpp"
#include "core/vehicle/vehicle.hpp"

namespace aeroresp::gust {

struct SingleModeGustModel {
  int mode_number = 1;  // 1-based: odd modes are symmetric about the middle on a uniform beam
  double omega_rad_s = 0.0;
  double generalized_mass_kg = 0.0;
  FlowState flow;
  DampingCoefficients damping_coefficients;
  ModalDamping damping;
  StiffnessCoefficients stiffness_coefficients;
  double aerodynamic_stiffness_ratio = 0.0;  // B sum K / omega^2, B = q S / m~
  std::vector<LumpedGustForce> forces;

  SingleModeOscillator oscillator() const { return {omega_rad_s, damping.total()}; }
};

// Throws std::invalid_argument for a bad configuration or a mode without mass or frequency.
SingleModeGustModel single_mode_gust_model(const geometry::BodyOfRevolution& body, const vehicle::BendingMode& mode,
                                           int mode_number, const FlowState& flow,
                                           const GustAeroConfiguration& config);

}  // namespace aeroresp::gust
