#pragma once
// The generalized n-mode flutter problem and the shape of its solutions, shared by the
// typical section (typical_section.hpp) and the swept cantilever surface, and solved by the
// k (V-g) method (vg_method.hpp) and the p-k method (pk_method.hpp).
//
// Equations of motion for generalized coordinates q (any units; h in m and alpha in rad for
// the typical section), time factor e^{i omega t}:
//   [ -omega^2 M + (K + i D) ] q = F_aero,
//   F_aero = pi rho omega^2 A(k, Mach) q,            k = omega b_ref / U,
// with
//   M  mass matrix (symmetric positive definite),
//   K  stiffness matrix (symmetric positive semi-definite),
//   D  = (G K + K G)/2, G = diag(structural_damping_g): hysteretic structural damping, which
//      is g_j K_jj on a diagonal K (the seed's K (1 + i g)),
//   A  the complex aerodynamic matrix in the seed's normalization: the generalized force per
//      pi rho omega^2. For one strip of span dy with q = (h, alpha) about axis a it is
//        dA = dy [ b^2 L_hh      b^3 L_halpha    ]
//                [ b^3 M_alphah  b^4 M_alphaalpha ]
//      (oscillatory_coefficients.hpp: h positive down, F positive along q).
// Equivalently, in dynamic-pressure form F_aero = q_dyn Q(k) q with Q = (2 pi k^2 / b_ref^2) A.
//
// k method: the stiffness is given an artificial damping, (1 + i g)(K + i D), and for each k
// the eigenvalue Z = (omega_ref/omega)^2 (1 + i g) of
//   (M + pi rho A(k)) q = Z/omega_ref^2 (K + i D) q                       (seed eq. 59)
// gives omega = omega_ref / sqrt(Re Z), g = Im Z / Re Z, U = omega b_ref / k. A point with
// g > 0 needs that much extra structural damping to be neutral: it is unstable.
//
// p-k method: at each speed U, for each mode, the motion e^{p t} with p = omega (gamma + i)
// satisfies Hassig's real form, exact at gamma = 0 (A = A_R + i A_I, omega = k U / b_ref):
//   [ p^2 M + p (D/omega - pi rho omega A_I(k)) + (K - pi rho omega^2 A_R(k)) ] q = 0,
// iterated until k = Im(p) b_ref / U. Its damping is reported as g = 2 gamma, which is the
// V-g g to first order, so both solvers' points compare directly.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace aeroresp::flutter {

struct FlutterModel {
  Eigen::MatrixXd mass;                   // M, n x n
  Eigen::MatrixXd stiffness;              // K, n x n
  Eigen::VectorXd structural_damping_g;   // g per coordinate, size n; empty means all zero
  double reference_semichord_m = 1.0;     // b_ref in k = omega b_ref / U
  double reference_frequency_rad_s = 1.0; // omega_ref for Z and for the dimensionless outputs
  // A(k, Mach), n x n complex, in the normalization above.
  std::function<Eigen::MatrixXcd(double reduced_frequency, double mach)> aerodynamic_matrix;
  std::vector<std::string> coordinate_names;  // optional, size n (e.g. "h", "alpha")

  int size() const { return static_cast<int>(mass.rows()); }
  // Throws std::invalid_argument unless M, K are square, n x n, finite, M symmetric positive
  // definite, g has size 0 or n, b_ref > 0, omega_ref > 0 and A is set.
  void validate() const;
};

// Air and Mach number at which a solution is sought.
struct FlightCondition {
  double density_kg_m3 = 1.225;
  double mach = 0.0;

  // Throws ParameterError at "/density_kgpm3" unless 0 < density <= 1e4 kg/m^3 (up to ten times
  // water: heavy-gas tunnels reach 5, hydrofoils 1000; beyond, the aerodynamic matrix swamps
  // the structure and the eigen-solution fails), at "/mach" unless 0 <= M <= 50.
  void validate() const;
};

// The speeds of a flutter sweep: `count` evenly spaced from..to, in the unit of the model's
// speeds (m/s for dimensional models; U/(b omega_ref) for the typical section, whose b and
// omega_ref are 1). validate() throws ParameterError at "/speed/from" (must be > 0), "/speed/to"
// (must exceed from, and the reduced velocity to/(b_ref omega_ref) be at most 1000: the reduced
// frequency of the reference mode at least 1e-3, past which the oscillatory aerodynamics are
// quasi-steady and their Bessel-function evaluation degenerates) or "/speed/count" (2..20000).
struct SpeedRange {
  double from = 0.0;
  double to = 0.0;
  long long count = 0;

  void validate(double reference_speed_mps) const;
  // from + (to - from) i / (count - 1), i = 0 .. count - 1.
  std::vector<double> speeds() const;
};

// One solution point of one branch.
struct FlutterPoint {
  double speed_mps = 0.0;
  double damping_g = 0.0;           // V-g: required g; p-k: 2 Re(p)/Im(p). > 0 is unstable
  double frequency_rad_s = 0.0;     // omega
  double reduced_frequency = 0.0;   // k = omega b_ref / U
  double speed_ratio = 0.0;         // U / (b_ref omega_ref)  (the seed's V/(b omega_alpha))
  double frequency_ratio = 0.0;     // omega / omega_ref
  Eigen::VectorXcd mode_shape;      // eigenvector, scaled so its largest component is 1
  bool converged = true;            // p-k: k = Im(p) b/U was reached; false points are kept
                                    // for display but not used for crossings
};

// A branch follows one mode through the solution (by eigenvector correlation). `mode` is the
// 0-based rank of the branch by frequency at its first point (lowest first).
struct FlutterBranch {
  int mode = 0;
  std::vector<FlutterPoint> points;
};

// A zero of damping_g between two neighbouring converged points of a branch, linearly interpolated in
// speed, frequency and k. `becomes_unstable` is true when g goes from negative to positive
// as the speed increases (a flutter onset), false when the branch restabilizes (the far
// side of one of the seed's "buckets", Figs. 9-13): judged by where in speed the branch's
// unstable run (g >= 0) next to the zero extends, so a V-g branch folding in speed at the
// zero is classified by its unstable side, not by a neighbour a hair below the zero.
struct FlutterCrossing {
  int mode = 0;
  double speed_mps = 0.0;
  double frequency_rad_s = 0.0;
  double reduced_frequency = 0.0;
  double speed_ratio = 0.0;
  double frequency_ratio = 0.0;
  bool becomes_unstable = true;
};

struct FlutterSolution {
  FlightCondition condition;
  std::vector<FlutterBranch> branches;     // n branches
  std::vector<FlutterCrossing> crossings;  // every crossing of every branch, by speed

  // The onset with the lowest speed, or nullptr when no branch becomes unstable.
  const FlutterCrossing* first_flutter() const;
};

// Every zero of damping_g along every branch (both directions), sorted by speed.
std::vector<FlutterCrossing> find_crossings(const std::vector<FlutterBranch>& branches);

// Modal assurance criterion |a^H b|^2 / (|a|^2 |b|^2), in [0, 1].
double modal_assurance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b);

// Assigns each previous vector to one current vector (a permutation), maximizing the total
// correlation greedily: returns order[j] = index into `current` of the continuation of
// previous[j]. Sizes must agree.
std::vector<int> match_modes(const std::vector<Eigen::VectorXcd>& previous,
                             const std::vector<Eigen::VectorXcd>& current);

}  // namespace aeroresp::flutter
