#pragma once
// Bending mode shapes Y_m(x): tabulated, interpolated by a cubic spline (Y, Y', Y''), normalized
// to 1 at the gimbal; and the per-region quadratic fit of CR-326 eqs. (II-27)-(II-30).

#include <vector>

#include "core/geometry/body_of_revolution.hpp"
#include "core/numerics/cubic_spline.hpp"

namespace aeroresp::geometry {

class ModeShape {
 public:
  ModeShape() = default;
  // Tabulated deflections at increasing stations; scaled so that Y(normalize_at_m) = 1.
  // Throws std::invalid_argument if the table is unusable or Y(normalize_at_m) = 0.
  ModeShape(std::vector<double> stations_m, std::vector<double> deflections, double normalize_at_m);

  double value(double x) const { return spline_.value(x); }
  double slope(double x) const { return spline_.derivative(x); }
  double curvature(double x) const { return spline_.second_derivative(x); }
  numerics::CubicSpline::Jet jet(double x) const { return spline_.jet(x); }  // Y, Y', Y''
  const std::vector<double>& stations_m() const { return spline_.knots(); }
  const std::vector<double>& deflections() const { return spline_.values(); }
  bool empty() const { return spline_.knots().empty(); }

 private:
  numerics::CubicSpline spline_;
};

// Y ~ a + b x + c x^2 over one conic segment (x from the nose, m).
struct QuadraticModeFit {
  double a = 0.0, b = 0.0, c = 0.0;
  double x_start_m = 0.0, x_end_m = 0.0;
  double max_abs_error = 0.0;  // max |fit - spline| over the segment (shape is 1 at the gimbal)

  double value(double x) const { return a + (b + c * x) * x; }
};

// Least-squares quadratic of the interpolated shape over each segment (CR-326 found these
// within 1 % of the mode deflections on the C-5).
QuadraticModeFit fit_quadratic(const ModeShape& shape, const ConicSegment& segment);

}  // namespace aeroresp::geometry
