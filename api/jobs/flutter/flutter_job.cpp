#include "api/jobs/flutter/flutter_job.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>
#include <numbers>

#include "api/inputs/field_reader.hpp"
#include "api/jobs/job_cost.hpp"
#include "api/jobs/result_json.hpp"
#include "api/validation/problem.hpp"
#include "api/validation/problem_types.hpp"
#include "api/jobs/result_warnings.hpp"
#include "api/inputs/surface_catalog.hpp"
#include "api/jobs/job_kinds.hpp"
#include "api/jobs/flutter/flutter_plots.hpp"
#include "api/jobs/flutter/flutter_tables.hpp"
#include "core/flutter/assumed_modes.hpp"
#include "core/flutter/flutter_solution.hpp"
#include "core/unsteady_aero/lifting_surface_aerodynamics.hpp"
#include "core/lifting_surface/mach_box_grid.hpp"
#include "core/flutter/pk_method.hpp"
#include "core/flutter/solution_diagnostics.hpp"
#include "core/flutter/structure_fit.hpp"
#include "core/flutter/swept_surface.hpp"
#include "core/unsteady_aero/tabulated_aerodynamics.hpp"
#include "core/flutter/typical_section.hpp"
#include "core/flutter/vg_method.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;
namespace fl = flutter;

// A finite number at j[key] (the schema has checked the type), or `fallback` when absent.
fl::AerodynamicTheory parse_theory(const json& job) {
  const std::string name = job.value("aerodynamics", std::string("theodorsen"));
  if (name == "supersonic") return fl::AerodynamicTheory::Supersonic;
  if (name == "piston") return fl::AerodynamicTheory::PistonFirstOrder;
  if (name == "piston_second_order") return fl::AerodynamicTheory::PistonSecondOrder;
  return fl::AerodynamicTheory::Theodorsen;
}

// "aerodynamics": "lifting_surface": the Mach box lifting surface over the whole planform
// instead of 2-D strips (docs/physics/lifting-surface.md), with this many boxes per semispan.
struct LiftingSurfaceChoice {
  bool enabled = false;
  int spanwise_boxes = 16;
  bool thickness = false;  // "thickness": true, local piston theory on the Mach box pressures
};

constexpr double kLiftingSurfaceTableTopK = 4.0;
// The lifting_surface kind's cap on the Mach box grid (api/jobs/lifting_surface): the march costs
// about (boxes) x (boxes in a Mach cone) per reduced frequency, and the grid grows as Mach -> 1.
constexpr long long kMaxFlutterMachBoxes = 40000;

LiftingSurfaceChoice parse_lifting_surface(const json& job) {
  LiftingSurfaceChoice c;
  c.enabled = job.value("aerodynamics", std::string()) == "lifting_surface";
  c.spanwise_boxes = job.value("lifting_surface_boxes", 16);
  c.thickness = job.value("thickness", false);
  if (c.thickness && !c.enabled) {
    invalid_value("/thickness", "the thickness correction is for aerodynamics lifting_surface (the strips have piston_second_order)");
  }
  return c;
}

// A model ready to solve, with what the result needs to say about it.
struct PreparedModel {
  fl::FlutterModel model;
  json structure;  // the result's "structure": still-air modes, their identities, the fit
  bool dimensional = false;  // surfaces: speeds in m/s and frequencies in Hz
  double density_kg_m3 = 1.225;
  double mach_factor = 1.0;  // section Mach / flight Mach (cos Lambda for normal strips)
  json summary;
  std::optional<fl::TrapezoidalPlanform> planform;  // the lifting surface's
};

// ---- typical section ----------------------------------------------------------------------

// The section's rules are TypicalSection::validate's (core); here only what the JSON form adds:
// the radii of gyration are given as r, the core takes r^2.
PreparedModel prepare_typical_section(const json& ts_json, const std::string& p, fl::AerodynamicTheory theory,
                                      double thickness_ratio) {
  const FieldReader ts(ts_json, p);
  fl::TypicalSection s;
  s.elastic_axis_a = ts.number("a");
  s.center_of_gravity_x_alpha = ts.number("x_alpha");
  const double r_alpha = ts.number("r_alpha");
  s.mass_ratio_mu = ts.number("mu");
  s.frequency_ratio_sigma = ts.number("sigma");
  s.structural_damping_g = ts.number_or("g", 0.0);
  require_positive(r_alpha, ts.at("r_alpha"), "the radius of gyration r_alpha");
  s.radius_of_gyration_squared = r_alpha * r_alpha;
  if (ts.has("flap")) {
    const FieldReader f = ts.object("flap");
    if (!f.value().is_object()) invalid_value(f.pointer(), "flap must be an object {c, x_beta, r_beta, frequency_ratio}");
    fl::TrailingEdgeFlap flap;
    flap.hinge_c = f.number("c");
    flap.static_moment_x_beta = f.number_or("x_beta", 0.0);
    const double r_beta = f.number("r_beta");
    flap.frequency_ratio = f.number("frequency_ratio");
    require_positive(r_beta, f.at("r_beta"), "the flap's radius of gyration about its hinge r_beta");
    flap.radius_of_gyration_squared = r_beta * r_beta;
    s.flap = flap;
  }
  // Unit b and omega_alpha: speeds come out as U/(b omega_alpha), frequencies as omega/omega_alpha.
  s.semichord_m = 1.0;
  s.pitch_frequency_rad_s = 1.0;
  s.theory = theory;
  s.section.thickness_ratio = thickness_ratio;
  with_parameter_pointer(p, [&] { s.validate(); });
  PreparedModel prepared;
  prepared.model = fl::typical_section_model(s);
  prepared.density_kg_m3 = s.density_kg_m3;
  prepared.summary = {{"type", "typical_section"}, {"coordinates", prepared.model.coordinate_names}};
  // Still-air modes in omega/omega_alpha (the section is dimensionless: no Hz).
  const std::vector<fl::StillAirMode> still = fl::still_air_modes(prepared.model.mass, prepared.model.stiffness);
  json ratios = json::array(), identity = json::array();
  for (const fl::StillAirMode& m : still) {
    ratios.push_back(m.frequency_hz * 2.0 * std::numbers::pi);
    identity.push_back(prepared.model.coordinate_names.at(static_cast<std::size_t>(m.dominant_coordinate)));
  }
  prepared.structure = {{"configuration", "typical_section"}, {"coupled_frequencies_hz", nullptr},
                        {"coupled_frequency_ratios", std::move(ratios)}, {"mode_identity", std::move(identity)},
                        {"fit", nullptr},
                        {"reason", "the typical section is dimensionless: its still-air frequencies are omega/omega_alpha "
                                   "(coupled_frequency_ratios), and it has no measured modes to fit"}};
  return prepared;
}

// ---- swept surface ------------------------------------------------------------------------

fl::ChordPowerLaw power_law(const json& s, const std::string& p, const char* value_key, const char* exponent_key) {
  fl::ChordPowerLaw law;
  law.root = FieldReader(s, p).number_or(value_key, 0.0);
  if (s.contains("taper_exponents")) law.exponent = FieldReader(s.at("taper_exponents"), append_json_pointer(p, "taper_exponents")).number_or(exponent_key, 0.0);
  return law;
}

fl::ShapeFamily parse_shapes(const std::string& name) {
  if (name == "power_series") return fl::ShapeFamily::PowerSeries;
  if (name == "seed_polynomials") return fl::ShapeFamily::SeedPolynomials;
  return fl::ShapeFamily::BeamEigenfunctions;
}

std::vector<double> numbers_at(const json& j, const char* key) {
  std::vector<double> out;
  if (j.contains(key)) {
    for (const json& x : j.at(key)) out.push_back(x.get<double>());
  }
  return out;
}

// The planform, mass, inertia and stiffness laws of a swept surface, checked by SweptSurface::validate.
fl::SweptSurface parse_swept_surface(const json& s, const std::string& p) {
  fl::SweptSurface surface;
  surface.semispan_m = s.at("semispan_m").get<double>();
  surface.root_chord_m = s.at("root_chord_m").get<double>();
  surface.tip_chord_m = s.at("tip_chord_m").get<double>();
  surface.sweep_rad = s.at("sweep_deg").get<double>() * std::numbers::pi / 180.0;
  surface.elastic_axis_chord_fraction = s.at("elastic_axis_chord_fraction").get<double>();
  surface.cg_chord_fraction = s.at("cg_chord_fraction").get<double>();
  surface.mass_kg_per_m = power_law(s, p, "mass_kg_per_m", "mass");
  surface.inertia_kgm2_per_m = power_law(s, p, "inertia_kgm2_per_m", "inertia");
  surface.bending_stiffness_nm2 = power_law(s, p, "ei_nm2", "ei");
  surface.torsion_stiffness_nm2 = power_law(s, p, "gj_nm2", "gj");
  surface.reference_span_fraction = FieldReader(s, p).number_or("reference_span_fraction", 0.75);
  with_parameter_pointer(p, [&] { surface.validate(); });  // every rule of the surface and its beam
  return surface;
}

fl::ModeSelection parse_mode_selection(const json& s, const std::string& p) {
  const json modes_json = s.value("modes", json::object());
  fl::ModeSelection selection;
  selection.bending = modes_json.value("bending", 1);
  selection.torsion = modes_json.value("torsion", 1);
  selection.pitch = modes_json.value("pitch", false);
  selection.shapes = parse_shapes(modes_json.value("shapes", std::string("beam_eigenfunctions")));
  const int max_bending = selection.shapes == fl::ShapeFamily::SeedPolynomials ? 2 : 4;
  const int max_torsion = selection.shapes == fl::ShapeFamily::SeedPolynomials ? 1 : 4;
  if (selection.bending > max_bending) invalid_value(append_json_pointer(append_json_pointer(p, "modes"), "bending"), "at most " + std::to_string(max_bending) + " bending modes");
  if (selection.torsion > max_torsion) invalid_value(append_json_pointer(append_json_pointer(p, "modes"), "torsion"), "at most " + std::to_string(max_torsion) + " torsion modes");
  if (selection.bending + selection.torsion + (selection.pitch ? 1 : 0) == 0) invalid_value(append_json_pointer(p, "modes"), "at least one mode is needed");
  return selection;
}

// The assumed modes (with the rigid pitch about its root axis when selected) and their
// generalized mass.
struct SurfaceModes {
  fl::AssumedModes modes;
  Eigen::MatrixXd mass;
  std::optional<fl::RigidPitch> pitch;
  int pitch_index = -1;
};

SurfaceModes surface_modes(const json& s, const std::string& p, const fl::SweptSurface& surface,
                           const fl::CantileverBeam& beam, const fl::ModeSelection& selection) {
  const std::string pitch_p = append_json_pointer(p, "pitch");
  const json pitch_json = s.value("pitch", json::object());
  std::optional<fl::RigidPitch> pitch;
  if (selection.pitch) {
    if (!s.contains("pitch")) invalid_value(p, "a pitch mode needs \"pitch\": {\"axis_offset_m\": ...}");
    pitch = fl::RigidPitch{surface.sweep_rad, pitch_json.at("axis_offset_m").get<double>(), 0.0,
                           FieldReader(pitch_json, pitch_p).number_or("stiffness_nm_per_rad", 0.0)};
  }
  fl::AssumedModes modes(surface.elastic_axis_length_m(), selection, pitch);
  Eigen::MatrixXd mass = fl::generalized_mass(beam, modes);
  const int pitch_index = modes.index_of(fl::ModeKind::RigidPitch, 1);
  if (pitch_index >= 0 && pitch_json.contains("inertia_kgm2")) {
    // The measured total (surface and root fitting, seed Table 3) replaces the surface's own.
    const double total = pitch_json.at("inertia_kgm2").get<double>();
    if (!(total >= mass(pitch_index, pitch_index))) {
      invalid_value(append_json_pointer(pitch_p, "inertia_kgm2"), "pitch inertia_kgm2 (" + std::to_string(total) + ") is less than the surface's own pitch inertia " +
                  std::to_string(mass(pitch_index, pitch_index)) + " kg m^2");
    }
    pitch->added_inertia_kgm2 = total - mass(pitch_index, pitch_index);
    modes = fl::AssumedModes(surface.elastic_axis_length_m(), selection, pitch);
    mass = fl::generalized_mass(beam, modes);
  }
  return {std::move(modes), std::move(mass), pitch, pitch_index};
}

// The stiffness matrix: from the uncoupled frequencies when given, else Rayleigh-Ritz on the
// stiffness laws; and which of the two it came from.
std::pair<Eigen::MatrixXd, std::string> surface_stiffness(const json& s, const std::string& p,
                                                          const fl::SweptSurface& surface,
                                                          const fl::ModeSelection& selection,
                                                          const SurfaceModes& sm) {
  const fl::AssumedModes& modes = sm.modes;
  const Eigen::MatrixXd& mass = sm.mass;
  const int pitch_index = sm.pitch_index;
  const std::optional<fl::RigidPitch>& pitch = sm.pitch;
  const std::string pitch_p = append_json_pointer(p, "pitch");
  const fl::CantileverBeam beam = surface.beam();
  Eigen::MatrixXd stiffness;
  std::string stiffness_source;
  if (s.contains("frequencies_hz")) {
    const json& f = s.at("frequencies_hz");
    const std::string fp = append_json_pointer(p, "frequencies_hz");
    const std::vector<double> bending = numbers_at(f, "bending"), torsion = numbers_at(f, "torsion");
    Eigen::VectorXd omega(modes.size());
    for (int i = 0; i < modes.size(); ++i) {
      const fl::AssumedMode& m = modes.modes()[i];
      double hz = 0.0;
      if (m.kind == fl::ModeKind::Bending) {
        if (static_cast<int>(bending.size()) < m.index) invalid_value(append_json_pointer(fp, "bending"), "one bending frequency per bending mode is needed");
        hz = bending[m.index - 1];
        require_positive(hz, append_json_pointer(append_json_pointer(fp, "bending"), std::to_string(m.index - 1)), "a bending frequency");
      } else if (m.kind == fl::ModeKind::Torsion) {
        if (static_cast<int>(torsion.size()) < m.index) invalid_value(append_json_pointer(fp, "torsion"), "one torsion frequency per torsion mode is needed");
        hz = torsion[m.index - 1];
        require_positive(hz, append_json_pointer(append_json_pointer(fp, "torsion"), std::to_string(m.index - 1)), "a torsion frequency");
      } else {
        if (!f.contains("pitch")) invalid_value(fp, "the pitch mode needs frequencies_hz.pitch");
        hz = f.at("pitch").get<double>();
        require_positive(hz, append_json_pointer(fp, "pitch"), "the pitch frequency");
      }
      omega(i) = (2.0 * std::numbers::pi) * hz;
    }
    stiffness = fl::stiffness_from_uncoupled_frequencies(mass, omega);
    stiffness_source = "uncoupled_frequencies";
  } else {
    if (selection.bending > 0) require_positive(surface.bending_stiffness_nm2.root, append_json_pointer(p, "ei_nm2"), "ei_nm2 (or give frequencies_hz)");
    if (selection.torsion > 0) require_positive(surface.torsion_stiffness_nm2.root, append_json_pointer(p, "gj_nm2"), "gj_nm2 (or give frequencies_hz)");
    if (pitch_index >= 0) require_positive(pitch->spring_nm_per_rad, append_json_pointer(pitch_p, "stiffness_nm_per_rad"), "the pitch spring (or give frequencies_hz)");
    stiffness = fl::rayleigh_ritz_stiffness(beam, modes);
    stiffness_source = "rayleigh_ritz";
  }
  return {std::move(stiffness), std::move(stiffness_source)};
}

// Structural damping g per mode: one number for all, or one per mode.
Eigen::VectorXd structural_damping(const json& s, const std::string& p, int mode_count) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(mode_count);
  if (s.contains("g")) {
    const json& gj = s.at("g");
    if (gj.is_number()) {
      g.setConstant(gj.get<double>());
      if (!(g(0) >= 0.0)) invalid_value(append_json_pointer(p, "g"), "structural damping g must be >= 0");
    } else {
      if (static_cast<int>(gj.size()) != mode_count) invalid_value(append_json_pointer(p, "g"), "g needs one value per mode (" + std::to_string(mode_count) + ")");
      for (int i = 0; i < mode_count; ++i) {
        g(i) = gj.at(i).get<double>();
        if (!(g(i) >= 0.0)) invalid_value(append_json_pointer(append_json_pointer(p, "g"), std::to_string(i)), "structural damping g must be >= 0");
      }
    }
  }
  return g;
}

fl::SurfaceAerodynamicsOptions surface_aerodynamics(const json& s, const std::string& p, fl::AerodynamicTheory theory) {
  fl::SurfaceAerodynamicsOptions options;
  options.theory = theory;
  options.section.thickness_ratio = FieldReader(s, p).number_or("thickness_ratio", 0.0);
  options.strips = s.value("strips", std::string("normal_to_elastic_axis")) == "streamwise"
                       ? fl::StripMethod::StripTheory
                       : fl::StripMethod::VelocityComponent;
  options.chord = s.value("aero_chord", std::string("reference")) == "local" ? fl::AerodynamicChord::Local
                                                                               : fl::AerodynamicChord::Reference;
  return options;
}


// ---- structure tuned to vibration tests (core/flutter/structure_fit.hpp) ------------------

std::vector<fl::MeasuredMode> parse_measured_list(const json& s, const std::string& p, const char* key) {
  std::vector<fl::MeasuredMode> out;
  if (!s.contains("measured_modes") || !s.at("measured_modes").contains(key)) return out;
  const std::string lp = append_json_pointer(append_json_pointer(p, "measured_modes"), key);
  const json& list = s.at("measured_modes").at(key);
  if (!list.is_array()) invalid_value(lp, "measured modes must be an array of {identity, frequency_hz}");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const FieldReader m(list.at(i), append_json_pointer(lp, std::to_string(i)));
    if (!m.value().is_object()) invalid_value(m.pointer(), "a measured mode is an object {identity, frequency_hz}");
    const auto identity = fl::mode_identity_from_name(m.text("identity"));
    if (!identity) invalid_value(m.at("identity"), "identity must be first_bending, second_bending, torsion or pitch");
    fl::MeasuredMode mode{*identity, m.number("frequency_hz"), m.flag_or("fit", true)};
    require_positive(mode.frequency_hz, m.at("frequency_hz"), "a measured frequency");
    out.push_back(mode);
  }
  return out;
}

// An n x n matrix given as rows (inline generalized matrices), checked square and finite.
Eigen::MatrixXd parse_matrix(const json& s, const std::string& p, const char* key, int n) {
  const std::string mp = append_json_pointer(p, key);
  const json& rows = s.at(key);
  if (!rows.is_array() || static_cast<int>(rows.size()) != n) {
    invalid_value(mp, std::string(key) + " needs " + std::to_string(n) + " rows (one per mode)");
  }
  Eigen::MatrixXd m(n, n);
  for (int i = 0; i < n; ++i) {
    const json& row = rows.at(static_cast<std::size_t>(i));
    const std::string rp = append_json_pointer(mp, std::to_string(i));
    if (!row.is_array() || static_cast<int>(row.size()) != n) invalid_value(rp, "each row needs " + std::to_string(n) + " numbers");
    for (int j = 0; j < n; ++j) {
      const json& x = row.at(static_cast<std::size_t>(j));
      if (!x.is_number() || !std::isfinite(x.get<double>())) invalid_value(append_json_pointer(rp, std::to_string(j)), "a finite number is needed");
      m(i, j) = x.get<double>();
    }
  }
  if (!(m - m.transpose()).isZero(1e-9 * std::max(1.0, m.cwiseAbs().maxCoeff()))) invalid_value(mp, std::string(key) + " must be symmetric");
  return m;
}

json energy_fractions_json(const Eigen::VectorXd& fractions, const std::vector<fl::AssumedMode>& coordinates) {
  json out = json::object();
  for (std::size_t i = 0; i < coordinates.size() && static_cast<Eigen::Index>(i) < fractions.size(); ++i) {
    out[coordinates[i].name()] = fractions(static_cast<Eigen::Index>(i));
  }
  return out;
}

const char* configuration_name(fl::TestConfiguration c) {
  return c == fl::TestConfiguration::Locked ? "locked" : "pitched";
}

json fitted_modes_json(const std::vector<fl::FittedMode>& modes, const fl::TunableStructure& t) {
  json out = json::array();
  for (const fl::FittedMode& m : modes) {
    json entry = {{"configuration", configuration_name(m.configuration)},
                  {"identity", fl::mode_identity_name(m.measured.identity)},
                  {"measured_hz", m.measured.frequency_hz},
                  {"fitted", m.measured.fitted}};
    if (m.computed_mode < 0) {
      entry["computed_hz"] = nullptr;
      entry["residual"] = nullptr;
      entry["reason"] = std::string("the model has no ") + fl::mode_identity_name(m.measured.identity) + " coordinate (modes)";
    } else {
      entry["computed_hz"] = m.computed_hz;
      entry["residual"] = m.residual;
      entry["mode"] = m.computed_mode + 1;
      entry["computed_identity"] = m.computed_identity;
      entry["energy_fractions"] = energy_fractions_json(m.energy_fractions, t.coordinates_of(m.configuration));
    }
    out.push_back(std::move(entry));
  }
  return out;
}

const char* fit_parameter_unit(const fl::FitParameter& p, const fl::TunableStructure& t) {
  switch (p.kind) {
    case fl::FitParameterKind::Stiffness:
      return t.coordinates.at(static_cast<std::size_t>(p.coordinate)).kind == fl::ModeKind::Bending ? "N/m (per m of tip deflection)" : "N m/rad";
    case fl::FitParameterKind::PitchInertiaShare: return "1";
    case fl::FitParameterKind::RootBendingFlexibility: return "rad/(N m)";
  }
  return "";
}

// The tuned structure: App. I's model (`start`) fitted to the declared measured modes, or only
// compared with them when "fit": false. Returns the structure to use and the result's "fit".
std::pair<fl::TunableStructure, json> tune_structure(const json& s, const std::string& p, const fl::TunableStructure& start) {
  const std::vector<fl::MeasuredMode> locked = parse_measured_list(s, p, "locked");
  const std::vector<fl::MeasuredMode> pitched = parse_measured_list(s, p, "pitched");
  if (locked.empty() && pitched.empty()) return {start, nullptr};
  const bool fit = FieldReader(s, p).flag_or("fit", true);
  try {
    if (!fit) {
      const std::vector<fl::FittedMode> modes = fl::compare_modes(start, locked, pitched);
      return {start, json{{"fitted", false}, {"parameters", json::array()}, {"modes", fitted_modes_json(modes, start)}}};
    }
    const std::vector<fl::FitParameter> parameters = fl::default_fit_parameters(start, locked, pitched);
    const fl::StructureFit result = fl::fit_structure(start, parameters, locked, pitched);
    json params = json::array();
    for (std::size_t i = 0; i < parameters.size(); ++i) {
      const fl::FitParameter& q = parameters[i];
      json entry = {{"name", q.name(start)}, {"value", result.values[i]}, {"unit", fit_parameter_unit(q, start)}};
      if (q.kind == fl::FitParameterKind::Stiffness) {
        const auto c = static_cast<Eigen::Index>(q.coordinate);
        entry["start"] = start.stiffness(c);
        // The equivalent uncoupled frequency sqrt(K_jj / M_jj) (App. I's convention).
        entry["uncoupled_frequency_hz"] = std::sqrt(result.values[i] / start.surface_mass(c, c)) / (2.0 * std::numbers::pi);
      } else if (q.kind == fl::FitParameterKind::PitchInertiaShare) {
        entry["start"] = start.pitch_inertia_share;
        entry["fitting_inertia_kgm2"] = result.values[i] * start.fitting_inertia_kgm2;
      } else {
        entry["start"] = start.root_bending_flexibility_rad_per_nm;
      }
      params.push_back(std::move(entry));
    }
    return {result.structure, json{{"fitted", true}, {"parameters", std::move(params)}, {"iterations", result.iterations},
                                   {"modes", fitted_modes_json(result.modes, result.structure)}}};
  } catch (const ParameterError& e) {
    rethrow_parameter_error(e, p);
  } catch (const std::invalid_argument& e) {
    invalid_value(append_json_pointer(p, "measured_modes"), e.what());
  }
  return {start, nullptr};
}

// The still-air modes of the structure the flutter solution uses.
json still_air_json(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& stiffness, const std::vector<fl::AssumedMode>& coordinates,
                    const char* configuration, json fit) {
  const std::vector<fl::StillAirMode> modes = fl::still_air_modes(mass, stiffness);
  json frequencies = json::array(), fractions = json::array();
  for (const fl::StillAirMode& m : modes) {
    frequencies.push_back(m.frequency_hz);
    fractions.push_back(energy_fractions_json(m.energy_fractions, coordinates));
  }
  json out = {{"configuration", configuration},
              {"coupled_frequencies_hz", std::move(frequencies)},
              {"mode_identity", fl::mode_identities(modes, coordinates)},
              {"energy_fractions", std::move(fractions)},
              {"fit", fit}};
  if (fit.is_null()) out["reason"] = "no measured_modes declared: the structure is not fitted";
  return out;
}

// App. I's structure of the surface before tuning: its coordinates, mass and stiffness, and the
// pitch mode's fitting inertia with its share and the root's bending flexibility.
fl::TunableStructure app1_structure(const json& s, const std::string& p, const fl::SweptSurface& surface,
                                    const SurfaceModes& sm, const Eigen::MatrixXd& app1_stiffness) {
  fl::TunableStructure start;
  start.coordinates = sm.modes.modes();
  start.pitch_index = sm.pitch_index;
  start.elastic_axis_length_m = surface.elastic_axis_length_m();
  start.surface_mass = sm.mass;
  if (sm.pitch_index >= 0) {
    start.fitting_inertia_kgm2 = sm.pitch->added_inertia_kgm2;
    start.surface_mass(sm.pitch_index, sm.pitch_index) -= start.fitting_inertia_kgm2;
    // FieldReader keeps a reference: the member (or an empty object) must outlive it.
    const json pitch_member = s.value("pitch", json::object());
    const FieldReader pitch(pitch_member, append_json_pointer(p, "pitch"));
    start.pitch_inertia_share = pitch.number_or("fitting_inertia_share", 1.0);
    if (!(start.pitch_inertia_share >= 0.0 && start.pitch_inertia_share <= 1.0)) {
      invalid_value(pitch.at("fitting_inertia_share"), "the root fitting's share of the pitch inertia must lie in [0, 1]");
    }
    start.root_bending_flexibility_rad_per_nm = pitch.number_or("root_bending_flexibility_rad_per_nm", 0.0);
    if (!(start.root_bending_flexibility_rad_per_nm >= 0.0)) {
      invalid_value(pitch.at("root_bending_flexibility_rad_per_nm"), "the root bending flexibility must be >= 0");
    }
  }
  start.stiffness = app1_stiffness.diagonal();
  if (!app1_stiffness.isDiagonal()) start.full_stiffness = app1_stiffness;
  return start;
}

// generalized_mass and generalized_stiffness given inline replace App. I's (true when given).
bool apply_given_matrices(const json& s, const std::string& p, std::size_t mode_count, fl::TunableStructure& start) {
  if (!s.contains("generalized_mass") && !s.contains("generalized_stiffness")) return false;
  if (!s.contains("generalized_mass") || !s.contains("generalized_stiffness")) {
    invalid_value(append_json_pointer(p, s.contains("generalized_mass") ? "generalized_stiffness" : "generalized_mass"),
                  "generalized_mass and generalized_stiffness are given together");
  }
  start.surface_mass = parse_matrix(s, p, "generalized_mass", mode_count);
  start.full_stiffness = parse_matrix(s, p, "generalized_stiffness", mode_count);
  start.stiffness = start.full_stiffness.diagonal();
  start.fitting_inertia_kgm2 = 0.0;
  start.root_bending_flexibility_rad_per_nm = 0.0;
  if (Eigen::LLT<Eigen::MatrixXd>(start.surface_mass).info() != Eigen::Success) {
    invalid_value(append_json_pointer(p, "generalized_mass"), "generalized_mass must be positive definite");
  }
  return true;
}

// The seed normalizes by the first torsion frequency omega_alpha1; without torsion, by the
// lowest natural frequency (`natural`, ascending).
double surface_reference_frequency(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& stiffness,
                                   const fl::AssumedModes& modes, const Eigen::VectorXd& natural, const std::string& p) {
  const int torsion1 = modes.index_of(fl::ModeKind::Torsion, 1);
  double omega_ref = torsion1 >= 0 ? std::sqrt(stiffness(torsion1, torsion1) / mass(torsion1, torsion1)) : 0.0;
  for (int i = 0; i < natural.size() && !(omega_ref > 0.0); ++i) omega_ref = natural(i);
  if (!(omega_ref > 0.0)) invalid_value(p, "the surface has no stiffness: every natural frequency is zero");
  return omega_ref;
}

// The surface's flutter model under strip theory or the Mach box lifting surface.
fl::FlutterModel surface_flutter_model(const fl::SweptSurface& surface, const fl::AssumedModes& modes,
                                       const Eigen::MatrixXd& stiffness, const Eigen::VectorXd& g, double omega_ref,
                                       const fl::SurfaceAerodynamicsOptions& options,
                                       const LiftingSurfaceChoice& lifting_surface, const std::string& p) {
  if (!lifting_surface.enabled) return fl::swept_surface_model(surface, modes, stiffness, g, omega_ref, options);
  fl::LiftingSurfaceOptions ls;
  ls.spanwise_boxes = lifting_surface.spanwise_boxes;
  if (lifting_surface.thickness) {
    if (!(options.section.thickness_ratio > 0.0)) {
      invalid_value("/thickness", "the thickness correction needs the surface's thickness_ratio (> 0)");
    }
    if (!(options.section.thickness_ratio < 0.5)) invalid_value(append_json_pointer(p, "thickness_ratio"), "thickness_ratio must be below 0.5");
    ls.thickness.thickness_ratio = options.section.thickness_ratio;
  }
  return fl::lifting_surface_flutter_model(surface, modes, stiffness, g, omega_ref, ls);
}

PreparedModel prepare_swept_surface(const json& s, const std::string& p, fl::AerodynamicTheory theory,
                                    double density_kg_m3, const std::string& density_pointer,
                                    const LiftingSurfaceChoice& lifting_surface) {
  const fl::SweptSurface surface = parse_swept_surface(s, p);
  // FlightCondition::validate's density rule now, before the model that needs the density is built
  // (Mach 0 passes its Mach rule; the job's Mach numbers are checked with the speeds).
  try {
    fl::FlightCondition{density_kg_m3, 0.0}.validate();
  } catch (const ParameterError& e) {
    invalid_value(density_pointer, e.what());
  }
  const fl::ModeSelection selection = parse_mode_selection(s, p);
  const SurfaceModes sm = surface_modes(s, p, surface, surface.beam(), selection);
  const fl::AssumedModes& modes = sm.modes;
  auto [app1_stiffness, stiffness_source] = surface_stiffness(s, p, surface, selection, sm);

  // App. I's structure, then tuned to the declared vibration tests (or given directly).
  fl::TunableStructure start = app1_structure(s, p, surface, sm, app1_stiffness);
  if (apply_given_matrices(s, p, modes.size(), start)) stiffness_source = "given";
  auto [tuned, fit_json] = tune_structure(s, p, start);
  const fl::TestConfiguration configuration = sm.pitch_index >= 0 ? fl::TestConfiguration::Pitched : fl::TestConfiguration::Locked;
  const Eigen::MatrixXd mass = tuned.mass(configuration);
  const Eigen::MatrixXd stiffness = tuned.stiffness_matrix(configuration);
  if (!fit_json.is_null() && fit_json.at("fitted").get<bool>()) stiffness_source = "fitted_to_measured_modes";
  const Eigen::VectorXd g = structural_damping(s, p, modes.size());
  const fl::SurfaceAerodynamicsOptions options = surface_aerodynamics(s, p, theory);
  const Eigen::VectorXd natural = fl::natural_frequencies_rad_s(mass, stiffness);
  const double omega_ref = surface_reference_frequency(mass, stiffness, modes, natural, p);

  PreparedModel prepared;
  if (lifting_surface.enabled) prepared.planform = fl::planform_of(surface);
  prepared.model = surface_flutter_model(surface, modes, stiffness, g, omega_ref, options, lifting_surface, p);
  // The generalized mass of the tuned structure (the share of the fitting's pitch inertia; the
  // inline matrix) replaces the one the model builders compute from the surface.
  prepared.model.mass = mass;
  prepared.model.validate();
  prepared.structure = still_air_json(mass, stiffness, modes.modes(), configuration_name(configuration), std::move(fit_json));
  prepared.dimensional = true;
  prepared.density_kg_m3 = density_kg_m3;
  prepared.mach_factor = options.strips == fl::StripMethod::VelocityComponent && !lifting_surface.enabled
                             ? std::cos(surface.sweep_rad)
                             : 1.0;
  json natural_hz = json::array();
  for (int i = 0; i < natural.size(); ++i) natural_hz.push_back(natural(i) / (2.0 * std::numbers::pi));
  prepared.summary = {{"type", "swept_surface"},
                      {"stiffness", stiffness_source},
                      {"coordinates", prepared.model.coordinate_names},
                      {"natural_frequencies_hz", natural_hz},
                      {"reference_semichord_m", surface.reference_semichord_m()},
                      {"reference_frequency_hz", omega_ref / (2.0 * std::numbers::pi)},
                      {"elastic_axis_length_m", surface.elastic_axis_length_m()},
                      {"generalized_mass", matrix_rows_json(mass)}};
  return prepared;
}

// ---- solving and encoding -------------------------------------------------------------------

using fl::SpeedRange;

// The range's rules are SpeedRange::validate's (core), against the model's reference speed.
SpeedRange parse_speed_range(const json& job, const fl::FlutterModel& model) {
  const FieldReader speed = FieldReader(job).object("speed");
  const SpeedRange r{speed.number("from"), speed.number("to"), speed.integer("count")};
  with_parameter_pointer("", [&] { r.validate(model.reference_semichord_m * model.reference_frequency_rad_s); });
  return r;
}

struct Encoder {
  bool dimensional;
  double frequency(double omega_rad_s, double ratio) const { return dimensional ? omega_rad_s / (2.0 * std::numbers::pi) : ratio; }
  double speed(double speed_mps, double ratio) const { return dimensional ? speed_mps : ratio; }
};

// The p-k solution's diagnostics (flutter::diagnose_pk) in words.
void add_pk_warnings(const fl::FlutterSolution& solution, double mach, json& warnings) {
  const fl::PkDiagnostics d = fl::diagnose_pk(solution);
  for (const fl::CollapsedBranches& c : d.collapsed) {
    warnings.push_back(warning_json("pk-branches-coincide", "/method",
                                    "Mach " + std::to_string(mach) + ": p-k branches " + std::to_string(c.first_mode + 1) +
                                        " and " + std::to_string(c.second_mode + 1) + " coincide from speed " +
                                        std::to_string(c.from_speed_mps) +
                                        " m/s on (one mode was lost; its crossings are missing): compare with method k"));
  }
  if (d.unconverged_points > 0) {
    warnings.push_back(warning_json("pk-unconverged", "/method",
                                    "Mach " + std::to_string(mach) + ": " + std::to_string(d.unconverged_points) +
                                        " p-k points did not converge in k (kept, but not used for crossings)"));
  }
}

std::string dominant_coordinate(const fl::FlutterModel& model, const Eigen::VectorXcd& shape) {
  if (shape.size() == 0 || model.coordinate_names.size() != static_cast<std::size_t>(shape.size())) return "";
  Eigen::Index largest = 0;
  shape.cwiseAbs().maxCoeff(&largest);
  return model.coordinate_names[static_cast<std::size_t>(largest)];
}

}  // namespace

namespace {

// Everything the solve needs, read and checked: what the submission-time check runs.
struct FlutterSetup {
  fl::AerodynamicTheory theory = fl::AerodynamicTheory::Theodorsen;
  LiftingSurfaceChoice lifting_surface;
  std::string method;
  std::vector<double> machs;
  const json* catalog = nullptr;
  PreparedModel prepared;
  std::string catalog_name;
  SpeedRange range;
  std::vector<double> mach_boxes;  // lifting surface: the grid's boxes at each Mach number
};

// A catalog surface's model: its entry's surface with the job's overrides, at the job's density
// (or the measured flutter point's) and, when the job gives none, the measured point's Mach number.
void prepare_catalog_flutter_surface(const json& job, const json& model_json, FlutterSetup& setup) {
  std::string& catalog_name = setup.catalog_name;
  catalog_name = model_json.at("catalog").get<std::string>();
  const json*& catalog = setup.catalog;
  catalog = surface_catalog_document(catalog_name);
  if (catalog == nullptr) {
    std::string known;
    for (const std::string& n : surface_catalog_names()) known += (known.empty() ? "" : ", ") + n;
    throw_problem("unknown-surface", "no catalog surface '" + catalog_name + "'; known: " + known, "/model/catalog");
  }
  json surface = catalog->at("surface");
  for (const char* key : {"g", "modes", "strips", "aero_chord", "fit"}) {
    if (model_json.contains(key)) surface[key] = model_json.at(key);
  }
  const json& flutter_point = catalog->at("measured").at("flutter");
  double density = job.contains("density_kgpm3") ? job.at("density_kgpm3").get<double>()
                   : flutter_point.is_object()  ? flutter_point.at("density_kgpm3").get<double>()
                                                : 0.0;
  if (!(density > 0.0)) invalid_value("/density_kgpm3", "this surface has no measured flutter point: give density_kgpm3");
  if (setup.machs.empty()) {
    if (!flutter_point.is_object()) invalid_value("/mach", "this surface has no measured flutter point: give mach");
    setup.machs.push_back(flutter_point.at("mach").get<double>());
  }
  setup.prepared = prepare_swept_surface(surface, "/model", setup.theory, density, "/density_kgpm3", setup.lifting_surface);
}

// The model to solve: a typical section, a swept surface given inline, or a catalog surface.
void prepare_flutter_model(const json& job, const json& model_json, double thickness_ratio, FlutterSetup& setup) {
  if (model_json.contains("typical_section")) {
    if (setup.lifting_surface.enabled) invalid_value("/aerodynamics", "the lifting surface needs a swept_surface or catalog model");
    setup.prepared = prepare_typical_section(model_json.at("typical_section"), "/model/typical_section", setup.theory,
                                             thickness_ratio);
  } else if (model_json.contains("swept_surface")) {
    if (!job.contains("density_kgpm3")) invalid_value("/density_kgpm3", "a surface job needs density_kgpm3");
    setup.prepared = prepare_swept_surface(model_json.at("swept_surface"), "/model/swept_surface", setup.theory,
                                           job.at("density_kgpm3").get<double>(), "/density_kgpm3", setup.lifting_surface);
  } else {
    prepare_catalog_flutter_surface(job, model_json, setup);
  }
}

// Mach number i checked against the flight condition and the aerodynamics: the lifting surface
// needs it supersonic and a grid of at most kMaxFlutterMachBoxes boxes (counted for the
// estimate); supersonic and piston theory need a supersonic section Mach number.
void check_flutter_mach(FlutterSetup& setup, std::size_t i) {
  const std::vector<double>& machs = setup.machs;
  const PreparedModel& prepared = setup.prepared;
  const LiftingSurfaceChoice& lifting_surface = setup.lifting_surface;
  const std::string mp = "/mach/" + std::to_string(i);
  try {
    fl::FlightCondition{prepared.density_kg_m3, machs[i]}.validate();
  } catch (const ParameterError& e) {
    invalid_value(e.path() == "/mach" ? mp : e.path(), e.what());
  }
  const double section_mach = machs[i] * prepared.mach_factor;
  if (lifting_surface.enabled) {
    if (!(machs[i] > 1.0)) invalid_value(mp, "the lifting surface needs a supersonic flight Mach number (> 1)");
    fl::MachBoxGridSize size;
    try {
      size = fl::mach_box_grid_size(*prepared.planform, machs[i], lifting_surface.spanwise_boxes);
    } catch (const std::invalid_argument& e) {
      invalid_value(mp, std::string("the Mach box grid cannot be laid out: ") + e.what());
    }
    if (size.boxes() > kMaxFlutterMachBoxes) {
      invalid_value(mp, "the Mach box grid would have " + std::to_string(size.boxes()) + " boxes at Mach " +
                            std::to_string(machs[i]) + " (at most " + std::to_string(kMaxFlutterMachBoxes) +
                            "): use fewer lifting_surface_boxes or a Mach number farther from 1");
    }
    setup.mach_boxes.push_back(static_cast<double>(size.boxes()));
    return;
  }
  if (setup.theory != fl::AerodynamicTheory::Theodorsen && !(section_mach > 1.0)) {
    invalid_value(mp, "supersonic and piston theory need a supersonic section Mach number; M = " + std::to_string(machs[i]) +
                " gives " + std::to_string(section_mach) +
                (prepared.mach_factor < 1.0 ? " normal to the elastic axis (M cos(sweep))" : ""));
  }
}

FlutterSetup setup_flutter(const json& job) {
  FlutterSetup setup;
  setup.theory = parse_theory(job);
  setup.lifting_surface = parse_lifting_surface(job);
  setup.method = job.value("method", std::string("pk"));
  const json& model_json = job.at("model");
  const double thickness_ratio = FieldReader(job).number_or("thickness_ratio", 0.0);
  if (job.contains("mach")) {
    for (const json& m : job.at("mach")) setup.machs.push_back(m.get<double>());
  }
  prepare_flutter_model(job, model_json, thickness_ratio, setup);
  if (setup.machs.empty()) setup.machs.push_back(0.0);
  for (std::size_t i = 0; i < setup.machs.size(); ++i) check_flutter_mach(setup, i);
  setup.range = parse_speed_range(job, setup.prepared.model);
  return setup;
}

}  // namespace

JobEstimate estimate_flutter_job(const json& job) {
  const FlutterSetup setup = setup_flutter(job);
  // Per Mach number: p-k solves every branch at every speed (a few k iterations of an n x n
  // determinant, each an aerodynamic evaluation over the strips); k solves a 2n eigenproblem at
  // each reduced frequency. Result: a point of 4 numbers per branch and speed.
  const double n = setup.prepared.model.size();
  const double points = setup.method == "k" ? std::clamp(2.0 * static_cast<double>(setup.range.count), 50.0, 4000.0)
                                            : static_cast<double>(setup.range.count);
  const double per_point_us = 10.0;  // per branch-point and n^2, encoding included (calibrated)
  JobEstimate estimate;
  estimate.work = static_cast<double>(setup.machs.size()) * points * n * n * per_point_us;
  // A fixed part measured on the SWS catalog models (about 3 ms, 2026-12-24, release build): the
  // still-air modes, mode identities, participation and the measured comparison; and the
  // structure fit when measured modes are fitted (21 Levenberg-Marquardt starts, each a few
  // eigenproblems per iteration; about 4 ms, run at setup and again in the run).
  estimate.work += 3000.0;
  const json& structure_fit = setup.prepared.structure.value("fit", json());
  if (structure_fit.is_object() && structure_fit.value("fitted", false)) estimate.work += 10000.0;
  const double strips_work = estimate.work;
  if (setup.lifting_surface.enabled) {
    // The Mach box march per reduced frequency grows like N^4 (N boxes per semispan: rows and
    // columns both ~N, each box sums its forward cone); p-k tabulates ~60 k per Mach number,
    // the k method marches at each of its `points`. Calibrated on tests/bench/
    // lifting_surface_bench (SWS-1, 16 boxes, M 1.3-2.2): 1.4 ms per k, ~60 k per table.
    // The grid's boxes at each Mach number count (they grow as Mach -> 1): about 8e-4 us per pair
    // of boxes and mode pair, as the lifting_surface kind's march.
    const double per_k_pairs_us = 1400.0 * std::pow(setup.lifting_surface.spanwise_boxes / 16.0, 4.0);
    for (const double boxes : setup.mach_boxes) {
      const double per_k_us = std::max(per_k_pairs_us, 1.4e-3 * boxes * boxes * std::max(1.0, n * n / 4.0));
      estimate.work += (setup.method == "k" ? points : 60.0) * per_k_us;
    }
    estimate.memory_bytes += 64.0 * (setup.mach_boxes.empty() ? 0.0 : *std::max_element(setup.mach_boxes.begin(), setup.mach_boxes.end())) * (n + 4.0);
  }
  // Per point of the V-g/V-f branches, and a fixed part: the structure (its fit, coupled
  // frequencies, mode identities), each onset's participation, the measured comparison, warnings.
  estimate.result_bytes = static_cast<double>(setup.machs.size()) * n * static_cast<double>(setup.range.count) * 150.0 + 6000.0;
  estimate.work_pointer = estimate.size_pointer = setup.machs.size() > 1 && setup.machs.size() * 50 >= static_cast<std::size_t>(setup.range.count)
                                        ? "/mach" : "/speed/count";
  // The Mach box march dominating: the Mach numbers near 1 (the grid's rows) or the boxes.
  if (setup.lifting_surface.enabled && estimate.work > 2.0 * strips_work) {
    const double most = *std::max_element(setup.mach_boxes.begin(), setup.mach_boxes.end());
    estimate.work_pointer = most > 4.0 * std::pow(setup.lifting_surface.spanwise_boxes, 2.0) ? "/mach" : "/lifting_surface_boxes";
  }
  return estimate;
}

namespace {

// The Mach box march costs milliseconds per call: for p-k, Q(k) tabulated once per Mach number
// over the k the speed range can reach and interpolated in k (tabulated_aerodynamics.hpp). The
// table stops at k = 4 (beyond it the exact march is called): 16 boxes resolve a reduced
// frequency of about 2 on the SWS planform (w = Omega dx ~ 1 per box), and an extreme stiffness
// (a torsion frequency of MHz) would otherwise ask for a table of millions of points.
void tabulate_lifting_surface(PreparedModel& prepared, const std::vector<double>& machs, const SpeedRange& range) {
  const auto [k_min, k_max] = fl::pk_reduced_frequency_span(prepared.model, range, kLiftingSurfaceTableTopK);
  if (k_max > k_min) {
    prepared.model.aerodynamic_matrix =
        fl::TabulatedAerodynamics(prepared.model.aerodynamic_matrix, machs, k_min, k_max,
                                  fl::kLiftingSurfaceTablePointsPerDecade, fl::kLiftingSurfaceTableMaxKStep)
            .as_function();
  }
}

// One Mach number's branches, crossings and boundary point, inside the speed range.
struct MachResult {
  json branches = json::array(), crossings = json::array(), boundary;
};

// Which structure a flutter mode is made of (strain-energy fractions, as structure.fit's modes):
// by coordinate Re(conj(q_i) (K q)_i) / Re(q^H K q), and by still-air mode |eta_j|^2 omega_j^2 /
// sum(...) with q = Phi eta, eta = Phi^T M q (Phi mass-normalized). The mechanism names the
// still-air modes holding at least 20 % (largest first), e.g. "first_bending+pitch".
json participation(const PreparedModel& prepared, const Eigen::VectorXcd& q) {
  const fl::FlutterModel& model = prepared.model;
  if (q.size() != model.size()) return nullptr;
  const Eigen::MatrixXcd k = model.stiffness.cast<std::complex<double>>();
  const Eigen::VectorXcd kq = k * q;
  const double total = (q.adjoint() * kq)(0).real();
  json by_coordinate = json::object();
  for (int i = 0; i < model.size(); ++i) {
    const std::string name = i < static_cast<int>(model.coordinate_names.size()) ? model.coordinate_names[static_cast<std::size_t>(i)] : std::to_string(i);
    by_coordinate[name] = total > 0.0 ? (std::conj(q(i)) * kq(i)).real() / total : 0.0;
  }
  const std::vector<fl::StillAirMode> still = fl::still_air_modes(model.mass, model.stiffness);
  const json& identities = prepared.structure.value("mode_identity", json::array());
  std::vector<double> energy(still.size());
  double sum = 0.0;
  for (std::size_t j = 0; j < still.size(); ++j) {
    const std::complex<double> eta = (still[j].shape.transpose() * model.mass).cast<std::complex<double>>() * q;
    const double w = 2.0 * std::numbers::pi * still[j].frequency_hz;
    energy[j] = std::norm(eta) * w * w;
    sum += energy[j];
  }
  json by_mode = json::array();
  std::vector<std::pair<double, std::string>> ranked;
  for (std::size_t j = 0; j < still.size(); ++j) {
    const double f = sum > 0.0 ? energy[j] / sum : 0.0;
    const std::string id = j < identities.size() ? identities[j].get<std::string>() : std::to_string(j + 1);
    by_mode.push_back({{"mode", j + 1}, {"identity", id}, {"frequency_hz", still[j].frequency_hz}, {"fraction", f}});
    if (f >= 0.2) ranked.emplace_back(f, id);
  }
  std::sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string mechanism;
  for (const auto& [f, id] : ranked) {
    if (mechanism.find(id) != std::string::npos) continue;
    mechanism += (mechanism.empty() ? "" : "+") + id;
  }
  return {{"coordinates", std::move(by_coordinate)}, {"still_air_modes", std::move(by_mode)}, {"mechanism", mechanism}};
}

// The mode shape at a crossing: the branch's converged point nearest in speed.
const Eigen::VectorXcd* crossing_shape(const fl::FlutterSolution& solution, const fl::FlutterCrossing& c) {
  const Eigen::VectorXcd* best = nullptr;
  double distance = std::numeric_limits<double>::infinity();
  for (const fl::FlutterBranch& b : solution.branches) {
    if (b.mode != c.mode) continue;
    for (const fl::FlutterPoint& pt : b.points) {
      if (!pt.converged || pt.mode_shape.size() == 0) continue;
      const double d = std::abs(pt.speed_mps - c.speed_mps) + std::abs(pt.frequency_rad_s - c.frequency_rad_s) * 1e-6;
      if (d < distance) {
        distance = d;
        best = &pt.mode_shape;
      }
    }
  }
  return best;
}

MachResult encode_mach(const PreparedModel& prepared, const fl::FlutterSolution& solution, double mach,
                       const SpeedRange& range, double speed_scale) {
  const Encoder encode{prepared.dimensional};
  const auto in_range = [&](double speed_mps) {
    const double u = speed_mps / speed_scale;
    return u >= range.from * (1.0 - 1e-12) && u <= range.to * (1.0 + 1e-12);
  };
  MachResult out;
  for (const fl::FlutterBranch& branch : solution.branches) {
    json points = json::array();
    std::string dominant;
    for (const fl::FlutterPoint& point : branch.points) {
      if (!in_range(point.speed_mps)) continue;
      if (dominant.empty()) dominant = dominant_coordinate(prepared.model, point.mode_shape);
      points.push_back({{"speed", encode.speed(point.speed_mps, point.speed_ratio)},
                        {"damping", point.damping_g},
                        {"frequency", encode.frequency(point.frequency_rad_s, point.frequency_ratio)},
                        {"reduced_frequency", point.reduced_frequency}});
    }
    out.branches.push_back({{"mach", mach}, {"mode", branch.mode + 1}, {"dominant_coordinate", dominant},
                            {"points", std::move(points)}});
  }
  json first = nullptr;
  for (const fl::FlutterCrossing& c : solution.crossings) {
    if (!in_range(c.speed_mps)) continue;
    json entry = {{"mach", mach},
                  {"speed", encode.speed(c.speed_mps, c.speed_ratio)},
                  {"frequency", encode.frequency(c.frequency_rad_s, c.frequency_ratio)},
                  {"reduced_frequency", c.reduced_frequency},
                  {"mode", c.mode + 1},
                  {"onset", c.becomes_unstable},
                  {"speed_index", c.speed_ratio},
                  {"frequency_ratio", c.frequency_ratio}};
    const Eigen::VectorXcd* shape = crossing_shape(solution, c);
    entry["participation"] = shape != nullptr ? participation(prepared, *shape) : json(nullptr);
    if (c.becomes_unstable && first.is_null()) first = entry;
    out.crossings.push_back(std::move(entry));
  }
  out.boundary = first.is_null() ? json{{"mach", mach}, {"speed", nullptr}} : first;
  return out;
}

// The still-air frequencies against the vibration tests by identity (structure.fit's modes of
// the configuration the solution uses).
json frequencies_by_identity(const json& structure) {
  json out = json::array();
  const json& fit = structure.value("fit", json());
  if (!fit.is_object()) return out;
  for (const json& m : fit.at("modes")) {
    if (m.at("configuration") != structure.at("configuration")) continue;
    json entry = {{"identity", m.at("identity")},
                  {"measured_hz", m.at("measured_hz")},
                  {"computed_hz", m.at("computed_hz")},
                  {"ratio", m.at("computed_hz").is_null() ? json(nullptr)
                                                           : json(m.at("computed_hz").get<double>() / m.at("measured_hz").get<double>())}};
    if (m.contains("reason")) entry["reason"] = m.at("reason");
    out.push_back(std::move(entry));
  }
  return out;
}

// The computed onset at the measured point's Mach number over the measured one, with the
// still-air frequencies compared by identity.
json computed_vs_measured(const json& measured, const json& boundary, const json& structure) {
  const json& point = measured.at("flutter");
  if (!point.is_object()) return nullptr;
  for (const json& b : boundary) {
    if (b.at("speed").is_null() || std::abs(b.at("mach").get<double>() - point.at("mach").get<double>()) > 1e-9) continue;
    json out = {{"mach", point.at("mach")},
                {"speed_ratio", b.at("speed").get<double>() / point.at("speed_mps").get<double>()},
                {"frequency_ratio", b.at("frequency").get<double>() / point.at("frequency_hz").get<double>()},
                {"still_air_frequencies", frequencies_by_identity(structure)}};
    if (b.contains("participation")) out["mechanism"] = b.at("participation").is_object() ? b.at("participation").at("mechanism") : json(nullptr);
    return out;
  }
  return nullptr;
}

}  // namespace

json run_flutter_job(const json& job, JobContext& context) {
  FlutterSetup setup = setup_flutter(job);
  const LiftingSurfaceChoice& lifting_surface = setup.lifting_surface;
  const std::string& method = setup.method;
  const std::vector<double>& machs = setup.machs;
  PreparedModel& prepared = setup.prepared;
  const SpeedRange& range = setup.range;
  if (lifting_surface.enabled && method != "k") tabulate_lifting_surface(prepared, machs, range);

  json branches = json::array(), crossings = json::array(), boundary = json::array(), warnings = json::array();
  const std::vector<double> speeds = range.speeds();
  const double speed_scale = prepared.dimensional ? 1.0 : prepared.model.reference_semichord_m *
                                                            prepared.model.reference_frequency_rad_s;
  for (std::size_t i = 0; i < machs.size(); ++i) {
    const fl::FlightCondition condition{prepared.density_kg_m3, machs[i]};
    fl::FlutterSolution solution;
    if (method == "k") {
      solution = fl::solve_vg(prepared.model, condition, fl::k_method_reduced_frequencies(prepared.model, range));
    } else {
      std::vector<double> speeds_mps = speeds;
      for (double& u : speeds_mps) u *= speed_scale;
      solution = fl::solve_pk(prepared.model, condition, speeds_mps);
      add_pk_warnings(solution, machs[i], warnings);
    }
    MachResult m = encode_mach(prepared, solution, machs[i], range, speed_scale);
    for (auto& b : m.branches) branches.push_back(std::move(b));
    for (auto& c : m.crossings) crossings.push_back(std::move(c));
    boundary.push_back(std::move(m.boundary));
    context.progress(static_cast<double>(i + 1) / static_cast<double>(machs.size()));
  }

  if (lifting_surface.enabled) {
    prepared.summary["lifting_surface_boxes"] = lifting_surface.spanwise_boxes;
    prepared.summary["thickness"] = lifting_surface.thickness;
  }
  json result = {{"kind", "flutter"},
                 {"method", method},
                 {"aerodynamics", job.value("aerodynamics", std::string("theodorsen"))},
                 {"units", prepared.dimensional ? json{{"speed", "m/s"}, {"frequency", "Hz"}}
                                                : json{{"speed", "U/(b omega_alpha)"}, {"frequency", "omega/omega_alpha"}}},
                 {"model", prepared.summary},
                 {"structure", prepared.structure},
                 {"density_kgpm3", prepared.density_kg_m3},
                 {"branches", std::move(branches)},
                 {"flutter", std::move(crossings)},
                 {"boundary", boundary},
                 {"warnings", std::move(warnings)}};
  if (setup.catalog != nullptr) {
    result["catalog"] = setup.catalog_name;
    result["measured"] = setup.catalog->at("measured");
    result["computed_vs_measured"] = computed_vs_measured(setup.catalog->at("measured"), boundary, prepared.structure);
  }
  return result;
}

JobKind flutter_job_kind() {
  return {"flutter", "Flutter of typical sections and swept surfaces, k and p-k (MIT/WADC 1957)",
          &run_flutter_job, &plots::flutter_plots, &figure_from_result<plots::flutter_figure>, &csv::flutter_tables,
          {"flutter", "flutter_flap", "flutter_surface"}, &estimate_flutter_job};
}

}  // namespace aeroresp::api
