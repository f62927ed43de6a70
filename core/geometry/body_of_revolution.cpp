#include "core/geometry/body_of_revolution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/parameter_error.hpp"

namespace aeroresp::geometry {

BodyOfRevolution::BodyOfRevolution(std::vector<double> stations_m, std::vector<double> radii_m)
    : stations_m_(std::move(stations_m)), radii_m_(std::move(radii_m)) {
  // Paths relative to the body's parameters (a vehicle's "body": stations_m, radii_m).
  if (stations_m_.size() < 2) throw ParameterError("/stations_m", "body needs at least two stations");
  if (radii_m_.size() != stations_m_.size()) {
    throw ParameterError("/radii_m", "body needs one radius per station (" + std::to_string(stations_m_.size()) +
                                         " stations, " + std::to_string(radii_m_.size()) + " radii)");
  }
  if (stations_m_.front() != 0.0) throw ParameterError("/stations_m/0", "body stations must start at the nose, x = 0");
  for (std::size_t i = 0; i < stations_m_.size(); ++i) {
    const std::string index = std::to_string(i);
    if (!std::isfinite(stations_m_[i])) throw ParameterError("/stations_m/" + index, "body station " + index + " is not finite");
    if (!std::isfinite(radii_m_[i])) throw ParameterError("/radii_m/" + index, "body radius " + index + " is not finite");
    if (radii_m_[i] < 0.0) throw ParameterError("/radii_m/" + index, "body radius " + index + " is negative");
    if (i > 0 && !(stations_m_[i] > stations_m_[i - 1])) {
      throw ParameterError("/stations_m/" + index, "body stations must increase strictly (index " + index + ")");
    }
  }
  if (max_diameter_m() <= 0.0) throw ParameterError("/radii_m", "body has zero radius everywhere");
  for (std::size_t i = 0; i + 1 < stations_m_.size(); ++i) {
    segments_.push_back({stations_m_[i], stations_m_[i + 1], radii_m_[i], radii_m_[i + 1]});
  }
}

double BodyOfRevolution::max_diameter_m() const {
  return 2.0 * *std::max_element(radii_m_.begin(), radii_m_.end());
}

std::size_t BodyOfRevolution::segment_index(double x) const {
  const auto it = std::upper_bound(stations_m_.begin(), stations_m_.end(), x);
  const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - stations_m_.begin() - 1, 0));
  return std::min(i, segments_.size() - 1);
}

double BodyOfRevolution::radius_m(double x) const {
  if (x < 0.0 || x > length_m()) return 0.0;
  return segments_[segment_index(x)].radius_m(x);
}

double BodyOfRevolution::radius_slope(double x) const {
  if (x < 0.0 || x >= length_m()) return 0.0;
  return segments_[segment_index(x)].slope();
}

double BodyOfRevolution::area_m2(double x) const {
  const double r = radius_m(x);
  return std::numbers::pi * r * r;
}

double BodyOfRevolution::area_slope_m(double x) const {
  return 2.0 * std::numbers::pi * radius_m(x) * radius_slope(x);
}

std::vector<ConicSegment> BodyOfRevolution::lifting_segments() const {
  std::vector<ConicSegment> out;
  std::copy_if(segments_.begin(), segments_.end(), std::back_inserter(out),
               [](const ConicSegment& s) { return s.carries_wind_force(); });
  return out;
}

}  // namespace aeroresp::geometry
