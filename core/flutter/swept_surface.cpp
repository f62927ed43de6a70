#include "core/flutter/swept_surface.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <numbers>
#include <utility>

#include "core/numerics/gauss_legendre.hpp"
#include "core/parameter_error.hpp"

namespace aeroresp::flutter {
namespace {

constexpr double kMaxSweepRad = 80.0 * std::numbers::pi / 180.0;

void require_surface(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

// The beam's parameters that the surface gives under other names (a job document's names).
std::string surface_path_of_beam_path(const std::string& beam_path) {
  if (beam_path == "/bending_stiffness_nm2") return "/ei_nm2";
  if (beam_path == "/torsion_stiffness_nm2") return "/gj_nm2";
  if (beam_path == "/cg_offset_semichords") return "/cg_chord_fraction";
  if (beam_path == "/mass_kg_per_m" || beam_path == "/inertia_kgm2_per_m") return beam_path;
  return "";  // length, taper and root semichord follow from the planform checked above
}

}  // namespace

void SweptSurface::validate() const {
  require_parameter(std::isfinite(semispan_m) && semispan_m > 0.0, "/semispan_m", "semispan must be positive");
  require_parameter(std::isfinite(root_chord_m) && root_chord_m > 0.0, "/root_chord_m", "root chord must be positive");
  require_parameter(std::isfinite(tip_chord_m) && tip_chord_m > 0.0, "/tip_chord_m", "tip chord must be positive");
  require_parameter(std::isfinite(sweep_rad) && std::abs(sweep_rad) < kMaxSweepRad, "/sweep_deg",
                    "sweep must be within +-80 deg");
  require_parameter(elastic_axis_chord_fraction >= 0.0 && elastic_axis_chord_fraction <= 1.0,
                    "/elastic_axis_chord_fraction", "elastic axis chord fraction must lie in [0, 1]");
  require_parameter(cg_chord_fraction >= 0.0 && cg_chord_fraction <= 1.0, "/cg_chord_fraction",
                    "c.g. chord fraction must lie in [0, 1]");
  require_parameter(reference_span_fraction >= 0.0 && reference_span_fraction <= 1.0, "/reference_span_fraction",
                    "reference span fraction must lie in [0, 1]");
  try {
    beam().validate();
  } catch (const ParameterError& e) {
    throw ParameterError(surface_path_of_beam_path(e.path()), e.what());
  }
}

double SweptSurface::elastic_axis_length_m() const { return semispan_m / std::cos(sweep_rad); }

double SweptSurface::streamwise_semichord_m(double eta) const {
  return 0.5 * root_chord_m * (1.0 - (1.0 - taper_ratio()) * eta);
}

CantileverBeam SweptSurface::beam() const {
  CantileverBeam b;
  b.length_m = elastic_axis_length_m();
  b.taper_ratio = taper_ratio();
  b.root_semichord_m = 0.5 * root_chord_m * std::cos(sweep_rad);
  b.cg_offset_semichords = cg_offset_semichords();
  b.mass_kg_per_m = mass_kg_per_m;
  b.inertia_kgm2_per_m = inertia_kgm2_per_m;
  b.bending_stiffness_nm2 = bending_stiffness_nm2;
  b.torsion_stiffness_nm2 = torsion_stiffness_nm2;
  return b;
}

SweptStripCoefficients swept_strip_coefficients(const OscillatoryCoefficients& c, double a, double tan_sweep,
                                                double k) {
  const std::complex<double> i(0.0, 1.0);
  const std::complex<double> slope = -i * tan_sweep / k;  // the factor -i tan(Lambda)/k of eqs. 27-33
  SweptStripCoefficients s;
  s.L_hh = c.lift_due_to_plunge();          // eq. 26
  s.L_halpha = c.lift_due_to_pitch(a);      // eq. 28
  s.M_alphah = c.moment_due_to_plunge(a);   // eq. 30
  s.M_alphaalpha = c.moment_due_to_pitch(a);  // eq. 32
  s.L_hh_slope = slope * s.L_hh;                                // eq. 27
  s.L_halpha_slope = slope * (s.L_halpha + i * s.L_hh / k);     // eq. 29, general form
  s.M_alphah_slope = slope * s.M_alphah;                        // eq. 31
  s.M_alphaalpha_slope = slope * (s.M_alphaalpha + i * s.M_alphah / k);  // eq. 33, general form
  return s;
}

SurfaceAerodynamics::SurfaceAerodynamics(const SweptSurface& surface, const AssumedModes& modes,
                                         const SurfaceAerodynamicsOptions& options)
    : options_(options), elastic_axis_a_(surface.elastic_axis_a()) {
  surface.validate();
  require_surface(options.quadrature_points >= 2 && options.quadrature_points <= 64, "quadrature points must be in [2, 64]");
  const int n = modes.size();
  const double cos_sweep = std::cos(surface.sweep_rad), sin_sweep = std::sin(surface.sweep_rad);
  const bool normal_strips = options.strips == StripMethod::VelocityComponent;
  tan_sweep_ = normal_strips ? std::tan(surface.sweep_rad) : 0.0;
  mach_factor_ = normal_strips ? cos_sweep : 1.0;
  // Strips normal to the elastic axis have b cos(Lambda) and span dy_Omega = l_Omega d eta;
  // streamwise strips have b and span dy = s d eta (eta = y/s = y_Omega/l_Omega).
  const double chord_factor = normal_strips ? cos_sweep : 1.0;
  const double span = normal_strips ? surface.elastic_axis_length_m() : surface.semispan_m;
  const double b_ref = surface.reference_semichord_m();

  const auto zero = [n] { return Eigen::MatrixXd::Zero(n, n).eval(); };
  const auto new_station = [&](double k_scale) {
    Station s;
    s.k_scale = k_scale;
    s.hh = s.hh_slope = s.halpha = s.halpha_slope = zero();
    s.alphah = s.alphah_slope = s.alphaalpha = s.alphaalpha_slope = zero();
    return s;
  };
  // Adds weight * (mode products at eta) with strip semichord b to station s.
  const auto accumulate = [&](Station& s, double eta, double weight, double b) {
    Eigen::VectorXd h(n), h_slope(n), alpha(n), alpha_slope(n);
    for (int j = 0; j < n; ++j) {
      const ModeSample m = modes.sample(j, eta);
      if (normal_strips) {
        h(j) = m.plunge;
        h_slope(j) = m.plunge_slope;
        alpha(j) = m.twist;
        alpha_slope(j) = m.twist_rate;
      } else {
        // A streamwise strip at the elastic axis plunges by H and pitches by dw/dx.
        h(j) = m.plunge;
        alpha(j) = m.twist * cos_sweep + m.plunge_slope * sin_sweep;
        h_slope(j) = alpha_slope(j) = 0.0;
      }
    }
    const double b2 = b * b, b3 = b2 * b, b4 = b3 * b, b5 = b4 * b;
    s.hh += weight * b2 * h * h.transpose();
    s.halpha += weight * b3 * h * alpha.transpose();
    s.alphah += weight * b3 * alpha * h.transpose();
    s.alphaalpha += weight * b4 * alpha * alpha.transpose();
    if (normal_strips) {
      s.hh_slope += weight * b3 * h * h_slope.transpose();
      s.halpha_slope += weight * b4 * h * alpha_slope.transpose();
      s.alphah_slope += weight * b4 * alpha * h_slope.transpose();
      s.alphaalpha_slope += weight * b5 * alpha * alpha_slope.transpose();
    }
  };

  const auto& rule = numerics::gauss_legendre(static_cast<std::size_t>(options.quadrature_points));
  if (options.chord == AerodynamicChord::Reference) {
    Station s = new_station(1.0);
    for (std::size_t g = 0; g < rule.nodes.size(); ++g) {
      accumulate(s, 0.5 * (1.0 + rule.nodes[g]), 0.5 * rule.weights[g] * span, b_ref * chord_factor);
    }
    stations_.push_back(std::move(s));
  } else {
    for (std::size_t g = 0; g < rule.nodes.size(); ++g) {
      const double eta = 0.5 * (1.0 + rule.nodes[g]);
      const double b_local = surface.streamwise_semichord_m(eta);
      Station s = new_station(b_local / b_ref);
      accumulate(s, eta, 0.5 * rule.weights[g] * span, b_local * chord_factor);
      stations_.push_back(std::move(s));
    }
  }
}

Eigen::MatrixXcd SurfaceAerodynamics::operator()(double reduced_frequency_k, double mach) const {
  const double section_mach_number = section_mach(mach);
  const int n = static_cast<int>(stations_.front().hh.rows());
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(n, n);
  for (const Station& s : stations_) {
    const double k = reduced_frequency_k * s.k_scale;
    const OscillatoryCoefficients c = oscillatory_coefficients(options_.theory, k, section_mach_number, options_.section);
    const SweptStripCoefficients w = swept_strip_coefficients(c, elastic_axis_a_, tan_sweep_, k);
    a += w.L_hh * s.hh + w.L_halpha * s.halpha + w.M_alphah * s.alphah + w.M_alphaalpha * s.alphaalpha;
    if (tan_sweep_ != 0.0) {
      a += w.L_hh_slope * s.hh_slope + w.L_halpha_slope * s.halpha_slope + w.M_alphah_slope * s.alphah_slope +
           w.M_alphaalpha_slope * s.alphaalpha_slope;
    }
  }
  return a;
}

FlutterModel swept_surface_model(const SweptSurface& surface, const AssumedModes& modes, const Eigen::MatrixXd& stiffness,
                                 const Eigen::VectorXd& structural_damping_g, double reference_frequency_rad_s,
                                 const SurfaceAerodynamicsOptions& options) {
  auto aerodynamics = std::make_shared<const SurfaceAerodynamics>(surface, modes, options);
  return surface_flutter_model(surface, modes, stiffness, structural_damping_g, reference_frequency_rad_s,
                               [aerodynamics](double k, double mach) { return (*aerodynamics)(k, mach); });
}

FlutterModel surface_flutter_model(const SweptSurface& surface, const AssumedModes& modes, const Eigen::MatrixXd& stiffness,
                                   const Eigen::VectorXd& structural_damping_g, double reference_frequency_rad_s,
                                   std::function<Eigen::MatrixXcd(double reduced_frequency, double mach)> aerodynamic_matrix) {
  FlutterModel model;
  model.mass = generalized_mass(surface.beam(), modes);
  model.stiffness = stiffness;
  model.structural_damping_g = structural_damping_g;
  model.reference_semichord_m = surface.reference_semichord_m();
  model.reference_frequency_rad_s = reference_frequency_rad_s;
  model.aerodynamic_matrix = std::move(aerodynamic_matrix);
  for (const AssumedMode& m : modes.modes()) model.coordinate_names.push_back(m.name());
  model.validate();
  return model;
}

}  // namespace aeroresp::flutter
