#pragma once
// Unsteady supersonic lifting surface by the Mach box method (docs/physics/lifting-surface.md):
// the potential of the oscillating source sheet (mach_box_influence.hpp) marched row by row
// over the characteristic-box grid (mach_box_grid.hpp), with the upwash of the diaphragm and
// wake boxes solved as they are reached, and the generalized forces integrated from the
// potential by parts along each strip (no differentiation of the potential).
//
// Conventions as in the 2-D theories (oscillatory_coefficients.hpp): time factor
// e^{i omega t}, a mode is a DOWNWARD deflection w(x, y) of the surface per unit generalized
// coordinate, the generalized force F_i = Int (-Delta p) w_i dA over the half wing (the
// mirrored half's influence included; symmetric motions), Delta p = p_lower - p_upper =
// 2 rho (i omega + U d/dx) phi, phi the upper-surface potential, W = -(i omega w + U dw/dx)
// the upwash. The forces are returned in dynamic-pressure form,
//   F_i = (rho U^2 / 2) Sum_j Q_ij q_j      [Q in m^2 times the units of w_i w_j / m^2],
// which is finite at omega = 0; the seed's normalization is A = Q b^2 / (2 pi k^2).

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/lifting_surface/mach_box_grid.hpp"

namespace aeroresp::flutter {

// A mode's downward deflection and its streamwise slope at a point of the planform.
struct SurfaceDeflection {
  double w = 0.0;
  double w_x = 0.0;
};
using PlanformMode = std::function<SurfaceDeflection(double x_m, double y_m)>;

// Rigid plunge (w = 1 m down) and pitch about a spanwise axis at x = pitch_axis_x_m
// (w = x - x_a per rad, nose up).
std::vector<PlanformMode> rigid_plunge_and_pitch(double pitch_axis_x_m);

// The modes sampled where the method needs them: at the wing boxes' centres (the upwash) and
// at each strip's integration nodes (leading edge, wing box centres, trailing edge).
struct SampledModes {
  int count = 0;
  Eigen::MatrixXd center_w, center_w_x;   // wing boxes (grid order) x modes
  std::vector<Eigen::MatrixXd> node_w, node_w_x;  // per strip: nodes x modes
};

struct LiftingSurfaceSolution {
  Eigen::MatrixXcd Q;                 // modes x modes (rows: force i, columns: motion j)
  std::vector<Eigen::MatrixXcd> strip_Q;  // per strip, summing to Q
  Eigen::MatrixXcd potential;         // phi / U [m] at every box (grid order) x motions
  Eigen::MatrixXcd strip_potential_te;  // phi_te / U per strip x motions
};

// Thickness by local piston theory applied to the Mach box pressures (docs/physics/lifting-surface.md
// § "Thickness"): the second-order piston pressure of a surface with half thickness z_t(x)
// (Ashley & Zartarian 1956; core/unsteady_aero/piston_theory.hpp) multiplies the part of the pressure
// jump linear in the motion by 1 + kappa dz_t/dx, kappa = (gamma + 1) M / 2; here that local
// factor multiplies the linear Mach box jump:
//   Delta p_thick(x, y) = Delta p(x, y) [1 + kappa dz_t/dx(x, y)].
// The section is a double wedge of thickness ratio t/c (streamwise) with its ridge at
// ridge_chord_fraction of the local chord: dz_t/dx = t/(2 r c) ahead of it, -t/(2 (1 - r) c) aft.
struct LocalPistonThickness {
  double thickness_ratio = 0.0;         // t/c; 0: the flat plate
  double ridge_chord_fraction = 0.5;    // r: maximum thickness, aft of the leading edge
  double gamma = 1.4;                   // ratio of specific heats
};

class MachBoxLiftingSurface {
 public:
  MachBoxLiftingSurface(const TrapezoidalPlanform& planform, double mach, int spanwise_boxes);

  const MachBoxGrid& grid() const { return grid_; }
  SampledModes sample(const std::vector<PlanformMode>& modes) const;
  // omega_over_u = omega / U [1/m] >= 0 (0: steady).
  // With `thickness`, the generalized forces carry the local piston factor (LocalPistonThickness);
  // the potential is the flat plate's either way.
  LiftingSurfaceSolution solve(const SampledModes& modes, double omega_over_u,
                               const LocalPistonThickness& thickness = {}) const;
  // Delta p / q at the wing boxes (grid order of wing boxes) for motion column j of a
  // solution: 4 (i omega/U phi + d phi/dx), the slope from the strip's nodes.
  Eigen::VectorXcd pressure_jump(const LiftingSurfaceSolution& solution, int motion, double omega_over_u) const;
  // The integration nodes (x) of strip s: leading edge, wing box centres, trailing edge.
  std::vector<double> strip_nodes(int strip) const;
  // Grid index of every wing box, in the order of SampledModes::center_*.
  const std::vector<int>& wing_boxes() const { return wing_boxes_; }

 private:
  MachBoxGrid grid_;
  std::vector<int> wing_boxes_;
  std::vector<int> wing_slot_;  // grid index -> wing box slot or -1
};

}  // namespace aeroresp::flutter
