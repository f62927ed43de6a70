#include "core/flutter/assumed_modes.hpp"

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <stdexcept>
#include <numbers>

#include "core/numerics/gauss_legendre.hpp"
#include "core/parameter_error.hpp"

namespace aeroresp::flutter {
namespace {


// Roots of cos(beta) cosh(beta) = -1: the clamped-free beam's beta_j l.
constexpr std::array<double, 4> kClampedFreeBeta = {1.87510406871196, 4.69409113297418, 7.85475743823761,
                                                    10.9955407348755};
constexpr int kMaxFamilyModes = 4;

// Value and first two derivatives (in eta) of a shape normalized to 1 at the tip.
struct ShapeDerivatives {
  double value, first, second;
};

ShapeDerivatives clamped_free_beam(int j, double eta) {
  const double beta = kClampedFreeBeta[j - 1];
  const double sigma = (std::cosh(beta) + std::cos(beta)) / (std::sinh(beta) + std::sin(beta));
  const auto phi = [&](double x) {
    return std::cosh(beta * x) - std::cos(beta * x) - sigma * (std::sinh(beta * x) - std::sin(beta * x));
  };
  const double x = beta * eta, tip = phi(1.0);
  return {phi(eta) / tip,
          beta * (std::sinh(x) + std::sin(x) - sigma * (std::cosh(x) - std::cos(x))) / tip,
          beta * beta * (std::cosh(x) + std::cos(x) - sigma * (std::sinh(x) + std::sin(x))) / tip};
}

ShapeDerivatives uniform_shaft(int j, double eta) {
  const double n = (2 * j - 1) * std::numbers::pi / 2.0, tip = std::sin(n);
  return {std::sin(n * eta) / tip, n * std::cos(n * eta) / tip, -n * n * std::sin(n * eta) / tip};
}

ShapeDerivatives power(int p, double eta) {
  const double second = p >= 2 ? p * (p - 1) * std::pow(eta, p - 2) : 0.0;
  return {std::pow(eta, p), p * std::pow(eta, p - 1), second};
}

// Seed eq. (42): cantilever conditions, orthogonal to eta^2 under the stabilizers' c^2 mass
// law, node at 75 % span (docs/physics/flutter-surfaces.md checks all three).
ShapeDerivatives seed_second_bending(double eta) {
  constexpr double c2 = -12.209, c3 = 25.488, c4 = -12.279;
  return {c2 * eta * eta + c3 * eta * eta * eta + c4 * eta * eta * eta * eta,
          2 * c2 * eta + 3 * c3 * eta * eta + 4 * c4 * eta * eta * eta, 2 * c2 + 6 * c3 * eta + 12 * c4 * eta * eta};
}

ShapeDerivatives bending_shape(ShapeFamily family, int j, double eta) {
  switch (family) {
    case ShapeFamily::BeamEigenfunctions: return clamped_free_beam(j, eta);
    case ShapeFamily::PowerSeries: return power(j + 1, eta);
    case ShapeFamily::SeedPolynomials: return j == 1 ? power(2, eta) : seed_second_bending(eta);
  }
  throw std::logic_error("unknown shape family");
}

ShapeDerivatives torsion_shape(ShapeFamily family, int j, double eta) {
  switch (family) {
    case ShapeFamily::BeamEigenfunctions: return uniform_shaft(j, eta);
    case ShapeFamily::PowerSeries:
    case ShapeFamily::SeedPolynomials: return power(j, eta);
  }
  throw std::logic_error("unknown shape family");
}

// Sum over Gauss points on eta in [0, 1] of w(eta) * f(eta) (f returns a matrix).
template <typename F>
Eigen::MatrixXd integrate_over_span(int n, int points, F&& f) {
  const auto& rule = numerics::gauss_legendre(static_cast<std::size_t>(points));
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t g = 0; g < rule.nodes.size(); ++g) sum += 0.5 * rule.weights[g] * f(0.5 * (1.0 + rule.nodes[g]));
  return sum;
}

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

double ChordPowerLaw::at(double chord_ratio) const {
  return exponent == 0.0 ? root : root * std::pow(chord_ratio, exponent);
}

void CantileverBeam::validate() const {
  require_parameter(std::isfinite(length_m) && length_m > 0.0, "/length_m", "beam length must be positive");
  require_parameter(std::isfinite(taper_ratio) && taper_ratio > 0.0, "/taper_ratio",
                    "taper ratio (tip/root chord) must be positive");
  require_parameter(std::isfinite(root_semichord_m) && root_semichord_m > 0.0, "/root_semichord_m",
                    "root semichord must be positive");
  require_parameter(std::isfinite(mass_kg_per_m.root) && mass_kg_per_m.root > 0.0, "/mass_kg_per_m",
                    "mass per length must be positive");
  require_parameter(std::isfinite(inertia_kgm2_per_m.root) && inertia_kgm2_per_m.root > 0.0, "/inertia_kgm2_per_m",
                    "pitch inertia per length must be positive");
  require_parameter(std::isfinite(bending_stiffness_nm2.root) && bending_stiffness_nm2.root >= 0.0,
                    "/bending_stiffness_nm2", "EI must be >= 0");
  require_parameter(std::isfinite(torsion_stiffness_nm2.root) && torsion_stiffness_nm2.root >= 0.0,
                    "/torsion_stiffness_nm2", "GJ must be >= 0");
  require_parameter(std::isfinite(cg_offset_semichords), "/cg_offset_semichords", "x_alpha must be finite");
  // I_alpha about the elastic axis is at least the c.g. offset's share: r_alpha^2 > x_alpha^2.
  const double r2 = inertia_kgm2_per_m.root / (mass_kg_per_m.root * root_semichord_m * root_semichord_m);
  require_parameter(r2 > cg_offset_semichords * cg_offset_semichords, "/inertia_kgm2_per_m",
                    "inertia about the elastic axis must exceed m (x_alpha b)^2 (r_alpha^2 > x_alpha^2)");
}

std::string AssumedMode::name() const {
  switch (kind) {
    case ModeKind::Bending: return "bending" + std::to_string(index);
    case ModeKind::Torsion: return "torsion" + std::to_string(index);
    case ModeKind::RigidPitch: return "pitch";
  }
  return "?";
}

AssumedModes::AssumedModes(double length_m, const ModeSelection& selection, std::optional<RigidPitch> pitch)
    : length_m_(length_m), selection_(selection), pitch_(pitch) {
  require(std::isfinite(length_m) && length_m > 0.0, "beam length must be positive");
  require(selection.bending >= 0 && selection.torsion >= 0, "mode counts must be >= 0");
  const int max_bending = selection.shapes == ShapeFamily::SeedPolynomials ? 2 : kMaxFamilyModes;
  const int max_torsion = selection.shapes == ShapeFamily::SeedPolynomials ? 1 : kMaxFamilyModes;
  require(selection.bending <= max_bending, "too many bending modes for this shape family");
  require(selection.torsion <= max_torsion, "too many torsion modes for this shape family");
  require(!selection.pitch || pitch.has_value(), "a pitch mode needs its axis (RigidPitch)");
  for (int j = 1; j <= selection.bending; ++j) modes_.push_back({ModeKind::Bending, j});
  for (int j = 1; j <= selection.torsion; ++j) modes_.push_back({ModeKind::Torsion, j});
  if (selection.pitch) modes_.push_back({ModeKind::RigidPitch, 1});
  require(!modes_.empty(), "at least one mode is needed");
}

int AssumedModes::index_of(ModeKind kind, int index) const {
  for (int i = 0; i < size(); ++i) {
    if (modes_[i].kind == kind && modes_[i].index == index) return i;
  }
  return -1;
}

ModeSample AssumedModes::sample(int mode, double eta) const {
  const AssumedMode& m = modes_.at(static_cast<std::size_t>(mode));
  const double l = length_m_;
  ModeSample s;
  switch (m.kind) {
    case ModeKind::Bending: {
      const auto f = bending_shape(selection_.shapes, m.index, eta);
      s.plunge = f.value;
      s.plunge_slope = f.first / l;
      s.plunge_curvature = f.second / (l * l);
      break;
    }
    case ModeKind::Torsion: {
      const auto f = torsion_shape(selection_.shapes, m.index, eta);
      s.twist = f.value;
      s.twist_rate = f.first / l;
      break;
    }
    case ModeKind::RigidPitch: {
      const double sweep = pitch_->sweep_rad;
      s.plunge = eta * l * std::sin(sweep) - pitch_->axis_offset_m;
      s.plunge_slope = std::sin(sweep);
      s.twist = std::cos(sweep);
      break;
    }
  }
  return s;
}

Eigen::MatrixXd generalized_mass(const CantileverBeam& beam, const AssumedModes& modes, int quadrature_points) {
  beam.validate();
  const int n = modes.size();
  Eigen::MatrixXd mass = beam.length_m * integrate_over_span(n, quadrature_points, [&](double eta) {
    const double c = beam.chord_ratio(eta);
    const double m = beam.mass_kg_per_m.at(c);
    const double s = m * beam.cg_offset_semichords * beam.semichord_m(eta);
    const double i_alpha = beam.inertia_kgm2_per_m.at(c);
    Eigen::VectorXd h(n), a(n);
    for (int j = 0; j < n; ++j) {
      const ModeSample sj = modes.sample(j, eta);
      h(j) = sj.plunge;
      a(j) = sj.twist;
    }
    Eigen::MatrixXd local = m * h * h.transpose() + s * (h * a.transpose() + a * h.transpose()) +
                            i_alpha * a * a.transpose();
    return local;
  });
  const int p = modes.index_of(ModeKind::RigidPitch, 1);
  if (p >= 0) mass(p, p) += modes.pitch()->added_inertia_kgm2;
  return mass;
}

Eigen::MatrixXd rayleigh_ritz_stiffness(const CantileverBeam& beam, const AssumedModes& modes, int quadrature_points) {
  beam.validate();
  const int n = modes.size();
  Eigen::MatrixXd stiffness = beam.length_m * integrate_over_span(n, quadrature_points, [&](double eta) {
    const double c = beam.chord_ratio(eta);
    Eigen::VectorXd curvature(n), twist_rate(n);
    for (int j = 0; j < n; ++j) {
      const ModeSample sj = modes.sample(j, eta);
      curvature(j) = sj.plunge_curvature;
      twist_rate(j) = sj.twist_rate;
    }
    Eigen::MatrixXd local = beam.bending_stiffness_nm2.at(c) * curvature * curvature.transpose() +
                            beam.torsion_stiffness_nm2.at(c) * twist_rate * twist_rate.transpose();
    return local;
  });
  const int p = modes.index_of(ModeKind::RigidPitch, 1);
  if (p >= 0) stiffness(p, p) += modes.pitch()->spring_nm_per_rad;
  return stiffness;
}

Eigen::MatrixXd stiffness_from_uncoupled_frequencies(const Eigen::MatrixXd& mass, const Eigen::VectorXd& frequencies_rad_s) {
  require(mass.rows() == mass.cols() && mass.rows() == frequencies_rad_s.size(),
          "one uncoupled frequency per mode is needed");
  Eigen::MatrixXd stiffness = Eigen::MatrixXd::Zero(mass.rows(), mass.cols());
  for (Eigen::Index j = 0; j < mass.rows(); ++j) {
    require(std::isfinite(frequencies_rad_s(j)) && frequencies_rad_s(j) >= 0.0, "frequencies must be >= 0");
    stiffness(j, j) = frequencies_rad_s(j) * frequencies_rad_s(j) * mass(j, j);
  }
  return stiffness;
}

Eigen::VectorXd natural_frequencies_rad_s(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& stiffness) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(stiffness, mass);
  if (solver.info() != Eigen::Success) throw std::invalid_argument("mass matrix is not positive definite");
  return solver.eigenvalues().cwiseMax(0.0).cwiseSqrt();
}

}  // namespace aeroresp::flutter
