#include "core/unsteady_aero/lifting_surface_aerodynamics.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace aeroresp::flutter {

TrapezoidalPlanform planform_of(const SweptSurface& surface) {
  surface.validate();
  const double f = surface.elastic_axis_chord_fraction, s = surface.semispan_m;
  // The elastic axis runs from f c_r at the root to f c_r + s tan(Omega) at the tip, where
  // the leading edge is f c_t ahead of it.
  const double tip_le = f * surface.root_chord_m + s * std::tan(surface.sweep_rad) - f * surface.tip_chord_m;
  TrapezoidalPlanform p;
  p.root_chord_m = surface.root_chord_m;
  p.tip_chord_m = surface.tip_chord_m;
  p.semispan_m = s;
  p.sweep_le_rad = std::atan2(tip_le, s);
  return p;
}

std::vector<PlanformMode> planform_modes(const SweptSurface& surface, const AssumedModes& modes) {
  const double x_ea0 = surface.elastic_axis_chord_fraction * surface.root_chord_m;
  const double sin_o = std::sin(surface.sweep_rad), cos_o = std::cos(surface.sweep_rad);
  const double length = modes.length_m();
  auto shared = std::make_shared<const AssumedModes>(modes);
  std::vector<PlanformMode> out;
  for (int j = 0; j < modes.size(); ++j) {
    const bool rigid = modes.modes()[static_cast<std::size_t>(j)].kind == ModeKind::RigidPitch;
    out.emplace_back([=](double x, double y) {
      const double y_o = (x - x_ea0) * sin_o + y * cos_o;
      const double x_o = (x - x_ea0) * cos_o - y * sin_o;
      double eta = y_o / length, beyond = 0.0;  // metres past the root or tip normal
      if (eta < 0.0) beyond = y_o, eta = 0.0;
      if (eta > 1.0) beyond = y_o - length, eta = 1.0;
      const ModeSample m = shared->sample(j, eta);
      double h = m.plunge, h_slope = m.plunge_slope, a = m.twist, a_slope = m.twist_rate;
      if (beyond < 0.0 && !rigid) {
        h = h_slope = a = a_slope = 0.0;  // the clamped root triangle
      } else {
        h += h_slope * beyond;
        a += a_slope * beyond;
      }
      return SurfaceDeflection{h + x_o * a, sin_o * (h_slope + x_o * a_slope) + cos_o * a};
    });
  }
  return out;
}

LiftingSurfaceAerodynamics::LiftingSurfaceAerodynamics(const SweptSurface& surface, const AssumedModes& modes,
                                                       const LiftingSurfaceOptions& options)
    : planform_(planform_of(surface)),
      modes_(planform_modes(surface, modes)),
      options_(options),
      reference_semichord_m_(surface.reference_semichord_m()) {
  if (options.spanwise_boxes < 2 || options.spanwise_boxes > 400)
    throw std::invalid_argument("lifting surface: spanwise boxes must be in [2, 400]");
  if (!(options.thickness.thickness_ratio >= 0.0 && options.thickness.thickness_ratio < 0.5) ||
      !(options.thickness.ridge_chord_fraction > 0.0 && options.thickness.ridge_chord_fraction < 1.0))
    throw std::invalid_argument("lifting surface: thickness ratio must be in [0, 0.5), the ridge inside the chord");
}

const LiftingSurfaceAerodynamics::AtMach& LiftingSurfaceAerodynamics::at_mach(double mach) const {
  const std::lock_guard lock(mutex_);
  auto it = cache_.find(mach);
  if (it == cache_.end()) {
    AtMach entry;
    entry.surface = std::make_unique<MachBoxLiftingSurface>(planform_, mach, options_.spanwise_boxes);
    entry.modes = entry.surface->sample(modes_);
    it = cache_.emplace(mach, std::move(entry)).first;
  }
  return it->second;
}

Eigen::MatrixXcd LiftingSurfaceAerodynamics::operator()(double k, double mach) const {
  if (!(k > 0.0) || !std::isfinite(k)) throw std::invalid_argument("lifting surface: k must be finite and > 0");
  if (!(mach > 1.0) || !std::isfinite(mach)) throw std::invalid_argument("lifting surface: needs a supersonic Mach number (> 1)");
  const AtMach& m = at_mach(mach);
  const double b = reference_semichord_m_;
  const LiftingSurfaceSolution solution = m.surface->solve(m.modes, k / b, options_.thickness);
  return solution.Q * (b * b / (2.0 * std::numbers::pi * k * k));
}

FlutterModel lifting_surface_flutter_model(const SweptSurface& surface, const AssumedModes& modes,
                                           const Eigen::MatrixXd& stiffness, const Eigen::VectorXd& structural_damping_g,
                                           double reference_frequency_rad_s, const LiftingSurfaceOptions& options) {
  auto aerodynamics = std::make_shared<const LiftingSurfaceAerodynamics>(surface, modes, options);
  return surface_flutter_model(surface, modes, stiffness, structural_damping_g, reference_frequency_rad_s,
                               [aerodynamics](double k, double mach) { return (*aerodynamics)(k, mach); });
}

}  // namespace aeroresp::flutter
