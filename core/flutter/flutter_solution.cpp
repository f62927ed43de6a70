#include "core/flutter/flutter_solution.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/number_text.hpp"
#include "core/parameter_error.hpp"

namespace aeroresp::flutter {
namespace {


}  // namespace

void FlightCondition::validate() const {
  require_parameter(density_kg_m3 > 0.0 && density_kg_m3 <= 1e4, "/density_kgpm3",
                    "the air density must be > 0 and at most 1e4 kg/m^3");
  require_parameter(mach >= 0.0 && mach <= 50.0, "/mach", "the Mach number must lie in [0, 50]");
}

void SpeedRange::validate(double reference_speed_mps) const {
  require_parameter(from > 0.0 && std::isfinite(from), "/speed/from", "speed.from must be positive");
  if (!(to > from) || !std::isfinite(to)) {
    throw ParameterError("/speed/to", to == from ? "empty speed range: speed.to must exceed speed.from"
                                                 : "speed.from (" + number_text(from) + ") exceeds speed.to (" + number_text(to) + ")");
  }
  require_parameter(count >= 2, "/speed/count", "a speed range needs at least 2 speeds");
  require_parameter(count <= 20000, "/speed/count", "a speed range has at most 20000 speeds");
  if (!(to <= 1000.0 * reference_speed_mps)) {
    throw ParameterError("/speed/to", "speed.to (" + number_text(to) + ") exceeds 1000 reference speeds b_ref omega_ref (" +
                                          number_text(1000.0 * reference_speed_mps) +
                                          "): the reduced frequency would fall below 1e-3");
  }
}

std::vector<double> SpeedRange::speeds() const {
  std::vector<double> out(static_cast<std::size_t>(count));
  for (long long i = 0; i < count; ++i) {
    out[static_cast<std::size_t>(i)] = from + (to - from) * static_cast<double>(i) / static_cast<double>(count - 1);
  }
  return out;
}

void FlutterModel::validate() const {
  const auto n = mass.rows();
  if (n < 1 || mass.cols() != n) throw std::invalid_argument("flutter model: mass matrix must be square and non-empty");
  if (stiffness.rows() != n || stiffness.cols() != n)
    throw std::invalid_argument("flutter model: stiffness matrix must match the mass matrix");
  if (!mass.allFinite() || !stiffness.allFinite()) throw std::invalid_argument("flutter model: matrices must be finite");
  if (!(mass - mass.transpose()).isZero(1e-12 * mass.norm()))
    throw std::invalid_argument("flutter model: mass matrix must be symmetric");
  if (Eigen::LLT<Eigen::MatrixXd>(mass).info() != Eigen::Success)
    throw std::invalid_argument("flutter model: mass matrix must be positive definite");
  if (structural_damping_g.size() != 0 && structural_damping_g.size() != n)
    throw std::invalid_argument("flutter model: structural damping must have one g per coordinate");
  if (!structural_damping_g.allFinite()) throw std::invalid_argument("flutter model: structural damping must be finite");
  if (!(reference_semichord_m > 0.0) || !std::isfinite(reference_semichord_m))
    throw std::invalid_argument("flutter model: reference semichord must be > 0");
  if (!(reference_frequency_rad_s > 0.0) || !std::isfinite(reference_frequency_rad_s))
    throw std::invalid_argument("flutter model: reference frequency must be > 0");
  if (!aerodynamic_matrix) throw std::invalid_argument("flutter model: aerodynamic matrix is not set");
}

const FlutterCrossing* FlutterSolution::first_flutter() const {
  const FlutterCrossing* first = nullptr;
  for (const auto& c : crossings)
    if (c.becomes_unstable && (!first || c.speed_mps < first->speed_mps)) first = &c;
  return first;
}

namespace {

// Whether the zero of g at speed_mps between converged points a and b (indices into `points`)
// is an onset: the branch's unstable side (its run of points with g >= 0 next to the zero)
// lies at higher speeds. The side is judged by the run's point farthest in speed from the zero,
// not by the adjacent point only: a V-g branch (points in k order) can fold in speed right at
// the zero (omega falling faster than k during a coalescence), and then the adjacent point of
// the unstable side may sit a hair below the interpolated zero although the run goes on to
// higher speeds; p-k's speeds grow monotonically, so for it this is the adjacent-point rule.
bool is_onset(const std::vector<const FlutterPoint*>& points, std::size_t a, std::size_t b, double speed_mps) {
  const bool forward = points[b]->damping_g >= 0.0;  // the unstable run starts at b and goes on
  double farthest = 0.0;
  for (std::size_t i = forward ? b : a; i < points.size() && points[i]->damping_g >= 0.0; i = forward ? i + 1 : i - 1) {
    const double d = points[i]->speed_mps - speed_mps;
    if (std::abs(d) > std::abs(farthest)) farthest = d;
    if (!forward && i == 0) break;
  }
  if (farthest != 0.0) return farthest > 0.0;
  return (points[b]->damping_g - points[a]->damping_g) * (points[b]->speed_mps - points[a]->speed_mps) > 0.0;
}

}  // namespace

std::vector<FlutterCrossing> find_crossings(const std::vector<FlutterBranch>& branches) {
  std::vector<FlutterCrossing> out;
  for (const auto& branch : branches) {
    std::vector<const FlutterPoint*> points;  // the converged points
    for (const FlutterPoint& point : branch.points)
      if (point.converged) points.push_back(&point);
    for (std::size_t i = 1; i < points.size(); ++i) {
      const FlutterPoint& a = *points[i - 1];
      const FlutterPoint& b = *points[i];
      // A zero exactly at a point belongs to the interval on its right only, so it is
      // counted once; g identically zero (no air) has no crossings.
      const bool up = a.damping_g < 0.0 && b.damping_g >= 0.0;
      const bool down = a.damping_g >= 0.0 && b.damping_g < 0.0;
      if (!up && !down) continue;
      const double t = a.damping_g / (a.damping_g - b.damping_g);
      auto lerp = [t](double x, double y) { return x + t * (y - x); };
      FlutterCrossing c;
      c.mode = branch.mode;
      c.speed_mps = lerp(a.speed_mps, b.speed_mps);
      c.frequency_rad_s = lerp(a.frequency_rad_s, b.frequency_rad_s);
      c.reduced_frequency = lerp(a.reduced_frequency, b.reduced_frequency);
      c.speed_ratio = lerp(a.speed_ratio, b.speed_ratio);
      c.frequency_ratio = lerp(a.frequency_ratio, b.frequency_ratio);
      // Onset means g rises with speed; a V-g branch's speed need not grow along the k list.
      c.becomes_unstable = is_onset(points, i - 1, i, c.speed_mps);
      out.push_back(c);
    }
  }
  std::sort(out.begin(), out.end(),
            [](const FlutterCrossing& x, const FlutterCrossing& y) { return x.speed_mps < y.speed_mps; });
  return out;
}

double modal_assurance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  const double na = a.squaredNorm(), nb = b.squaredNorm();
  if (na == 0.0 || nb == 0.0) return 0.0;
  return std::norm(a.dot(b)) / (na * nb);
}

std::vector<int> match_modes(const std::vector<Eigen::VectorXcd>& previous, const std::vector<Eigen::VectorXcd>& current) {
  const std::size_t n = previous.size();
  if (current.size() != n) throw std::invalid_argument("match_modes: the two sets must have the same size");
  Eigen::MatrixXd mac(n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) mac(i, j) = modal_assurance(previous[i], current[j]);
  std::vector<int> order(n, -1);
  std::vector<bool> taken(n, false);
  for (std::size_t round = 0; round < n; ++round) {
    double best = -1.0;
    std::size_t bi = 0, bj = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (order[i] >= 0) continue;
      for (std::size_t j = 0; j < n; ++j)
        if (!taken[j] && mac(i, j) > best) best = mac(i, j), bi = i, bj = j;
    }
    order[bi] = static_cast<int>(bj);
    taken[bj] = true;
  }
  return order;
}

}  // namespace aeroresp::flutter
