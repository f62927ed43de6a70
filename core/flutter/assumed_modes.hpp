#pragma once
// Assumed modes of a cantilever lifting surface (MIT/WADC seed App. I, eq. 1): bending and
// torsion of a straight beam along the elastic axis, clamped at its root, and the rigid pitch of
// the whole surface about a root axis. The structure is described per metre ALONG the elastic
// axis in sections NORMAL to it (the seed's swept system x_Omega, y_Omega), and its
// generalized mass and stiffness follow by Rayleigh-Ritz with Gauss-Legendre quadrature, or
// the stiffness from given uncoupled frequencies. docs/physics/flutter-surfaces.md.
//
// Every generalized coordinate q_j moves the point x_Omega aft of the elastic axis at span
// station y_Omega down by
//   w = H_j(y_Omega) + x_Omega A_j(y_Omega)                                       (eq. 1)
// (plunge H of the elastic axis, positive down; twist A about it, positive nose up):
//   bending j:   H = F_hj(eta) (tip amplitude, m),   A = 0
//   torsion j:   H = 0,                              A = F_alphaj(eta) (tip amplitude, rad)
//   rigid pitch: H = y_Omega sin(Lambda) - d,        A = cos(Lambda)   (phi, rad)
// with eta = y_Omega / l_Omega, Lambda the sweep of the elastic axis and d the streamwise
// distance of the pitch axis aft of the elastic axis at the root.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace aeroresp::flutter {

// A section property that follows a power of the local chord:
//   q(eta) = root * (c(eta)/c_root)^exponent,  c(eta)/c_root = 1 - (1 - lambda) eta.
// The seed's stabilizers have m ~ c^2, I_alpha ~ c^4, EI, GJ ~ c^4 (eqs. 36-38, 60-62).
struct ChordPowerLaw {
  double root = 0.0;
  double exponent = 0.0;

  double at(double chord_ratio) const;
};

// A straight, linearly tapered cantilever along the elastic axis.
struct CantileverBeam {
  double length_m = 1.0;                  // l_Omega
  double taper_ratio = 1.0;               // lambda = c_tip / c_root
  double root_semichord_m = 0.5;          // b_Omega0, normal to the elastic axis
  double cg_offset_semichords = 0.0;      // x_alpha, c.g. aft of the elastic axis (S = m x_alpha b)
  ChordPowerLaw mass_kg_per_m;            // m
  ChordPowerLaw inertia_kgm2_per_m;       // I_alpha about the elastic axis
  ChordPowerLaw bending_stiffness_nm2;    // EI
  ChordPowerLaw torsion_stiffness_nm2;    // GJ

  double chord_ratio(double eta) const { return 1.0 - (1.0 - taper_ratio) * eta; }
  double semichord_m(double eta) const { return root_semichord_m * chord_ratio(eta); }
  // Throws ParameterError (core/parameter_error.hpp), the path naming the member, for a
  // non-physical beam (length, chord, mass or inertia <= 0, r_alpha^2 <= x_alpha^2 at the root,
  // negative stiffness, taper ratio <= 0).
  void validate() const;
};

enum class ModeKind { Bending, Torsion, RigidPitch };

// Which functions span the bending and torsion deflections.
enum class ShapeFamily {
  BeamEigenfunctions,  // uniform clamped-free beam modes (beta_j l = 1.8751, 4.6941, ...) and
                        // uniform shaft modes sin((2j-1) pi eta / 2), each 1 at the tip
  PowerSeries,         // eta^(j+1) for bending, eta^j for torsion (the seed's eqs. 40-41 for j=1)
  SeedPolynomials,     // the seed's eqs. 40-42: eta^2, eq. 42's second bending, eta (j <= 2, 1)
};

// The rigid pitch of the whole surface about a root axis (seed eq. 1, last term).
struct RigidPitch {
  double sweep_rad = 0.0;            // Lambda of the elastic axis, positive back
  double axis_offset_m = 0.0;        // d: pitch axis aft of the elastic axis at the root, streamwise
  double added_inertia_kgm2 = 0.0;   // root fitting, about the pitch axis
  double spring_nm_per_rad = 0.0;    // K_phi (Rayleigh-Ritz stiffness); 1 / C_phi of seed eq. 65
};

struct ModeSelection {
  int bending = 1;
  int torsion = 1;
  bool pitch = false;
  ShapeFamily shapes = ShapeFamily::BeamEigenfunctions;
};

// H, A and their derivatives along y_Omega (per metre) of one mode at one station.
struct ModeSample {
  double plunge = 0.0;         // H
  double plunge_slope = 0.0;   // dH/dy_Omega
  double plunge_curvature = 0.0;  // d2H/dy_Omega^2
  double twist = 0.0;          // A
  double twist_rate = 0.0;     // dA/dy_Omega
};

struct AssumedMode {
  ModeKind kind = ModeKind::Bending;
  int index = 1;  // 1-based within its kind
  std::string name() const;  // "bending1", "torsion1", "pitch"
};

// The mode set: bending modes first, then torsion, then pitch.
class AssumedModes {
 public:
  // Throws std::invalid_argument for no modes, a negative count, pitch without `pitch`, or
  // more modes than the family has (seed_polynomials: 2 bending, 1 torsion; others: 4 each).
  AssumedModes(double length_m, const ModeSelection& selection, std::optional<RigidPitch> pitch = std::nullopt);

  int size() const { return static_cast<int>(modes_.size()); }
  const std::vector<AssumedMode>& modes() const { return modes_; }
  const std::optional<RigidPitch>& pitch() const { return pitch_; }
  double length_m() const { return length_m_; }
  int index_of(ModeKind kind, int index) const;  // -1 if absent

  ModeSample sample(int mode, double eta) const;

 private:
  double length_m_;
  ModeSelection selection_;
  std::optional<RigidPitch> pitch_;
  std::vector<AssumedMode> modes_;
};

// Generalized mass by Gauss-Legendre quadrature over the span:
//   M_ij = int [ m H_i H_j + S (H_i A_j + A_i H_j) + I_alpha A_i A_j ] dy_Omega,  S = m x_alpha b,
// plus the pitch's added inertia on the pitch diagonal.
Eigen::MatrixXd generalized_mass(const CantileverBeam& beam, const AssumedModes& modes, int quadrature_points = 24);

// Rayleigh-Ritz stiffness: K_ij = int [ EI H_i'' H_j'' + GJ A_i' A_j' ] dy_Omega + K_phi.
Eigen::MatrixXd rayleigh_ritz_stiffness(const CantileverBeam& beam, const AssumedModes& modes,
                                        int quadrature_points = 24);

// Stiffness from given uncoupled frequencies (rad/s, one per mode): K = diag(omega_j^2 M_jj),
// as the seed sets up its flutter determinants (eqs. 7-22, the [1 - (omega_j/omega_alpha)^2 Z]
// factors). Throws std::invalid_argument for a size mismatch or a negative frequency.
Eigen::MatrixXd stiffness_from_uncoupled_frequencies(const Eigen::MatrixXd& mass,
                                                     const Eigen::VectorXd& frequencies_rad_s);

// Natural frequencies (rad/s, ascending) of K x = omega^2 M x; zero-stiffness roots give 0.
Eigen::VectorXd natural_frequencies_rad_s(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& stiffness);

}  // namespace aeroresp::flutter
