#pragma once
// A body of revolution as a chain of conic (R' != 0) and cylindrical (R' = 0) segments,
// from the nose (x = 0) aft to the base (x = L). docs/design.md §1.2; CR-326 Table V.

#include <vector>

namespace aeroresp::geometry {

struct ConicSegment {
  double x_start_m = 0.0;
  double x_end_m = 0.0;
  double radius_start_m = 0.0;
  double radius_end_m = 0.0;

  double length_m() const { return x_end_m - x_start_m; }
  // beta = tan of the half angle (CR-326 Table V); negative for a boat tail.
  double slope() const { return (radius_end_m - radius_start_m) / length_m(); }
  bool carries_wind_force() const { return radius_end_m != radius_start_m; }
  double radius_m(double x) const { return radius_start_m + slope() * (x - x_start_m); }
  // Station where the cone's surface would meet the axis (x_s - R_s/beta); only for conic segments.
  double apex_station_m() const { return x_start_m - radius_start_m / slope(); }
};

class BodyOfRevolution {
 public:
  BodyOfRevolution() = default;
  // Stations strictly increasing from 0, radii >= 0, at least two stations.
  // Throws ParameterError at the offending "/stations_m/i" or "/radii_m/i".
  BodyOfRevolution(std::vector<double> stations_m, std::vector<double> radii_m);

  double length_m() const { return stations_m_.back(); }
  double base_diameter_m() const { return 2.0 * radii_m_.back(); }
  double max_diameter_m() const;
  const std::vector<double>& stations_m() const { return stations_m_; }
  const std::vector<double>& radii_m() const { return radii_m_; }

  // R, R', S = pi R^2, S' = 2 pi R R'. Outside [0, L] R is 0. At a segment joint the slope
  // of the segment aft of x is returned.
  double radius_m(double x) const;
  double radius_slope(double x) const;
  double area_m2(double x) const;
  double area_slope_m(double x) const;

  const std::vector<ConicSegment>& segments() const { return segments_; }
  // Only the segments with R' != 0: those carry slender-body wind forces.
  std::vector<ConicSegment> lifting_segments() const;

  // Time after the nose meets a gust front at which station x meets it.
  static double penetration_time_s(double x_m, double velocity_mps) { return x_m / velocity_mps; }

 private:
  std::size_t segment_index(double x) const;
  std::vector<double> stations_m_;
  std::vector<double> radii_m_;
  std::vector<ConicSegment> segments_;
};

}  // namespace aeroresp::geometry
