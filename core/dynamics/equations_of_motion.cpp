#include "core/dynamics/equations_of_motion.hpp"

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace aeroresp::dynamics {

int SecondOrderModel::index_of(std::string_view name) const {
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    if (coordinates[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::string> SecondOrderModel::state_names() const {
  std::vector<std::string> names = coordinates;
  for (const auto& c : coordinates) names.push_back(c + "_dot");
  return names;
}

LinearSystem SecondOrderModel::state_space() const {
  const auto n = static_cast<Eigen::Index>(size());
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(mass);
  LinearSystem sys;
  sys.F = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  sys.F.topRightCorner(n, n).setIdentity();
  sys.F.bottomLeftCorner(n, n) = -lu.solve(stiffness);
  sys.F.bottomRightCorner(n, n) = -lu.solve(damping);
  sys.G = Eigen::MatrixXd::Zero(2 * n, input.cols());
  sys.G.bottomRows(n) = lu.solve(input);
  return sys;
}

namespace {

// Where each coordinate sits in the model (its row and column).
struct CoordinateIndex {
  Eigen::Index nb = 0, ns = 0;  // bending and slosh modes
  Eigen::Index iy = 0, iphi = 1, ieta = 2, ixi = 2;
  Eigen::Index ibe = -1;                      // beta_e, when the linkage is compliant
  Eigen::Index ibc = -1, inn = -1, ipp = -1;  // beta_c and its scaled auxiliaries, with a control law
  // The engine deflection column: its own coordinate when compliant, beta_c when rigid, and
  // absent (no thrust vector control) without a control law.
  Eigen::Index col_be = -1;
};

// The matrices being assembled, and the bending modes at the gimbal, which several sections use.
struct Assembly {
  Eigen::MatrixXd m, d, k, e;
  std::vector<double> ye, dye;  // Y_i(x_e), Y_i'(x_e)
};

// Slender-body quasi-steady terms (Q = pi/2 D0^2 q; Notation integrals).
void add_aerodynamics(const vehicle::VehicleBand& band, const geometry::BodyOfRevolution& body,
                      const CoordinateIndex& index, Assembly& assembly) {
  const Eigen::Index iy = index.iy, iphi = index.iphi, ieta = index.ieta, nb = index.nb;
  Eigen::MatrixXd &m = assembly.m, &d = assembly.d, &k = assembly.k;
  const auto ai = aero::slender_body_integrals(body, band.mode_shapes(), band.cg_station_m);
  const double u = band.velocity_mps;
  const double qq = 0.5 * std::numbers::pi * ai.reference_diameter_m * ai.reference_diameter_m * band.dynamic_pressure_pa;
  // Coordinate shapes 1, -(x - x_g), Y_i give, per unit of Q: mass (1/U^2) int lambda^2 Phi_i Phi_j,
  // damping (2/U) int Phi_i [lambda^2 Phi_j' + lambda lambda' Phi_j],
  // stiffness int Phi_i [2 lambda lambda' Phi_j' + lambda^2 Phi_j''].
  const double mu = qq / (u * u), delta = 2.0 * qq / u;
  m(iy, iy) += mu * ai.J[0];
  m(iy, iphi) -= mu * ai.J[1];
  m(iphi, iy) -= mu * ai.J[1];
  m(iphi, iphi) += mu * ai.J[2];
  d(iy, iy) += delta * ai.F[0];
  d(iy, iphi) -= delta * (ai.J[0] + ai.F[1]);
  d(iphi, iy) -= delta * ai.F[1];
  d(iphi, iphi) += delta * (ai.J[1] + ai.F[2]);
  k(iy, iphi) -= 2.0 * qq * ai.F[0];
  k(iphi, iphi) += 2.0 * qq * ai.F[1];
  for (Eigen::Index i = 0; i < nb; ++i) {
    const Eigen::Index r = ieta + i;
    m(iy, r) += mu * ai.G[i];
    m(r, iy) += mu * ai.G[i];
    m(iphi, r) -= mu * ai.G_bar[i];
    m(r, iphi) -= mu * ai.G_bar[i];
    d(iy, r) += delta * (ai.H[i] + ai.D[i]);
    d(iphi, r) -= delta * (ai.H_bar[i] + ai.D_bar[i]);
    d(r, iy) += delta * ai.D[i];
    d(r, iphi) -= delta * (ai.G[i] + ai.D_bar[i]);
    k(iy, r) += qq * ai.E[i];
    k(iphi, r) += qq * ai.E_bar[i];
    k(r, iphi) -= 2.0 * qq * ai.D[i];
    for (Eigen::Index j = 0; j < nb; ++j) {
      m(r, ieta + j) += mu * ai.C(i, j);
      d(r, ieta + j) -= qq / u * ai.B(i, j);
      k(r, ieta + j) -= qq * ai.A(i, j);
    }
  }
}

// Structure, thrust, gravity, engine: (I-1)-(I-3).
void add_structure_and_engine(const vehicle::VehicleBand& band, const CoordinateIndex& index, Assembly& assembly) {
  const Eigen::Index iy = index.iy, iphi = index.iphi, ieta = index.ieta, nb = index.nb, col_be = index.col_be;
  Eigen::MatrixXd &m = assembly.m, &d = assembly.d, &k = assembly.k;
  const double thrust = band.thrust_n, swivel = band.swivel_thrust_fraction * thrust, g = band.gravity_mps2;
  const double xg = band.cg_station_m, xe = band.gimbal_station_m, re = xe - xg;
  const double me = band.engine.mass_kg, se = band.engine.first_moment_kgm, te = band.engine.inertia_kgm2;
  m(iy, iy) += band.mass_kg;
  m(iphi, iphi) += band.pitch_inertia_kgm2;
  k(iy, iphi) -= thrust;
  const std::vector<double>& ye = assembly.ye;
  const std::vector<double>& dye = assembly.dye;
  for (Eigen::Index i = 0; i < nb; ++i) {
    const Eigen::Index r = ieta + i;
    const auto& mode = band.bending_modes[i];
    const double w = 2.0 * std::numbers::pi * mode.frequency_hz;
    const double yi = ye[i], dyi = dye[i];
    // Translation and rotation rows, eta_i columns (and the symmetric mass entries).
    m(iy, r) += me * yi + se * dyi;
    m(r, iy) += me * yi + se * dyi;
    const double rot_eta = (se + me * re) * yi + (te + se * re) * dyi;
    m(iphi, r) -= rot_eta;
    m(r, iphi) -= rot_eta;
    k(iy, r) += thrust * dyi;
    k(iphi, r) -= g * (me * yi + se * dyi) + thrust * (re * dyi - yi);
    // Bending row.
    m(r, r) += mode.generalized_mass_kg;
    d(r, r) += mode.generalized_mass_kg * 2.0 * mode.damping_ratio * w;
    k(r, r) += mode.generalized_mass_kg * w * w;
    k(r, iphi) -= g * (me * yi + se * dyi);
    for (Eigen::Index j = 0; j < nb; ++j) {
      m(r, ieta + j) += (se * yi + te * dyi) * dye[j] + (me * yi + se * dyi) * ye[j];
      k(r, ieta + j) += g * (me * yi + se * dyi) * dye[j];
    }
    if (col_be >= 0) {
      m(r, col_be) -= se * yi + te * dyi;
      k(r, col_be) -= g * se * dyi + swivel * yi;
    }
  }
  if (col_be >= 0) {
    m(iy, col_be) -= se;
    m(iphi, col_be) += te + se * re;
    k(iy, col_be) -= swivel;
    k(iphi, col_be) += g * se + swivel * re;
  }
}

// Slosh (I-4), (I-5), each row times m_S.
void add_slosh(const vehicle::VehicleBand& band, const CoordinateIndex& index, Assembly& assembly) {
  const Eigen::Index iy = index.iy, iphi = index.iphi, ieta = index.ieta, ixi = index.ixi, nb = index.nb, ns = index.ns;
  const double xg = band.cg_station_m, g = band.gravity_mps2;
  Eigen::MatrixXd &m = assembly.m, &d = assembly.d, &k = assembly.k;
  for (Eigen::Index j = 0; j < ns; ++j) {
    const auto& s = band.slosh_modes[j];
    const Eigen::Index r = ixi + j;
    const double w = 2.0 * std::numbers::pi * s.frequency_hz;
    const double arm = s.station_m - xg;
    m(iy, r) += s.mass_kg;
    m(r, iy) += s.mass_kg;
    m(iphi, r) -= s.mass_kg * arm;
    m(r, iphi) -= s.mass_kg * arm;
    m(r, r) += s.mass_kg;
    d(r, r) += s.mass_kg * 2.0 * s.damping_ratio * w;
    k(r, r) += s.mass_kg * w * w;
    k(iphi, r) -= s.mass_kg * g;
    k(r, iphi) -= s.mass_kg * g;
    for (Eigen::Index i = 0; i < nb; ++i) {
      const auto& shape = band.bending_modes[i].shape;
      m(ieta + i, r) += s.mass_kg * shape.value(s.station_m);
      m(r, ieta + i) += s.mass_kg * shape.value(s.station_m);
      k(ieta + i, r) += s.mass_kg * g * shape.slope(s.station_m);
      k(r, ieta + i) += s.mass_kg * g * shape.slope(s.station_m);
    }
  }
}

// Compliant swivel engine (I-6).
void add_compliant_engine(const vehicle::VehicleBand& band, const CoordinateIndex& index, bool control, Assembly& assembly) {
  const Eigen::Index iy = index.iy, iphi = index.iphi, ieta = index.ieta, nb = index.nb, ibe = index.ibe, ibc = index.ibc;
  const double g = band.gravity_mps2, re = band.gimbal_station_m - band.cg_station_m;
  const double se = band.engine.first_moment_kgm, te = band.engine.inertia_kgm2;
  const std::vector<double>& ye = assembly.ye;
  const std::vector<double>& dye = assembly.dye;
  Eigen::MatrixXd &m = assembly.m, &d = assembly.d, &k = assembly.k;
  const double ke = *band.engine.compliance_stiffness_nm_per_rad, ce = band.engine.compliance_damping_nms_per_rad;
  m(ibe, iy) -= se;
  m(ibe, iphi) += te + se * re;
  for (Eigen::Index i = 0; i < nb; ++i) {
    m(ibe, ieta + i) -= te * dye[i] + se * ye[i];
    k(ibe, ieta + i) -= g * se * dye[i];
  }
  m(ibe, ibe) += te;
  d(ibe, ibe) += ce;
  k(ibe, iphi) += g * se;
  k(ibe, ibe) += ke + g * se;
  if (control) {
    d(ibe, ibc) -= ce;
    k(ibe, ibc) -= ke;
  }
}

// Control law (I-7)-(I-10) as (I-17)-(I-19), with the auxiliaries scaled by the control
// time scale T = (abar6/abar0)^(1/6): N^ = T^2 N and P^ = T^4 P. Unscaled, abar6 ~ 3e-10 s^6
// puts entries ~ 1/abar6 = 3e9 into F and the matrix exponential of a 0.004 s step loses
// every digit; scaled, the entries of F are of the order of its roots.
// Returns T.
double add_control_law(const vehicle::VehicleBand& band, const CoordinateIndex& index, Assembly& assembly) {
  const Eigen::Index iy = index.iy, iphi = index.iphi, ieta = index.ieta, nb = index.nb, ibc = index.ibc, inn = index.inn, ipp = index.ipp;
  const auto& ctl = band.control;
  const double u = band.velocity_mps, xg = band.cg_station_m;
  Eigen::MatrixXd &m = assembly.m, &d = assembly.d, &k = assembly.k, &e = assembly.e;
  const auto& abar = ctl.abar;
  const double tc = std::pow(abar[6] / std::max(abar[0], 1e-300), 1.0 / 6.0);
  const double t2 = tc * tc, t4 = t2 * t2;
  m(ibc, ibc) = t2;
  k(ibc, inn) = -1.0;  // T^2 beta_c'' = N^   (I-18)
  m(inn, inn) = t2;
  k(inn, ipp) = -1.0;  // T^2 N^'' = P^       (I-19)
  const double xphi = ctl.attitude_sensor_station_m, xv = ctl.flow_sensor_station_m;
  m(ipp, ipp) = abar[6] / t4;
  d(ipp, ipp) += abar[5] / t4;
  k(ipp, ipp) += abar[4] / t4;
  d(ipp, inn) += abar[3] / t2;
  k(ipp, inn) += abar[2] / t2;
  d(ipp, ibc) += abar[1];
  k(ipp, ibc) += abar[0];
  // -(a0 phi_i + a1 phi_i' + b0 alpha_i), with phi_i = phi - sum Y_i'(x_phi) eta_i and
  // alpha_i = -y0'/U + (x_v - x_g) phi'/U - sum Y_i(x_v) eta_i'/U + phi - sum Y_i'(x_v) eta_i + alpha_w.
  d(ipp, iy) += ctl.b0 / u;
  d(ipp, iphi) -= ctl.a1 + ctl.b0 * (xv - xg) / u;
  k(ipp, iphi) -= ctl.a0 + ctl.b0;
  for (Eigen::Index i = 0; i < nb; ++i) {
    const auto& shape = band.bending_modes[i].shape;
    d(ipp, ieta + i) += ctl.a1 * shape.slope(xphi) + ctl.b0 * shape.value(xv) / u;
    k(ipp, ieta + i) += ctl.a0 * shape.slope(xphi) + ctl.b0 * shape.slope(xv);
  }
  e(ipp, e.cols() - 1) = ctl.b0;
  return tc;
}

// Wind forces: N, M, Q_m of the growth functions into the translation, rotation and bending
// rows (Table VII).
void add_wind_inputs(const CoordinateIndex& index, Assembly& assembly) {
  const Eigen::Index iy = index.iy, iphi = index.iphi, ieta = index.ieta, nb = index.nb;
  Eigen::MatrixXd& e = assembly.e;
  e(iy, 0) = 1.0;
  e(iphi, 1) = 1.0;
  for (Eigen::Index i = 0; i < nb; ++i) e(ieta + i, 2 + i) = 1.0;
}

}  // namespace

SecondOrderModel model_outline(const vehicle::VehicleBand& band) {
  band.validate_model();  // ParameterError at the band's field
  const auto& ctl = band.control;
  SecondOrderModel model;
  model.has_control = std::any_of(ctl.abar.begin(), ctl.abar.end(), [](double a) { return a != 0.0; });
  model.has_engine_compliance = band.engine.compliance_stiffness_nm_per_rad.has_value();
  model.coordinates = {"y0", "phi"};
  for (std::size_t i = 0; i < band.bending_modes.size(); ++i) model.coordinates.push_back("eta" + std::to_string(i + 1));
  for (std::size_t j = 0; j < band.slosh_modes.size(); ++j) model.coordinates.push_back("xi" + std::to_string(j + 1));
  if (model.has_engine_compliance) model.coordinates.push_back("beta_e");
  if (model.has_control) {
    model.coordinates.push_back("beta_c");
    model.coordinates.push_back("beta_c_dd");  // T^2 d2(beta_c)/dt2 (I-18), T = control_time_scale_s
    model.coordinates.push_back("beta_c_4d");  // T^4 d4(beta_c)/dt4 (I-19)
  }
  model.inputs = {"N", "M"};
  for (std::size_t i = 0; i < band.bending_modes.size(); ++i) model.inputs.push_back("Q" + std::to_string(i + 1));
  model.inputs.push_back("alpha_w");
  return model;
}

SecondOrderModel assemble_equations_of_motion(const vehicle::VehicleBand& band, const geometry::BodyOfRevolution& body) {
  const auto nb = static_cast<Eigen::Index>(band.bending_modes.size());
  const auto ns = static_cast<Eigen::Index>(band.slosh_modes.size());
  SecondOrderModel model = model_outline(band);
  const bool control = model.has_control;
  const bool compliant = model.has_engine_compliance;

  const auto n = static_cast<Eigen::Index>(model.size());
  CoordinateIndex index;
  index.nb = nb;
  index.ns = ns;
  index.ixi = 2 + nb;
  index.ibe = compliant ? index.ixi + ns : -1;
  index.ibc = control ? index.ixi + ns + (compliant ? 1 : 0) : -1;
  index.inn = control ? index.ibc + 1 : -1;
  index.ipp = control ? index.ibc + 2 : -1;
  index.col_be = compliant ? index.ibe : index.ibc;
  Assembly assembly;
  assembly.m = Eigen::MatrixXd::Zero(n, n);
  assembly.d = assembly.m;
  assembly.k = assembly.m;
  assembly.e = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(model.inputs.size()));
  const double xe = band.gimbal_station_m;
  for (const auto& mode : band.bending_modes) {
    assembly.ye.push_back(mode.shape.value(xe));
    assembly.dye.push_back(mode.shape.slope(xe));
  }

  // The sections add into the same entries in this order (the sums' rounding is the order's).
  add_aerodynamics(band, body, index, assembly);
  add_structure_and_engine(band, index, assembly);
  add_slosh(band, index, assembly);
  if (compliant) add_compliant_engine(band, index, control, assembly);
  if (control) model.control_time_scale_s = add_control_law(band, index, assembly);
  add_wind_inputs(index, assembly);

  model.mass = std::move(assembly.m);
  model.damping = std::move(assembly.d);
  model.stiffness = std::move(assembly.k);
  model.input = std::move(assembly.e);
  return model;
}

}  // namespace aeroresp::dynamics
