#pragma once
// A horizontal wind component tabulated against altitude (CR-326 §III.D: Jimsphere profiles,
// every 25 m), linearly interpolated. Any spacing is allowed, but a gap wider than a stated
// limit is rejected: a response computed across a hole in the data would look like physics.

#include <cstddef>
#include <limits>
#include <stdexcept>
#include <span>
#include <string>
#include <vector>

namespace aeroresp::wind {

// The default gap limit: 20 Jimsphere intervals, wide enough for coarse rawinsonde tables.
inline constexpr double kDefaultMaxGapM = 500.0;

// A bad profile, naming the array (`field()`: "altitude_m", "wind_mps", "u_mps", "v_mps" or
// "max_gap_m") and the offending element, so callers can point at it (e.g. "/wind/altitude_m/17").
class WindProfileError : public std::invalid_argument {
 public:
  static constexpr std::size_t kNoIndex = std::numeric_limits<std::size_t>::max();

  WindProfileError(const std::string& what, std::string field, std::size_t index = kNoIndex);
  const std::string& field() const { return field_; }
  std::size_t index() const { return index_; }  // kNoIndex when the whole array is at fault
  bool has_index() const { return index_ != kNoIndex; }

 private:
  std::string field_;
  std::size_t index_;
};

class WindProfile {
 public:
  // At least two points, equal sizes, finite values, strictly increasing altitudes, no gap
  // wider than max_gap_m (> 0; +infinity disables the check). Throws WindProfileError.
  WindProfile(std::vector<double> altitude_m, std::vector<double> wind_mps, std::string component = "W-E",
              double max_gap_m = kDefaultMaxGapM);

  // Linear interpolation. Throws std::out_of_range outside [min, max] (a round-off of 1e-9 of
  // the span beyond either end is accepted and clamped) or for a NaN altitude.
  double at(double altitude_m) const;
  // at() of every altitude of a non-decreasing list, into `out` (as many): the same values,
  // found with one pass over the table instead of a search each (an ensemble samples every
  // profile at every step of five bands' grids). Throws as at() does.
  void at_each(std::span<const double> altitudes_m, std::span<double> out) const;
  // at(from_m + i step_m) for i = 0 .. count-1; step_m > 0 unless count <= 1.
  std::vector<double> sample(double from_m, double step_m, std::size_t count) const;

  double min_altitude_m() const { return altitude_m_.front(); }
  double max_altitude_m() const { return altitude_m_.back(); }
  const std::vector<double>& altitudes_m() const { return altitude_m_; }
  const std::vector<double>& winds_mps() const { return wind_mps_; }
  const std::string& component() const { return component_; }
  double max_gap_m() const { return max_gap_m_; }

 private:
  std::vector<double> altitude_m_;
  std::vector<double> wind_mps_;
  std::string component_;
  double max_gap_m_;
};

// The component of the horizontal wind (u toward east, v toward north: the velocity of the air,
// so u > 0 is an eastward-moving wind, a "westerly") along the horizontal direction of azimuth
// heading_deg (from north, positive toward east):  w = u sin(h) + v cos(h).
// heading_deg is the azimuth of the vehicle's +z axis in the analysis plane; w > 0 blows toward
// +z. CR-326's West-East component is heading 90 deg (w = u). The component is named "W-E",
// "S-N", "E-W" or "N-S" for the four cardinal headings and "azimuth-<h>deg" otherwise.
// Errors: WindProfileError with field "u_mps"/"v_mps" for their sizes or non-finite values,
// std::invalid_argument for a non-finite heading, and the WindProfile checks otherwise.
WindProfile from_components(std::vector<double> altitude_m, const std::vector<double>& u_east_mps,
                            const std::vector<double>& v_north_mps, double heading_deg,
                            double max_gap_m = kDefaultMaxGapM);

// The name from_components gives the component at heading_deg.
std::string component_name_for_heading(double heading_deg);

}  // namespace aeroresp::wind
