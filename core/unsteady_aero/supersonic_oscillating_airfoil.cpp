#include "core/unsteady_aero/supersonic_oscillating_airfoil.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <numbers>

#include "core/numerics/gauss_legendre.hpp"

namespace aeroresp::flutter {
namespace {

using cd = std::complex<double>;
constexpr double kChord = 2.0;         // in semichords
constexpr double kQuarterChord = 0.5;  // from the leading edge, in semichords

// Kernel moments m_n = Int_0^2 K(r) r^n dr, n = 0..4, K(r) = e^{-i wbar r} J0(wbar r / M).
// phi(xi) = -(1/beta) Int_0^xi w(xi - r) K(r) dr; swapping the order of integration,
//   Int_0^2 g(xi) phi(xi) dxi = -(1/beta) Int_0^2 K(r) G(r) dr,  G(r) = Int_0^{2-r} g(r + u) w(u) du,
// and G is a polynomial in r of degree <= 4 for linear w and g, so every quantity of every
// motion is a combination of these five moments: one pass over the kernel per (k, M).
std::array<cd, 5> kernel_moments(double k, double mach) {
  const double beta = std::sqrt(mach * mach - 1.0);
  const double wbar = k * mach * mach / (beta * beta);
  const double bessel_scale = wbar / mach;
  // The kernel turns through (wbar + wbar/M) radians per semichord; keep each panel under
  // about pi/2 of phase for the 16-point rule.
  const double phase = (wbar + bessel_scale) * kChord;
  const int panels = std::clamp(static_cast<int>(std::ceil(phase / (0.5 * std::numbers::pi))), 1, 4000);
  const auto& rule = numerics::gauss_legendre(16);
  const double h = kChord / panels;
  std::array<cd, 5> m{};
  for (int p = 0; p < panels; ++p) {
    const double mid = (p + 0.5) * h;
    for (std::size_t n = 0; n < rule.nodes.size(); ++n) {
      const double r = mid + 0.5 * h * rule.nodes[n];
      cd term = (0.5 * h * rule.weights[n]) * std::polar(std::cyl_bessel_j(0.0, bessel_scale * r), -wbar * r);
      for (cd& moment : m) moment += term, term *= r;
    }
  }
  return m;
}

// Coefficients of a polynomial in r, lowest first.
using Poly = std::array<cd, 5>;

cd integrate_against(const Poly& p, const std::array<cd, 5>& m) {
  cd s = 0.0;
  for (int n = 0; n < 5; ++n) s += p[n] * m[n];
  return s;
}

// Dimensionless upwash w/U = c0 + c1 xi of one unit motion.
struct LinearUpwash {
  cd c0, c1;
};

// Lift up and nose-up moment about the quarter chord per pi rho b^3 omega^2 (resp. b^4) of a
// unit motion, with the seed's sign (force positive down): returns (L coefficient, M coefficient).
std::pair<cd, cd> coefficients_of(const LinearUpwash& w, double k, double mach, const std::array<cd, 5>& m) {
  const double beta = std::sqrt(mach * mach - 1.0);
  const cd c0 = w.c0, c1 = w.c1;
  // With s = 2 - r:
  //   phi(2):            w(s) = c0 + c1 s
  //   g = 1:             G1 = c0 s + c1 s^2/2
  //   g = xi - 1/2:      G2 = (r - 1/2) G1 + c0 s^2/2 + c1 s^3/3
  // expanded in powers of r (s = 2 - r).
  const Poly s1{2.0, -1.0, 0.0, 0.0, 0.0};
  const Poly s2{4.0, -4.0, 1.0, 0.0, 0.0};
  const Poly s3{8.0, -12.0, 6.0, -1.0, 0.0};
  Poly te{}, g1{}, g2{};
  for (int n = 0; n < 5; ++n) {
    te[n] = c0 * (n == 0 ? 1.0 : 0.0) + c1 * s1[n];
    g1[n] = c0 * s1[n] + 0.5 * c1 * s2[n];
  }
  for (int n = 0; n < 5; ++n) {
    g2[n] = -kQuarterChord * g1[n] + (n > 0 ? g1[n - 1] : cd(0.0)) + 0.5 * c0 * s2[n] + c1 * s3[n] / 3.0;
  }
  const double scale = -1.0 / beta;
  const cd phi_te = scale * integrate_against(te, m);
  const cd phi_int = scale * integrate_against(g1, m);
  const cd phi_arm = scale * integrate_against(g2, m);
  const cd i(0.0, 1.0);
  // L = 2 rho U^2 b [i k Int phi + phi(2)];  M_qc = -2 rho U^2 b^2 [i k Int phi (xi - 1/2)
  // + phi(2) (2 - 1/2) - Int phi];  pi rho b^3 omega^2 = pi rho b U^2 k^2.
  const double norm = std::numbers::pi * k * k;
  const cd lift = 2.0 * (i * k * phi_int + phi_te);
  const cd moment = -2.0 * (i * k * phi_arm + (kChord - kQuarterChord) * phi_te - phi_int);
  return {-lift / norm, moment / norm};
}

}  // namespace

OscillatoryCoefficients supersonic_coefficients(double k, double mach) {
  if (!(k > 0.0) || !std::isfinite(k)) throw std::invalid_argument("supersonic_coefficients: k must be finite and > 0");
  if (!(mach > 1.0) || !std::isfinite(mach)) throw std::invalid_argument("supersonic_coefficients: Mach must be finite and > 1");
  const cd i(0.0, 1.0);
  // Upwash of the surface z = -h - (x - x_qc) alpha: w/U = -i k h/b - alpha [1 + i k (xi - 1/2)].
  const LinearUpwash plunge{-i * k, 0.0};                        // h/b = 1
  const LinearUpwash pitch{-(1.0 - i * k * kQuarterChord), -i * k};  // alpha = 1 about x_qc
  const auto moments = kernel_moments(k, mach);
  const auto [l_h, m_h] = coefficients_of(plunge, k, mach, moments);
  const auto [l_a, m_a] = coefficients_of(pitch, k, mach, moments);
  return {l_h, l_a, m_h, m_a};
}

}  // namespace aeroresp::flutter

namespace aeroresp::flutter {

namespace {

void check_generalized_force_inputs(const std::vector<ChordwiseMode>& modes, double k, double mach) {
  if (!(k > 0.0) || !std::isfinite(k)) throw std::invalid_argument("supersonic_generalized_forces: k must be finite and > 0");
  if (!(mach > 1.0) || !std::isfinite(mach)) throw std::invalid_argument("supersonic_generalized_forces: Mach must be finite and > 1");
  for (const ChordwiseMode& m : modes) {
    if (!(m.start >= 0.0 && m.start < kChord) || !std::isfinite(m.offset) || !std::isfinite(m.slope))
      throw std::invalid_argument("supersonic_generalized_forces: a mode must start on the chord, 0 <= start < 2");
  }
}

// Panels in r break at every s_i - s_j and 2 - s_j so each G(r) is smooth on each panel.
std::vector<double> mode_kernel_breaks(const std::vector<ChordwiseMode>& modes) {
  std::vector<double> breaks{0.0, kChord};
  for (const ChordwiseMode& mi : modes) {
    for (const ChordwiseMode& mj : modes) {
      for (const double r : {mi.start - mj.start, kChord - mj.start}) {
        if (r > 1e-12 && r < kChord - 1e-12) breaks.push_back(r);
      }
    }
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end(), [](double x, double y) { return y - x < 1e-12; }), breaks.end());
  return breaks;
}

// The potentials of the chordwise modes at one (k, M), by quadrature of the kernel
// K(r) = e^{-i wbar r} J0(wbar r / M): the 16-point rule on panels between the breaks, each
// under about pi/2 of the kernel's phase.
class ModePotentials {
 public:
  ModePotentials(const std::vector<ChordwiseMode>& modes, double k, double mach)
      : k_(k), beta_(std::sqrt(mach * mach - 1.0)) {
    const double wbar = k * mach * mach / (beta_ * beta_);
    const double bessel_scale = wbar / mach;
    const std::vector<double> breaks = mode_kernel_breaks(modes);
    const auto& rule = numerics::gauss_legendre(16);
    const double phase_per_semichord = wbar + bessel_scale;
    for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
      const double lo = breaks[s], len = breaks[s + 1] - lo;
      const int panels = std::clamp(static_cast<int>(std::ceil(phase_per_semichord * len / (0.5 * std::numbers::pi))), 1, 4000);
      const double h = len / panels;
      for (int p = 0; p < panels; ++p) {
        for (std::size_t n = 0; n < rule.nodes.size(); ++n) {
          const double r = lo + (p + 0.5 + 0.5 * rule.nodes[n]) * h;
          nodes_.push_back(r);
          weighted_kernel_.push_back((0.5 * h * rule.weights[n]) * std::polar(std::cyl_bessel_j(0.0, bessel_scale * r), -wbar * r));
        }
      }
    }
  }

  // Dimensionless upwash w/U of mode j at xi: the surface z_up = -b z_j moves into the flow.
  cd upwash(const ChordwiseMode& m, double xi) const {
    const cd i(0.0, 1.0);
    return xi < m.start ? cd(0.0) : -(i * k_ * m.deflection(xi) + m.slope);
  }

  // phi_j(x) / (b U) = -(1/beta) Int_0^{x - s_j} w_j(x - r) K(r) dr.
  cd potential_at(const ChordwiseMode& mj, double x) const {
    cd sum = 0.0;
    for (std::size_t q = 0; q < nodes_.size(); ++q) {
      if (nodes_[q] < x - mj.start) sum += weighted_kernel_[q] * upwash(mj, x - nodes_[q]);
    }
    return -sum / beta_;
  }

  // Int_{s_i}^2 g(xi) phi_j(xi) dxi for g(xi) = g0 + g1 xi; the inner integral of a product of
  // two linear functions is exact with the 2-point rule.
  cd weighted_potential(const ChordwiseMode& mi, const ChordwiseMode& mj, double g0, double g1) const {
    const auto& inner = numerics::gauss_legendre(2);
    cd sum = 0.0;
    for (std::size_t q = 0; q < nodes_.size(); ++q) {
      const double r = nodes_[q];
      const double lo = std::max(mi.start, r + mj.start);
      if (lo >= kChord) continue;
      const double half = 0.5 * (kChord - lo), mid = 0.5 * (kChord + lo);
      cd g_r = 0.0;
      for (std::size_t n = 0; n < inner.nodes.size(); ++n) {
        const double xi = mid + half * inner.nodes[n];
        g_r += inner.weights[n] * (g0 + g1 * xi) * upwash(mj, xi - r);
      }
      sum += weighted_kernel_[q] * (half * g_r);
    }
    return -sum / beta_;
  }

 private:
  double k_, beta_;
  std::vector<double> nodes_;
  std::vector<cd> weighted_kernel_;  // quadrature weight times K(r)
};

}  // namespace

Eigen::MatrixXcd supersonic_generalized_forces(const std::vector<ChordwiseMode>& modes, double k, double mach) {
  check_generalized_force_inputs(modes, k, mach);
  const ModePotentials potentials(modes, k, mach);
  const cd i(0.0, 1.0);
  const int n = static_cast<int>(modes.size());
  Eigen::MatrixXcd forces(n, n);
  const double norm = -2.0 / (std::numbers::pi * k * k);
  for (int col = 0; col < n; ++col) {
    const ChordwiseMode& mj = modes[col];
    const cd phi_te = potentials.potential_at(mj, kChord);
    for (int row = 0; row < n; ++row) {
      const ChordwiseMode& mi = modes[row];
      // Int p_down z_i dx = -2 rho b U^2 Int_{s_i}^2 (i k phi + phi') z_i dxi, by parts.
      const cd with_shape = potentials.weighted_potential(mi, mj, mi.offset, mi.slope);
      const cd with_slope = potentials.weighted_potential(mi, mj, mi.slope, 0.0);
      const cd boundary = phi_te * mi.deflection(kChord) - potentials.potential_at(mj, mi.start) * mi.deflection(mi.start);
      forces(row, col) = norm * (i * k * with_shape + boundary - with_slope);
    }
  }
  return forces;
}

}  // namespace aeroresp::flutter
