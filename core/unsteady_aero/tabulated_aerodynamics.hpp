#pragma once
// A(k, Mach) tabulated once per Mach number and interpolated, for sweeps (p-k iterates k
// many times per speed; the exact supersonic kernel costs a quadrature per call). The
// interpolated quantity is k^2 A, which is smooth and bounded as k -> 0 (A itself grows
// like 1/k^2), by 4-point Lagrange interpolation in u = ln k + k / kappa on a uniform grid of
// u: logarithmic spacing at small k (where Theodorsen's C(k) has its k ln k behaviour) and
// uniform spacing max_k_step at large k (where the supersonic kernel oscillates like
// e^{-i 2 wbar}, wbar = k M^2/(M^2 - 1)). Outside the grid, or at a Mach number not tabulated,
// the exact function is called.

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace aeroresp::flutter {

class TabulatedAerodynamics {
 public:
  using Function = std::function<Eigen::MatrixXcd(double reduced_frequency, double mach)>;

  // Throws std::invalid_argument unless 0 < k_min < k_max, points_per_decade >= 4 and
  // max_k_step > 0.
  TabulatedAerodynamics(Function exact, const std::vector<double>& machs, double k_min, double k_max,
                        int points_per_decade = 24, double max_k_step = 0.05);

  Eigen::MatrixXcd operator()(double reduced_frequency, double mach) const;

  // As a FlutterModel::aerodynamic_matrix (shares the table).
  Function as_function() const;

 private:
  struct Table {
    double mach;
    std::vector<Eigen::MatrixXcd> k2a;  // k^2 A at the grid points
  };
  Function exact_;
  double grid_coordinate(double k) const;  // u(k)
  double kappa_ = 1.0, u_min_ = 0.0, step_ = 0.0;
  int points_ = 0;
  std::vector<Table> tables_;
};

}  // namespace aeroresp::flutter
