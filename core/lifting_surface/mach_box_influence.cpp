#include "core/lifting_surface/mach_box_influence.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/numerics/gauss_legendre.hpp"

namespace aeroresp::flutter {
namespace {

using cd = std::complex<double>;
constexpr double kHalfPi = 0.5 * std::numbers::pi;

// The angular limits of source box column offset n at distance X (X > 0): the part of
// Y in [n - 1/2, n + 1/2] inside |Y| < X, as theta = arcsin(Y/X).
std::pair<double, double> angular_limits(int n, double x) {
  const double y1 = std::max(n - 0.5, -x), y2 = std::min(n + 0.5, x);
  if (!(y2 > y1)) return {0.0, 0.0};
  return {std::asin(std::clamp(y1 / x, -1.0, 1.0)), std::asin(std::clamp(y2 / x, -1.0, 1.0))};
}

cd box_integral(int m, int n, double w, double mach) {
  n = std::abs(n);
  const double lo = std::max(0.0, m - 0.5), hi = m + 0.5;
  const double start = n == 0 ? lo : std::max(lo, n - 0.5);
  if (!(hi > start)) return 0.0;
  std::vector<double> breaks{start};
  for (const double kink : {std::abs(n - 0.5), n + 0.5}) {
    if (kink > start + 1e-14 && kink < hi - 1e-14) breaks.push_back(kink);
  }
  breaks.push_back(hi);
  std::sort(breaks.begin(), breaks.end());
  const auto& outer = numerics::gauss_legendre(8);
  cd sum = 0.0;
  for (std::size_t p = 0; p + 1 < breaks.size(); ++p) {
    const double a = breaks[p], length = breaks[p + 1] - a;
    // X = a + length u^2: the square-root change of the angular limits at X = a (where the
    // cone cuts a box edge) becomes smooth in u.
    const int panels = std::clamp(static_cast<int>(std::ceil(w * (1.0 + 1.0 / mach) * length)), 1, 64);
    for (int q = 0; q < panels; ++q) {
      const double u_lo = static_cast<double>(q) / panels, u_len = 1.0 / panels;
      for (std::size_t g = 0; g < outer.nodes.size(); ++g) {
        const double u = u_lo + 0.5 * u_len * (1.0 + outer.nodes[g]);
        const double x = a + length * u * u;
        if (!(x > 0.0)) continue;
        const double jacobian = 2.0 * length * u * 0.5 * u_len * outer.weights[g];
        const auto [t1, t2] = angular_limits(n, x);
        if (!(t2 > t1)) continue;
        // Int cos(c cos theta) d theta, c = w X / M: smooth, Gauss with enough points for c.
        const double c = w * x / mach;
        const int points = std::clamp(8 + static_cast<int>(c * (t2 - t1) / kHalfPi), 8, 64);
        const auto& inner = numerics::gauss_legendre(static_cast<std::size_t>(points));
        double angular = 0.0;
        if (c == 0.0) {
          angular = t2 - t1;
        } else {
          const double half = 0.5 * (t2 - t1), mid = 0.5 * (t1 + t2);
          for (std::size_t h = 0; h < inner.nodes.size(); ++h)
            angular += inner.weights[h] * std::cos(c * std::cos(mid + half * inner.nodes[h]));
          angular *= half;
        }
        sum += jacobian * angular * std::polar(1.0, -w * x);
      }
    }
  }
  return sum;
}

// Int arcsin(a/X) dX (|a| <= X).
double arcsin_antiderivative(double a, double x) {
  const double r = std::sqrt(std::max(0.0, x * x - a * a));
  return x * std::asin(std::clamp(a / x, -1.0, 1.0)) + (a == 0.0 ? 0.0 : a * std::log(x + r));
}

}  // namespace

Eigen::MatrixXcd mach_box_influence(int rows, int max_offset, double w, double mach) {
  if (rows < 1 || max_offset < 0) throw std::invalid_argument("mach_box_influence: need rows >= 1 and max_offset >= 0");
  if (!(w >= 0.0) || !std::isfinite(w)) throw std::invalid_argument("mach_box_influence: scaled frequency must be >= 0");
  if (!(mach > 1.0) || !std::isfinite(mach)) throw std::invalid_argument("mach_box_influence: Mach must be > 1");
  Eigen::MatrixXcd table = Eigen::MatrixXcd::Zero(rows, max_offset + 1);
  for (int m = 0; m < rows; ++m) {
    for (int n = 0; n <= std::min(m, max_offset); ++n) table(m, n) = box_integral(m, n, w, mach);
  }
  return table;
}

double steady_mach_box_influence(int m, int n) {
  n = std::abs(n);
  const double lo = std::max(0.0, m - 0.5), hi = m + 0.5;
  const double y1 = n - 0.5, y2 = n + 0.5;
  // theta_2(X) = arcsin(min(Y2, X)/X): pi/2 below X = Y2; theta_1 likewise with -X.
  const auto upper = [&](double x) {  // Int theta_2 dX from 0 to x
    if (x <= y2) return kHalfPi * x;
    return kHalfPi * y2 + arcsin_antiderivative(y2, x) - arcsin_antiderivative(y2, y2);
  };
  const auto lower = [&](double x) {  // Int theta_1 dX from 0 to x, theta_1 = arcsin(max(Y1, -X)/X)
    if (y1 < 0.0) {  // n = 0: Y1 = -1/2 is symmetric to Y2
      return -upper(x);
    }
    if (x <= y1) return kHalfPi * x;  // the box lies outside the cone there: theta_1 = theta_2
    return kHalfPi * y1 + arcsin_antiderivative(y1, x) - arcsin_antiderivative(y1, y1);
  };
  return (upper(hi) - lower(hi)) - (upper(lo) - lower(lo));
}

}  // namespace aeroresp::flutter
