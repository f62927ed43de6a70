#include "core/unsteady_aero/piston_theory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <numbers>

#include "core/numerics/gauss_legendre.hpp"

namespace aeroresp::flutter {
namespace {


// Slope dz_t/dx of the half thickness at xi = x/b in [0, 2] for thickness ratio t/c.
double half_thickness_slope(const AirfoilSection& section, double xi) {
  const double tau = section.thickness_ratio;
  switch (section.thickness_shape) {
    case ThicknessShape::DoubleWedge:
      return xi < 1.0 ? tau : -tau;  // z_t rises linearly to t/2 at midchord
    case ThicknessShape::Biconvex:
      return 2.0 * tau * (1.0 - xi);  // z_t = 2 tau x (c - x) / c
  }
  throw std::invalid_argument("piston theory: unknown thickness shape");
}

// J_n = Int_0^2 (xi - 1/2)^n [1 + kappa s(xi)] dxi, on the two halves of the chord so the
// double wedge's kink falls on a panel edge (the integrands are then cubics: exact).
double chord_moment(int n, double kappa, const AirfoilSection& section) {
  auto integrand = [&](double xi) { return std::pow(xi - 0.5, n) * (1.0 + kappa * half_thickness_slope(section, xi)); };
  return numerics::integrate_gauss_legendre(integrand, 0.0, 1.0, 4) + numerics::integrate_gauss_legendre(integrand, 1.0, 2.0, 4);
}

void require_supersonic(double k, double mach, bool second_order, const AirfoilSection& section) {
  if (!(k > 0.0) || !std::isfinite(k)) throw std::invalid_argument("piston theory: k must be finite and > 0");
  if (!(mach > 1.0) || !std::isfinite(mach)) throw std::invalid_argument("piston theory: Mach must be finite and > 1");
  if (second_order && !(section.thickness_ratio >= 0.0 && section.thickness_ratio < 1.0))
    throw std::invalid_argument("piston theory: thickness ratio must be in [0, 1)");
  if (second_order && !(section.ratio_of_specific_heats > 1.0))
    throw std::invalid_argument("piston theory: ratio of specific heats must be > 1");
}

}  // namespace

OscillatoryCoefficients piston_theory_coefficients(double k, double mach, bool second_order, const AirfoilSection& section) {
  require_supersonic(k, mach, second_order, section);
  const double kappa = second_order ? 0.5 * (section.ratio_of_specific_heats + 1.0) * mach : 0.0;
  const double j0 = chord_moment(0, kappa, section), j1 = chord_moment(1, kappa, section),
               j2 = chord_moment(2, kappa, section);
  const std::complex<double> i(0.0, 1.0);
  const double scale = -2.0 / (std::numbers::pi * mach * k * k);
  OscillatoryCoefficients out;
  out.L_h = scale * (i * k * j0);
  out.L_alpha = scale * (j0 + i * k * j1);
  out.M_h = scale * (i * k * j1);
  out.M_alpha = scale * (j1 + i * k * j2);
  return out;
}

Eigen::MatrixXcd piston_theory_generalized_forces(const std::vector<ChordwiseMode>& modes, double k, double mach,
                                                  bool second_order, const AirfoilSection& section) {
  require_supersonic(k, mach, second_order, section);
  const double kappa = second_order ? 0.5 * (section.ratio_of_specific_heats + 1.0) * mach : 0.0;
  // Panels break at midchord (the double wedge's kink) and at every mode's start, so each
  // integrand is a cubic on each panel: the 4-point rule is exact.
  std::vector<double> breaks{0.0, 1.0, 2.0};
  for (const ChordwiseMode& m : modes) {
    if (!(m.start >= 0.0 && m.start < 2.0)) throw std::invalid_argument("piston theory: a mode must start on the chord");
    breaks.push_back(m.start);
  }
  std::sort(breaks.begin(), breaks.end());
  const std::complex<double> i(0.0, 1.0);
  const int n = static_cast<int>(modes.size());
  Eigen::MatrixXcd forces = Eigen::MatrixXcd::Zero(n, n);
  const double scale = -2.0 / (std::numbers::pi * mach * k * k);
  for (int row = 0; row < n; ++row) {
    for (int col = 0; col < n; ++col) {
      const ChordwiseMode& mi = modes[row];
      const ChordwiseMode& mj = modes[col];
      const double from = std::max(mi.start, mj.start);
      for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
        const double lo = std::max(breaks[s], from), hi = breaks[s + 1];
        if (!(hi > lo)) continue;
        auto part = [&](double xi, bool imaginary) {
          const double weight = mi.deflection(xi) * (1.0 + kappa * half_thickness_slope(section, xi));
          return weight * (imaginary ? k * mj.deflection(xi) : mj.slope);
        };
        const double re = numerics::integrate_gauss_legendre([&](double xi) { return part(xi, false); }, lo, hi, 4);
        const double im = numerics::integrate_gauss_legendre([&](double xi) { return part(xi, true); }, lo, hi, 4);
        forces(row, col) += scale * (re + i * im);
      }
    }
  }
  return forces;
}

}  // namespace aeroresp::flutter
