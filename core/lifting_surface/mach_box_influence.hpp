#pragma once
// Velocity-potential influence coefficients of the supersonic Mach box method (Pines,
// Dugundji & Neuringer, J. Aero. Sci. 22, 1955; Zartarian & Hsu, WADC TR 56-97, 1956;
// docs/physics/lifting-surface.md). The boxes are rectangles dx by dy with dx = beta dy, so
// their diagonals are Mach lines, and in the scaled coordinates X = (x_r - x_s)/dx,
// Y = (y_r - y_s)/dy the oscillating supersonic source kernel is
//   phi(x_r, y_r) = -(dx / (pi beta)) Sum_s W_s I(m, n),
//   I(m, n) = Int_{box} e^{-i w X} cos(w R / M) / R dX dY,  R = sqrt(X^2 - Y^2), X > |Y|,
// with W_s the upwash (over U) of source box s, m = row offset >= 0, n = column offset and
// w = (omega/U) (M^2/beta^2) dx the scaled frequency; the box of source s spans
// X in [m - 1/2, m + 1/2], Y in [n - 1/2, n + 1/2]. Integrated over the whole span the kernel
// gives (pi/beta) J0 (Garrick & Rubinow's two-dimensional kernel, NACA Rep. 846).
// I(m, -n) = I(m, n), and I(m, n) = 0 for |n| > m (the box lies outside the Mach cone).

#include <Eigen/Core>

namespace aeroresp::flutter {

// I(m, n) for 0 <= m < rows, 0 <= n <= max_offset (zero where n > m): with Y = X sin(theta)
// the inner integral is Int cos(w X cos(theta)/M) d theta over the part of the box inside
// the cone, and the outer integral in X is done by Gauss-Legendre in u with X = a + L u^2 on
// each piece between the points X = |Y| where the cone cuts a box edge (which removes the
// square-root behaviour there). Throws std::invalid_argument for rows < 1, max_offset < 0,
// w < 0 or mach <= 1.
Eigen::MatrixXcd mach_box_influence(int rows, int max_offset, double scaled_frequency, double mach);

// The steady I(m, n) in closed form: Int [arcsin(min(Y2, X)/X) - arcsin(max(Y1, -X)/X)] dX
// with Int arcsin(a/X) dX = X arcsin(a/X) + a ln(X + sqrt(X^2 - a^2)). For tests of the
// quadrature.
double steady_mach_box_influence(int m, int n);

}  // namespace aeroresp::flutter
