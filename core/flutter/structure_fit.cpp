#include "core/flutter/structure_fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/parameter_error.hpp"

namespace aeroresp::flutter {
namespace {

constexpr double kLockedResidualTolerance = 0.01;  // "a fitted cantilever frequency far from the locked test"
constexpr double kShareTolerance = 1e-6;
constexpr double kReachedTolerance = 0.01;  // a fitted mode within 1 % of its test (log residual)
constexpr double kTieNorm = 1e-10;          // residual norms closer than this are the same fit

std::string declared_path(TestConfiguration c, int index) {
  return std::string("/measured_modes/") + (c == TestConfiguration::Locked ? "locked/" : "pitched/") +
         std::to_string(index);
}

// The coordinate (in configuration c's numbering) that identity names, or -1.
int coordinate_of_identity(const std::vector<AssumedMode>& coordinates, ModeIdentity identity) {
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    const auto id = mode_identity_of(coordinates[i]);
    if (id && *id == identity) return static_cast<int>(i);
  }
  return -1;
}

// Order-preserving matching of declared to computed modes: the declared modes sorted by
// frequency take increasing computed indices, choosing among all such assignments the one whose
// matched modes hold the most energy in the coordinates their identities name (ties: the
// nearest frequencies). Matching by order alone compares different modes when a model has a
// mode the test did not excite (the SWS-3 wings' second bending lies below torsion).
std::vector<int> match_declared_modes(const std::vector<StillAirMode>& computed,
                                      const std::vector<AssumedMode>& coordinates,
                                      const std::vector<MeasuredMode>& declared, TestConfiguration c) {
  const int nd = static_cast<int>(declared.size()), nc = static_cast<int>(computed.size());
  std::vector<int> coordinate(nd), order;
  for (int d = 0; d < nd; ++d) {
    coordinate[d] = coordinate_of_identity(coordinates, declared[d].identity);
    if (coordinate[d] >= 0) order.push_back(d);
  }
  const int nm = static_cast<int>(order.size());
  if (nm > nc) throw ParameterError(declared_path(c, order[nc]), "more measured modes than the model has modes");
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return declared[a].frequency_hz < declared[b].frequency_hz; });
  std::vector<int> best(nd, -1), current(nd, -1);
  double best_score = -std::numeric_limits<double>::infinity();
  std::function<void(int, int, double)> search = [&](int k, int from, double score) {
    if (k == nm) {
      if (score > best_score) {
        best_score = score;
        best = current;
      }
      return;
    }
    for (int m = from; m <= nc - (nm - k); ++m) {
      const int d = order[k];
      const double energy = computed[m].energy_fractions(coordinate[d]);
      const double distance = std::abs(std::log(std::max(computed[m].frequency_hz, 1e-300) / declared[d].frequency_hz));
      current[d] = m;
      search(k + 1, m + 1, score + energy - 1e-3 * distance);
    }
  };
  search(0, 0, 0.0);
  return best;
}

std::vector<FittedMode> evaluate(const TunableStructure& s, const std::vector<MeasuredMode>& locked,
                                 const std::vector<MeasuredMode>& pitched) {
  std::vector<FittedMode> out;
  for (const TestConfiguration c : {TestConfiguration::Locked, TestConfiguration::Pitched}) {
    const std::vector<MeasuredMode>& declared = c == TestConfiguration::Locked ? locked : pitched;
    if (declared.empty()) continue;
    // A model without the pitch mode is the locked configuration: the pitched tests describe
    // the other one and are neither compared nor fitted.
    if (c == TestConfiguration::Pitched && s.pitch_index < 0) continue;
    const std::vector<AssumedMode> coordinates = s.coordinates_of(c);
    const std::vector<StillAirMode> computed = still_air_modes(s.mass(c), s.stiffness_matrix(c));
    const std::vector<int> match = match_declared_modes(computed, coordinates, declared, c);
    const std::vector<std::string> identities = mode_identities(computed, coordinates);
    for (std::size_t d = 0; d < declared.size(); ++d) {
      FittedMode f;
      f.configuration = c;
      f.declared_index = static_cast<int>(d);
      f.measured = declared[d];
      f.computed_mode = match[d];
      if (match[d] >= 0) {
        const StillAirMode& m = computed[static_cast<std::size_t>(match[d])];
        f.computed_hz = m.frequency_hz;
        f.residual = m.frequency_hz / declared[d].frequency_hz - 1.0;
        f.energy_fractions = m.energy_fractions;
        f.computed_identity = identities[static_cast<std::size_t>(match[d])];
      }
      out.push_back(std::move(f));
    }
  }
  return out;
}

// Parameter u (dimensionless, O(1)) <-> structure.
struct ParameterMap {
  const TunableStructure& start;
  const std::vector<FitParameter>& parameters;
  int first_bending = -1;

  double scale(const FitParameter& p) const {
    switch (p.kind) {
      case FitParameterKind::Stiffness: return start.stiffness(p.coordinate);
      case FitParameterKind::PitchInertiaShare: return 1.0;
      case FitParameterKind::RootBendingFlexibility:
        return 1.0 / (start.stiffness(first_bending) * start.elastic_axis_length_m * start.elastic_axis_length_m);
    }
    return 1.0;
  }
  Eigen::VectorXd initial() const {
    Eigen::VectorXd u(static_cast<Eigen::Index>(parameters.size()));
    for (std::size_t i = 0; i < parameters.size(); ++i) {
      const FitParameter& p = parameters[i];
      const double v = p.kind == FitParameterKind::Stiffness           ? start.stiffness(p.coordinate)
                       : p.kind == FitParameterKind::PitchInertiaShare ? start.pitch_inertia_share
                                                                       : start.root_bending_flexibility_rad_per_nm;
      u(static_cast<Eigen::Index>(i)) = v / scale(p);
    }
    return u;
  }
  TunableStructure apply(const Eigen::VectorXd& u) const {
    TunableStructure s = start;
    for (std::size_t i = 0; i < parameters.size(); ++i) {
      const FitParameter& p = parameters[i];
      const double v = u(static_cast<Eigen::Index>(i)) * scale(p);
      switch (p.kind) {
        case FitParameterKind::Stiffness: s.stiffness(p.coordinate) = v; break;
        case FitParameterKind::PitchInertiaShare: s.pitch_inertia_share = v; break;
        case FitParameterKind::RootBendingFlexibility: s.root_bending_flexibility_rad_per_nm = v; break;
      }
    }
    return s;
  }
};

// Residuals ln(f_computed / f_measured); a non-physical intermediate (K <= 0 makes a zero
// frequency) gives a large finite residual so the step is rejected.
Eigen::VectorXd log_residuals(const TunableStructure& s, const std::vector<MeasuredMode>& locked,
                              const std::vector<MeasuredMode>& pitched) {
  const std::vector<FittedMode> modes = evaluate(s, locked, pitched);
  std::vector<double> r;
  for (const FittedMode& m : modes) {
    if (m.computed_mode >= 0 && m.measured.fitted) r.push_back(std::log(std::max(m.computed_hz, 1e-6) / m.measured.frequency_hz));
  }
  return Eigen::Map<const Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size())).eval();
}

// The declared mode whose residual parameter column j moves most (the mode that asks for it).
int most_sensitive_mode(const Eigen::MatrixXd& jacobian, int j, int from, int to) {
  int best = from;
  for (int m = from; m < to; ++m) {
    if (std::abs(jacobian(m, j)) > std::abs(jacobian(best, j))) best = m;
  }
  return best;
}

}  // namespace

const char* mode_identity_name(ModeIdentity identity) {
  switch (identity) {
    case ModeIdentity::FirstBending: return "first_bending";
    case ModeIdentity::SecondBending: return "second_bending";
    case ModeIdentity::Torsion: return "torsion";
    case ModeIdentity::Pitch: return "pitch";
  }
  return "?";
}

std::optional<ModeIdentity> mode_identity_from_name(const std::string& name) {
  for (const ModeIdentity id : {ModeIdentity::FirstBending, ModeIdentity::SecondBending, ModeIdentity::Torsion,
                                ModeIdentity::Pitch}) {
    if (name == mode_identity_name(id)) return id;
  }
  return std::nullopt;
}

std::optional<ModeIdentity> mode_identity_of(const AssumedMode& c) {
  if (c.kind == ModeKind::Bending && c.index == 1) return ModeIdentity::FirstBending;
  if (c.kind == ModeKind::Bending && c.index == 2) return ModeIdentity::SecondBending;
  if (c.kind == ModeKind::Torsion && c.index == 1) return ModeIdentity::Torsion;
  if (c.kind == ModeKind::RigidPitch) return ModeIdentity::Pitch;
  return std::nullopt;
}

std::vector<StillAirMode> still_air_modes(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& stiffness) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(stiffness, mass);
  if (solver.info() != Eigen::Success) throw std::invalid_argument("mass matrix is not positive definite");
  std::vector<StillAirMode> modes;
  for (Eigen::Index j = 0; j < solver.eigenvalues().size(); ++j) {
    StillAirMode m;
    m.frequency_hz = std::sqrt(std::max(solver.eigenvalues()(j), 0.0)) / (2.0 * std::numbers::pi);
    m.shape = solver.eigenvectors().col(j);
    const Eigen::VectorXd kx = stiffness * m.shape;
    const double energy = m.shape.dot(kx);
    m.energy_fractions = energy > 0.0 ? (m.shape.cwiseProduct(kx) / energy).eval()
                                      : m.shape.cwiseProduct(mass * m.shape).eval();  // rigid: kinetic
    Eigen::Index dominant = 0;
    m.energy_fractions.maxCoeff(&dominant);
    m.dominant_coordinate = static_cast<int>(dominant);
    modes.push_back(std::move(m));
  }
  return modes;
}

std::vector<std::string> mode_identities(const std::vector<StillAirMode>& modes,
                                         const std::vector<AssumedMode>& coordinates) {
  std::vector<std::string> names;
  for (const StillAirMode& m : modes) {
    const AssumedMode& c = coordinates.at(static_cast<std::size_t>(m.dominant_coordinate));
    const auto id = mode_identity_of(c);
    names.push_back(id ? mode_identity_name(*id) : c.name());
  }
  return names;
}

Eigen::MatrixXd TunableStructure::mass(TestConfiguration c) const {
  if (pitch_index < 0) return surface_mass;
  if (c == TestConfiguration::Pitched) {
    Eigen::MatrixXd m = surface_mass;
    m(pitch_index, pitch_index) += pitch_inertia_share * fitting_inertia_kgm2;
    return m;
  }
  // Locked: the same coordinates without the pitch (the pitch coordinate is last).
  const Eigen::Index n = surface_mass.rows() - 1;
  return surface_mass.topLeftCorner(n, n);
}

Eigen::MatrixXd TunableStructure::stiffness_matrix(TestConfiguration c) const {
  if (full_stiffness.size() > 0) {
    if (pitch_index < 0 || c == TestConfiguration::Pitched) return full_stiffness;
    const Eigen::Index n = full_stiffness.rows() - 1;
    return full_stiffness.topLeftCorner(n, n);
  }
  Eigen::VectorXd k = stiffness;
  if (pitch_index < 0 || c == TestConfiguration::Locked) {
    if (pitch_index >= 0) k.conservativeResize(k.size() - 1);
    return k.asDiagonal();
  }
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    if (coordinates[i].kind == ModeKind::Bending && coordinates[i].index == 1 && k(static_cast<Eigen::Index>(i)) > 0.0) {
      const double l2 = elastic_axis_length_m * elastic_axis_length_m;
      k(static_cast<Eigen::Index>(i)) = 1.0 / (1.0 / k(static_cast<Eigen::Index>(i)) + l2 * root_bending_flexibility_rad_per_nm);
    }
  }
  return k.asDiagonal();
}

std::vector<AssumedMode> TunableStructure::coordinates_of(TestConfiguration c) const {
  std::vector<AssumedMode> out = coordinates;
  if (pitch_index >= 0 && c == TestConfiguration::Locked) out.erase(out.begin() + pitch_index);
  return out;
}

std::string FitParameter::name(const TunableStructure& s) const {
  switch (kind) {
    case FitParameterKind::Stiffness: return s.coordinates.at(static_cast<std::size_t>(coordinate)).name() + "_stiffness";
    case FitParameterKind::PitchInertiaShare: return "pitch_inertia_share";
    case FitParameterKind::RootBendingFlexibility: return "root_bending_flexibility";
  }
  return "?";
}

std::vector<FitParameter> default_fit_parameters(const TunableStructure& s, const std::vector<MeasuredMode>& locked,
                                                 const std::vector<MeasuredMode>& pitched) {
  std::vector<FitParameter> out;
  const auto free_stiffness = [&](const MeasuredMode& m) {
    const int c = coordinate_of_identity(s.coordinates, m.identity);
    if (!m.fitted || c < 0 || c == s.pitch_index) return false;
    const bool present = std::any_of(out.begin(), out.end(), [&](const FitParameter& p) { return p.coordinate == c; });
    if (present) return false;
    out.push_back({FitParameterKind::Stiffness, c});
    return true;
  };
  for (const MeasuredMode& m : locked) free_stiffness(m);
  // A pitched mode of a coordinate the locked test did not give (the SWS-3 wings' second
  // bending) fixes that coordinate's stiffness; the remaining pitched modes fix the share and
  // then the root flexibility.
  int remaining = 0;
  if (s.pitch_index >= 0) {
    for (const MeasuredMode& m : pitched) {
      if (!m.fitted || coordinate_of_identity(s.coordinates, m.identity) < 0) continue;
      if (!free_stiffness(m)) ++remaining;
    }
  }
  if (remaining >= 1) out.push_back({FitParameterKind::PitchInertiaShare, -1});
  if (remaining >= 2) out.push_back({FitParameterKind::RootBendingFlexibility, -1});
  return out;
}

std::vector<FittedMode> compare_modes(const TunableStructure& s, const std::vector<MeasuredMode>& locked,
                                      const std::vector<MeasuredMode>& pitched) {
  return evaluate(s, locked, pitched);
}

namespace {

// The fit of one structure's parameters to the declared modes: a Levenberg-Marquardt solve of
// the log residuals from several starts, judged against the parameters' physical bounds.
class StructureFitProblem {
 public:
  StructureFitProblem(const TunableStructure& start, const std::vector<FitParameter>& parameters,
                      const std::vector<MeasuredMode>& locked, const std::vector<MeasuredMode>& pitched)
      : start_(start), parameters_(parameters), locked_(locked), pitched_(pitched), map_{start, parameters},
        parameter_count_(static_cast<Eigen::Index>(parameters.size())) {
    for (std::size_t i = 0; i < start.coordinates.size(); ++i) {
      if (start.coordinates[i].kind == ModeKind::Bending && start.coordinates[i].index == 1) map_.first_bending = static_cast<int>(i);
    }
  }

  const ParameterMap& map() const { return map_; }

  // What each parameter needs of the starting structure, at the field that gives it.
  void check_parameters() const {
    for (const FitParameter& p : parameters_) {
      if (start_.full_stiffness.size() > 0) {
        throw ParameterError("/fit", "a non-diagonal stiffness (generalized_stiffness, or Rayleigh-Ritz with several modes of a kind) is not fitted: give \"fit\": false");
      }
      if (p.kind == FitParameterKind::Stiffness && !(start_.stiffness(p.coordinate) > 0.0)) {
        throw ParameterError("/measured_modes", "a fitted stiffness needs a positive starting value (frequencies_hz or ei_nm2/gj_nm2)");
      }
      if (p.kind != FitParameterKind::Stiffness && start_.pitch_index < 0) {
        throw ParameterError("/measured_modes/pitched", "the pitch parameters need a model with the pitch mode (modes.pitch)");
      }
      if (p.kind == FitParameterKind::RootBendingFlexibility && map_.first_bending < 0) {
        throw ParameterError("/measured_modes/pitched", "the root bending flexibility needs the first bending mode");
      }
    }
  }

  Eigen::VectorXd residuals(const Eigen::VectorXd& u) const { return log_residuals(map_.apply(u), locked_, pitched_); }

  std::vector<FittedMode> modes_at(const Eigen::VectorXd& u) const { return evaluate(map_.apply(u), locked_, pitched_); }

  // Central differences of the residuals.
  Eigen::MatrixXd jacobian_at(const Eigen::VectorXd& x) const {
    const Eigen::VectorXd r0 = residuals(x);
    Eigen::MatrixXd jacobian(r0.size(), parameter_count_);
    for (Eigen::Index j = 0; j < parameter_count_; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(x(j)));
      Eigen::VectorXd plus = x, minus = x;
      plus(j) += h;
      minus(j) -= h;
      jacobian.col(j) = (residuals(plus) - residuals(minus)) / (2.0 * h);
    }
    return jacobian;
  }

  // Levenberg-Marquardt from u (unconstrained; the bounds are judged at the end), the parameters
  // marked held kept where they are.
  Eigen::VectorXd solve_from(Eigen::VectorXd u, int& iterations, const std::vector<bool>& held) const {
    Eigen::VectorXd r = residuals(u);
    double lambda = 1e-3;
    for (iterations = 0; iterations < 200 && parameter_count_ > 0; ++iterations) {
      if (r.lpNorm<Eigen::Infinity>() < 1e-12) break;
      const Eigen::MatrixXd jacobian = jacobian_at(u);
      const Eigen::MatrixXd jtj = jacobian.transpose() * jacobian;
      const Eigen::VectorXd jtr = jacobian.transpose() * r;
      bool improved = false, small_step = false;
      for (int tries = 0; tries < 30 && !improved; ++tries) {
        const Eigen::VectorXd step = damped_step(jtj, jtr, lambda, held);
        const Eigen::VectorXd trial = u + step;
        const Eigen::VectorXd rt = residuals(trial);
        if (rt.allFinite() && rt.squaredNorm() < r.squaredNorm()) {
          small_step = step.norm() < 1e-13 * (1.0 + u.norm());
          u = trial;
          r = rt;
          lambda = std::max(lambda * 0.3, 1e-12);
          improved = true;
        } else {
          lambda *= 10.0;
        }
      }
      if (!improved || small_step) break;
    }
    return u;
  }

  // Which physical bound a solution breaks, as the error to throw (empty: none).
  std::optional<ParameterError> bound_error(const Eigen::VectorXd& u) const {
    const std::vector<FittedMode> modes = modes_at(u);
    const Eigen::MatrixXd jacobian = jacobian_at(u);
    // Rows of the Jacobian are the fitted, modelled modes in order.
    std::vector<int> row_mode;
    for (std::size_t m = 0; m < modes.size(); ++m) {
      if (modes[m].computed_mode >= 0 && modes[m].measured.fitted) row_mode.push_back(static_cast<int>(m));
    }
    // The mode that asks most for parameter j (among the pitched ones when pitched_only).
    const auto named = [&](bool pitched_only, int j) -> const FittedMode& {
      int from = 0;
      const int to = static_cast<int>(row_mode.size());
      if (pitched_only) {
        while (from < to && modes[static_cast<std::size_t>(row_mode[from])].configuration == TestConfiguration::Locked) ++from;
        if (from == to) from = 0;
      }
      if (to == 0) return modes.front();
      return modes[static_cast<std::size_t>(row_mode[most_sensitive_mode(jacobian, j, from, to)])];
    };
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
      const FitParameter& p = parameters_[i];
      const double v = u(static_cast<Eigen::Index>(i)) * map_.scale(p);
      const int j = static_cast<int>(i);
      if (p.kind == FitParameterKind::Stiffness && !(v > 0.0)) {
        const FittedMode& fm = named(false, j);
        return ParameterError(declared_path(fm.configuration, fm.declared_index),
                              "no physical fit: " + p.name(start_) + " would be <= 0 to reach this mode's " +
                                  std::to_string(fm.measured.frequency_hz) + " Hz");
      }
      if (p.kind == FitParameterKind::PitchInertiaShare && (v < -kShareTolerance || v > 1.0 + kShareTolerance)) {
        const FittedMode& fm = named(true, j);
        return ParameterError(declared_path(fm.configuration, fm.declared_index),
                              "no physical fit: the root fitting's share of the pitch inertia would be " + std::to_string(v) +
                                  " (outside [0, 1]) to reach this mode's " + std::to_string(fm.measured.frequency_hz) + " Hz");
      }
      if (p.kind == FitParameterKind::RootBendingFlexibility && v < -1e-9 * map_.scale(p)) {
        const FittedMode& fm = named(true, j);
        return ParameterError(declared_path(fm.configuration, fm.declared_index),
                              "no physical fit: the root bending flexibility would be negative (" + std::to_string(v) +
                                  " rad/(N m)) to reach this mode's " + std::to_string(fm.measured.frequency_hz) + " Hz");
      }
    }
    for (const FittedMode& m : modes) {
      if (m.configuration == TestConfiguration::Locked && m.measured.fitted && m.computed_mode >= 0 &&
          std::abs(m.residual) > kLockedResidualTolerance) {
        return ParameterError(declared_path(m.configuration, m.declared_index),
                              "no physical fit: the fitted cantilever frequency " + std::to_string(m.computed_hz) +
                                  " Hz is more than 1 % from the locked test's " + std::to_string(m.measured.frequency_hz) + " Hz");
      }
    }
    return std::nullopt;
  }

  // Several starts over the pitch parameters (two coupled frequencies can be reached by more
  // than one share/flexibility pair, some outside the bounds); held parameters keep base's value.
  std::vector<Eigen::VectorXd> pitch_starts(const Eigen::VectorXd& base, const std::vector<bool>& held) const {
    std::vector<Eigen::VectorXd> starts = {base};
    for (const double share : {1.0, 0.75, 0.5, 0.3, 0.1}) {
      for (const double flex : {0.0, 0.1, 0.3, 1.0}) {
        Eigen::VectorXd u = base;
        for (std::size_t i = 0; i < parameters_.size(); ++i) {
          if (held[i]) continue;
          if (parameters_[i].kind == FitParameterKind::PitchInertiaShare) u(static_cast<Eigen::Index>(i)) = share;
          if (parameters_[i].kind == FitParameterKind::RootBendingFlexibility) u(static_cast<Eigen::Index>(i)) = flex;
        }
        starts.push_back(u);
      }
    }
    return starts;
  }

  // The pitch parameters of u that leave their bounds, moved to the bound and marked held (the
  // bracketed solve); empty when none leaves them.
  std::optional<std::pair<Eigen::VectorXd, std::vector<bool>>> held_at_bounds(Eigen::VectorXd base) const {
    std::vector<bool> held(parameters_.size(), false);
    bool any = false;
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
      double& v = base(static_cast<Eigen::Index>(i));
      if (parameters_[i].kind == FitParameterKind::PitchInertiaShare && (v < 0.0 || v > 1.0)) {
        v = std::clamp(v, 0.0, 1.0);
        held[i] = any = true;
      }
      if (parameters_[i].kind == FitParameterKind::RootBendingFlexibility && v < 0.0) {
        v = 0.0;
        held[i] = any = true;
      }
    }
    if (!any) return std::nullopt;
    return std::make_pair(std::move(base), std::move(held));
  }

  // The error when no start reached a physical fit: the bound the closest solution breaks, or
  // the mode it reaches worst.
  [[noreturn]] void throw_no_physical_fit(const Eigen::VectorXd& closest) const {
    if (auto e = bound_error(closest)) throw *e;
    const std::vector<FittedMode> modes = modes_at(closest);
    const FittedMode* worst = nullptr;
    for (const FittedMode& m : modes) {
      if (m.computed_mode >= 0 && m.measured.fitted && (worst == nullptr || std::abs(m.residual) > std::abs(worst->residual))) worst = &m;
    }
    throw ParameterError(declared_path(worst->configuration, worst->declared_index),
                         "no physical fit reaches this mode: the closest within the bounds gives " +
                             std::to_string(worst->computed_hz) + " Hz against the test's " +
                             std::to_string(worst->measured.frequency_hz) + " Hz");
  }

 private:
  Eigen::VectorXd damped_step(const Eigen::MatrixXd& jtj, const Eigen::VectorXd& jtr, double lambda,
                              const std::vector<bool>& held) const {
    Eigen::MatrixXd a = jtj;
    a.diagonal() += lambda * (jtj.diagonal().array() + 1e-12).matrix();
    for (Eigen::Index j = 0; j < parameter_count_; ++j) {
      if (held[static_cast<std::size_t>(j)]) {
        a.row(j).setZero();
        a.col(j).setZero();
        a(j, j) = 1.0;
      }
    }
    Eigen::VectorXd step = a.ldlt().solve(-jtr);
    for (Eigen::Index j = 0; j < parameter_count_; ++j) {
      if (held[static_cast<std::size_t>(j)]) step(j) = 0.0;
    }
    return step;
  }

  const TunableStructure& start_;
  const std::vector<FitParameter>& parameters_;
  const std::vector<MeasuredMode>& locked_;
  const std::vector<MeasuredMode>& pitched_;
  ParameterMap map_;
  Eigen::Index parameter_count_;
};

// The best solutions met so far: the closest of all, and the physical one that reaches every
// fitted mode within kReachedTolerance with the smallest residual.
class BestSolutions {
 public:
  explicit BestSolutions(const StructureFitProblem& problem) : problem_(problem) {}

  void consider(const Eigen::VectorXd& u, int iterations) {
    const Eigen::VectorXd r = problem_.residuals(u);
    const double norm = r.norm();
    if (!std::isfinite(norm)) return;
    if (norm < closest_norm_) {
      closest_norm_ = norm;
      closest_ = u;
    }
    const bool reached = r.size() == 0 || r.lpNorm<Eigen::Infinity>() <= kReachedTolerance;
    // Residuals below kTieNorm are rounding: such solutions tie and the earliest start (the
    // catalog's own values first) wins, so that the choice does not depend on the compiler.
    if (reached && norm < physical_norm_ - kTieNorm && !problem_.bound_error(u)) {
      physical_norm_ = norm;
      physical_ = u;
      physical_iterations_ = iterations;
    }
  }

  // Solves from every start and considers each solution.
  void solve_from_each(const std::vector<Eigen::VectorXd>& starts, const std::vector<bool>& held) {
    for (const Eigen::VectorXd& u0 : starts) {
      int iterations = 0;
      // Two statements: the order in which a call's arguments are evaluated is unspecified, and
      // `iterations` is only set by solve_from.
      const Eigen::VectorXd solved = problem_.solve_from(u0, iterations, held);
      consider(solved, iterations);
    }
  }

  const std::optional<Eigen::VectorXd>& closest() const { return closest_; }
  const std::optional<Eigen::VectorXd>& physical() const { return physical_; }
  int physical_iterations() const { return physical_iterations_; }

 private:
  const StructureFitProblem& problem_;
  std::optional<Eigen::VectorXd> physical_, closest_;
  double physical_norm_ = std::numeric_limits<double>::infinity(), closest_norm_ = physical_norm_;
  int physical_iterations_ = 0;
};

}  // namespace

StructureFit fit_structure(const TunableStructure& start, const std::vector<FitParameter>& parameters,
                           const std::vector<MeasuredMode>& locked, const std::vector<MeasuredMode>& pitched) {
  const StructureFitProblem problem(start, parameters, locked, pitched);
  problem.check_parameters();
  // Every start first; when none gives a physical solution, each pitch parameter that leaves its
  // bound is held at the bound (share 0 or 1, flexibility 0) and the others re-solved (the
  // bracketed solve); when that fails too, the broken bound of the closest solution is the error.
  BestSolutions best(problem);
  const std::vector<bool> none_held(parameters.size(), false);
  best.solve_from_each(problem.pitch_starts(problem.map().initial(), none_held), none_held);
  if (!best.physical() && best.closest()) {
    if (const auto bracketed = problem.held_at_bounds(*best.closest())) {
      best.solve_from_each(problem.pitch_starts(bracketed->first, bracketed->second), bracketed->second);
    }
  }
  if (!best.closest()) throw ParameterError("/measured_modes", "the structure fit failed to evaluate");
  if (!best.physical()) problem.throw_no_physical_fit(*best.closest());
  const Eigen::VectorXd& u = *best.physical();

  StructureFit fit;
  fit.structure = problem.map().apply(u);
  fit.parameters = parameters;
  fit.iterations = best.physical_iterations();
  fit.modes = evaluate(fit.structure, locked, pitched);
  for (std::size_t i = 0; i < parameters.size(); ++i) fit.values.push_back(u(static_cast<Eigen::Index>(i)) * problem.map().scale(parameters[i]));
  return fit;
}

}  // namespace aeroresp::flutter
