#pragma once
// The generalized aerodynamic matrix A(k, Mach) of a swept cantilever surface
// (swept_surface.hpp, assumed_modes.hpp) from the Mach box lifting surface
// (mach_box_lifting_surface.hpp) instead of 2-D strips: the assumed modes of eq. 1 of the
// MIT/WADC seed are evaluated at every point of the planform, with the point's swept
// coordinates
//   y_Omega = (x - x_ea0) sin(Omega) + y cos(Omega),  x_Omega = (x - x_ea0) cos(Omega) - y sin(Omega),
//   w = H(y_Omega) + x_Omega A(y_Omega),  dw/dx = sin(Omega) (H' + x_Omega A') + cos(Omega) A,
// x_ea0 the elastic axis at the root. Inboard of the root normal (y_Omega < 0, the root
// triangle) the bending and torsion modes are clamped (w = 0) and the rigid pitch is what it is
// everywhere; outboard of the tip normal (y_Omega > l_Omega) the modes continue linearly.
// Supersonic flight Mach numbers only (M > 1; the method is not a strip method, so there is
// no M cos(Omega) condition). docs/physics/lifting-surface.md.

#include <Eigen/Core>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "core/flutter/assumed_modes.hpp"
#include "core/flutter/flutter_solution.hpp"
#include "core/lifting_surface/mach_box_lifting_surface.hpp"
#include "core/flutter/swept_surface.hpp"

namespace aeroresp::flutter {

// The planform of a swept surface: its leading-edge sweep from the elastic axis's.
TrapezoidalPlanform planform_of(const SweptSurface& surface);

// The assumed modes as deflections of the planform (the header comment).
std::vector<PlanformMode> planform_modes(const SweptSurface& surface, const AssumedModes& modes);

// The grid of the p-k tables of A(k, M) for the lifting surface (tabulated_aerodynamics.hpp's
// points_per_decade and max_k_step): half the default density. Its interpolation error against
// the march is 2.5e-5 of the largest entry of k^2 A for SWS-1 at M 1.3 and 2 over k 0.01-2
// (the default grid's 2.1e-6, 8 per decade and 0.15: 1.2e-4), tested in
// lifting_surface_aerodynamics_test; each node costs a march, so the tables take half the time.
inline constexpr int kLiftingSurfaceTablePointsPerDecade = 12;
inline constexpr double kLiftingSurfaceTableMaxKStep = 0.1;

struct LiftingSurfaceOptions {
  int spanwise_boxes = 16;  // Mach boxes across the semispan
  LocalPistonThickness thickness;  // thickness_ratio 0: the flat plate (linear Mach box)
};

// A(k, M) = Q(k, M) b_ref^2 / (2 pi k^2), the grid and the sampled modes built once per Mach
// number (cached, thread-safe) and the influence coefficients once per call.
class LiftingSurfaceAerodynamics {
 public:
  LiftingSurfaceAerodynamics(const SweptSurface& surface, const AssumedModes& modes, const LiftingSurfaceOptions& options);
  Eigen::MatrixXcd operator()(double reduced_frequency_k, double mach) const;

 private:
  struct AtMach {
    std::unique_ptr<MachBoxLiftingSurface> surface;
    SampledModes modes;
  };
  const AtMach& at_mach(double mach) const;
  TrapezoidalPlanform planform_;
  std::vector<PlanformMode> modes_;
  LiftingSurfaceOptions options_;
  double reference_semichord_m_;
  mutable std::mutex mutex_;
  mutable std::map<double, AtMach> cache_;
};

// The surface's FlutterModel as swept_surface_model's, with the lifting-surface A(k, M).
FlutterModel lifting_surface_flutter_model(const SweptSurface& surface, const AssumedModes& modes,
                                           const Eigen::MatrixXd& stiffness, const Eigen::VectorXd& structural_damping_g,
                                           double reference_frequency_rad_s, const LiftingSurfaceOptions& options);

}  // namespace aeroresp::flutter
