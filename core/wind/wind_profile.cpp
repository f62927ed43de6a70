#include "core/wind/wind_profile.hpp"

#include <algorithm>
#include <limits>
#include <cmath>
#include <numbers>
#include <sstream>
#include <utility>

namespace aeroresp::wind {
namespace {

std::string format(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

void require_finite(const std::vector<double>& values, const std::string& field) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw WindProfileError(field + "[" + std::to_string(i) + "] is " + format(values[i]) + ", not a finite number",
                             field, i);
    }
  }
}

}  // namespace

WindProfileError::WindProfileError(const std::string& what, std::string field, std::size_t index)
    : std::invalid_argument(what), field_(std::move(field)), index_(index) {}

WindProfile::WindProfile(std::vector<double> altitude_m, std::vector<double> wind_mps, std::string component,
                         double max_gap_m)
    : altitude_m_(std::move(altitude_m)),
      wind_mps_(std::move(wind_mps)),
      component_(std::move(component)),
      max_gap_m_(max_gap_m) {
  if (!(max_gap_m_ > 0.0)) {
    throw WindProfileError("max_gap_m must be > 0 (got " + format(max_gap_m_) + ")", "max_gap_m");
  }
  if (altitude_m_.empty()) throw WindProfileError("the wind profile is empty", "altitude_m");
  if (altitude_m_.size() < 2) {
    throw WindProfileError("a wind profile needs at least two points (got one)", "altitude_m");
  }
  if (wind_mps_.size() != altitude_m_.size()) {
    throw WindProfileError("wind_mps has " + std::to_string(wind_mps_.size()) + " values but altitude_m has " +
                               std::to_string(altitude_m_.size()),
                           "wind_mps");
  }
  require_finite(altitude_m_, "altitude_m");
  require_finite(wind_mps_, "wind_mps");
  for (std::size_t i = 1; i < altitude_m_.size(); ++i) {
    const double gap = altitude_m_[i] - altitude_m_[i - 1];
    if (!(gap > 0.0)) {
      throw WindProfileError("altitudes must increase strictly: altitude_m[" + std::to_string(i) + "] = " +
                                 format(altitude_m_[i]) + " m follows " + format(altitude_m_[i - 1]) + " m",
                             "altitude_m", i);
    }
    if (gap > max_gap_m_) {
      throw WindProfileError("gap of " + format(gap) + " m between " + format(altitude_m_[i - 1]) + " m and " +
                                 format(altitude_m_[i]) + " m (altitude_m[" + std::to_string(i) +
                                 "]) exceeds the limit of " + format(max_gap_m_) + " m (max_gap_m)",
                             "altitude_m", i);
    }
  }
}

double WindProfile::at(double altitude_m) const {
  const double lo = altitude_m_.front();
  const double hi = altitude_m_.back();
  const double slack = 1e-9 * (hi - lo);  // sample() grids built by accumulation may overshoot by round-off
  if (std::isnan(altitude_m) || altitude_m < lo - slack || altitude_m > hi + slack) {
    throw std::out_of_range("altitude " + format(altitude_m) + " m is outside the " + component_ +
                            " wind profile (" + format(lo) + " to " + format(hi) + " m)");
  }
  const double h = std::clamp(altitude_m, lo, hi);
  // First knot strictly above h; the last interval serves h == hi.
  const auto upper = std::upper_bound(altitude_m_.begin(), altitude_m_.end(), h);
  const std::size_t i = std::min<std::size_t>(std::max<std::ptrdiff_t>(upper - altitude_m_.begin(), 1),
                                               altitude_m_.size() - 1);
  const double t = (h - altitude_m_[i - 1]) / (altitude_m_[i] - altitude_m_[i - 1]);
  return wind_mps_[i - 1] + t * (wind_mps_[i] - wind_mps_[i - 1]);
}

void WindProfile::at_each(std::span<const double> altitudes_m, std::span<double> out) const {
  if (out.size() != altitudes_m.size()) throw std::invalid_argument("at_each: as many outputs as altitudes");
  if (altitudes_m.empty()) return;
  const double lo = altitude_m_.front();
  const double hi = altitude_m_.back();
  const double slack = 1e-9 * (hi - lo);
  for (const double a : {altitudes_m.front(), altitudes_m.back()}) {
    if (std::isnan(a) || a < lo - slack || a > hi + slack) (void)at(a);  // throws its message
  }
  const std::size_t last = altitude_m_.size() - 1;
  std::size_t i = 1;  // the interval's upper knot, as at(): the first knot strictly above h
  double previous = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < altitudes_m.size(); ++k) {
    if (!(altitudes_m[k] >= previous)) throw std::invalid_argument("at_each: altitudes must not decrease");
    previous = altitudes_m[k];
    const double h = std::clamp(altitudes_m[k], lo, hi);
    while (i < last && altitude_m_[i] <= h) ++i;
    const double t = (h - altitude_m_[i - 1]) / (altitude_m_[i] - altitude_m_[i - 1]);
    out[k] = wind_mps_[i - 1] + t * (wind_mps_[i] - wind_mps_[i - 1]);
  }
}

std::vector<double> WindProfile::sample(double from_m, double step_m, std::size_t count) const {
  if (count > 1 && !(step_m > 0.0 && std::isfinite(step_m))) {
    throw std::invalid_argument("sample: step_m must be a finite number > 0 (got " + format(step_m) + ")");
  }
  std::vector<double> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) out.push_back(at(from_m + static_cast<double>(i) * step_m));
  return out;
}

std::string component_name_for_heading(double heading_deg) {
  double h = std::fmod(heading_deg, 360.0);
  if (h < 0.0) h += 360.0;
  if (h == 0.0) return "S-N";
  if (h == 90.0) return "W-E";
  if (h == 180.0) return "N-S";
  if (h == 270.0) return "E-W";
  return "azimuth-" + format(h) + "deg";
}

WindProfile from_components(std::vector<double> altitude_m, const std::vector<double>& u_east_mps,
                            const std::vector<double>& v_north_mps, double heading_deg, double max_gap_m) {
  if (!std::isfinite(heading_deg)) {
    throw std::invalid_argument("heading_deg must be a finite number (got " + format(heading_deg) + ")");
  }
  for (const auto& [values, field] : {std::pair{&u_east_mps, "u_mps"}, std::pair{&v_north_mps, "v_mps"}}) {
    if (values->size() != altitude_m.size()) {
      throw WindProfileError(std::string(field) + " has " + std::to_string(values->size()) +
                                 " values but altitude_m has " + std::to_string(altitude_m.size()),
                             field);
    }
    require_finite(*values, field);
  }
  const double h = heading_deg * std::numbers::pi / 180.0;
  // Exact zeros at the cardinal headings, so a pure east wind at heading 0 is exactly 0.
  const auto exact = [](double x) { return std::abs(x) < 1e-15 ? 0.0 : x; };
  const double east_weight = exact(std::sin(h));
  const double north_weight = exact(std::cos(h));
  std::vector<double> along(altitude_m.size());
  for (std::size_t i = 0; i < along.size(); ++i) {
    along[i] = u_east_mps[i] * east_weight + v_north_mps[i] * north_weight;
  }
  return WindProfile(std::move(altitude_m), std::move(along), component_name_for_heading(heading_deg), max_gap_m);
}

}  // namespace aeroresp::wind
