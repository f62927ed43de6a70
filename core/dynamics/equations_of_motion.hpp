#pragma once
// The frozen-coefficient equations of motion of a flexible, sloshing, gimballed launch vehicle
// in vertical flight: CR-326 App. I, eqs. (I-1)-(I-10), reduced to second order with the
// control auxiliaries N = beta_c'' and P = N'' of (I-17)-(I-19):
//
//     M z'' + D z' + K z = E u,    u = [N(t), M(t), Q_1(t) .. Q_n(t), alpha_w(t)]
//
// z = [y0, phi, eta_1..eta_n, xi_1..xi_k, (beta_e), beta_c, T^2 N, T^4 P] (T = control time scale,
// see the .cpp; the scaling keeps F well conditioned); beta_e only when the engine
// linkage is compliant (I-6), otherwise beta_e = beta_c. With x = [z; z'] this is CR-326's
// [A]{q'} + [B]{q} = {C} (III-1): 18 first-order states for the C-5 case (2 bending, 2 slosh).
//
// Decisions (derivations in docs/physics/equations-of-motion.md):
// - The aerodynamic terms are built from slender-body theory, dN/dx = -rho (d/dt + U d/dx)[S w],
//   projected on the coordinate shapes 1, -(x - x_g), Y_m. This reproduces every aerodynamic
//   coefficient of (I-1)-(I-3) in terms of A_mi..J_k and fixes three OCR slips: (I-2)'s
//   (2Q/U)[J1 + F2] multiplies phi' (printed phi''), (I-12)'s -(2QF1/U) y0' (printed without Q),
//   and (I-9)'s flow-angle term is -Y_i'(x_v) eta_i (a slope, as (I-17) prints it).
// - (I-4)/(I-5) print "+omega_S xi"; the spring term is omega_S^2 xi (Fig. 40: k_S = omega_S^2 m_S).
// - CR-326 writes damping as T_m omega_m g_m eta' and omega_S g_S xi'; g = 2 zeta (Fig. 40,
//   c_S = omega_S m_S g_S for a spring-mass whose damping ratio is g/2): the catalog holds zeta.
// - Slosh rows are multiplied by m_S so that M is symmetric.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/aero/slender_body_integrals.hpp"
#include "core/dynamics/linear_system.hpp"
#include "core/vehicle/vehicle.hpp"

namespace aeroresp::dynamics {

struct SecondOrderModel {
  Eigen::MatrixXd mass, damping, stiffness;  // M, D, K
  Eigen::MatrixXd input;                     // E
  std::vector<std::string> coordinates;      // y0, phi, eta1.., xi1.., beta_e, beta_c, beta_c_dd, beta_c_4d
  std::vector<std::string> inputs;           // N, M, Q1.., alpha_w
  bool has_control = false;
  double control_time_scale_s = 0.0;  // T of the scaled auxiliaries (0 without control)
  bool has_engine_compliance = false;

  std::size_t size() const { return coordinates.size(); }
  // Index of a coordinate by name, or -1.
  int index_of(std::string_view name) const;
  // x = [z; z'], x' = F x + G u with F = [0 I; -M^-1 K  -M^-1 D], G = [0; M^-1 E].
  LinearSystem state_space() const;
  std::vector<std::string> state_names() const;  // z names, then "<name>_dot"
};

// Throws std::invalid_argument with the offending field named when the band cannot form a
// well-posed model (e.g. a compliant linkage on a massless engine, abar_6 <= 0 with control).
SecondOrderModel assemble_equations_of_motion(const vehicle::VehicleBand& band,
                                              const geometry::BodyOfRevolution& body);

// The band's model without its matrices: its coordinates (in assemble_equations_of_motion's
// order), inputs and flags, after the same checks. What naming an output needs
// (response::output_coordinate reads no matrix) and what a job's estimate needs (the size),
// without the slender-body integrals. control_time_scale_s is the assembled model's alone.
SecondOrderModel model_outline(const vehicle::VehicleBand& band);

}  // namespace aeroresp::dynamics
