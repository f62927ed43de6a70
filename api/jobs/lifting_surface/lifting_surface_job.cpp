#include "api/jobs/lifting_surface/lifting_surface_job.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "api/inputs/field_reader.hpp"
#include "api/validation/problem.hpp"
#include "api/validation/problem_types.hpp"
#include "api/inputs/surface_catalog.hpp"
#include "api/jobs/result_json.hpp"
#include "api/jobs/job_kinds.hpp"
#include "api/jobs/lifting_surface/lifting_surface_plots.hpp"
#include "api/jobs/lifting_surface/lifting_surface_tables.hpp"
#include "core/flutter/assumed_modes.hpp"
#include "core/unsteady_aero/lifting_surface_aerodynamics.hpp"
#include "core/lifting_surface/mach_box_lifting_surface.hpp"
#include "core/flutter/swept_surface.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;
namespace fl = flutter;
constexpr double kDegree = std::numbers::pi / 180.0;
// The march costs about (boxes) x (boxes in a Mach cone); this bounds a job to seconds.
constexpr int kMaxBoxes = 40000;

// What the job describes: a planform, and optionally a swept surface with assumed modes.
struct Described {
  fl::TrapezoidalPlanform planform;
  std::optional<fl::SweptSurface> surface;
  std::optional<fl::AssumedModes> modes;
  std::string source;  // "planform", "swept_surface" or the catalog name
};

fl::TrapezoidalPlanform parse_planform(const json& p) {
  fl::TrapezoidalPlanform planform;
  planform.root_chord_m = p.at("root_chord_m").get<double>();
  planform.tip_chord_m = p.at("tip_chord_m").get<double>();
  planform.semispan_m = p.at("semispan_m").get<double>();
  planform.sweep_le_rad = p.at("sweep_le_deg").get<double>() * kDegree;
  with_parameter_pointer("/planform", [&] { planform.validate(); });
  return planform;
}

// The geometry and assumed modes of a flutter model's swept_surface (the flutter job's format).
Described parse_surface(const json& s, const std::string& p) {
  fl::SweptSurface surface;
  surface.semispan_m = s.at("semispan_m").get<double>();
  surface.root_chord_m = s.at("root_chord_m").get<double>();
  surface.tip_chord_m = s.at("tip_chord_m").get<double>();
  surface.sweep_rad = s.at("sweep_deg").get<double>() * kDegree;
  surface.elastic_axis_chord_fraction = s.at("elastic_axis_chord_fraction").get<double>();
  surface.cg_chord_fraction = s.at("cg_chord_fraction").get<double>();
  surface.mass_kg_per_m.root = s.at("mass_kg_per_m").get<double>();
  surface.inertia_kgm2_per_m.root = s.at("inertia_kgm2_per_m").get<double>();
  surface.reference_span_fraction = FieldReader(s, p).number_or("reference_span_fraction", 0.75);
  with_parameter_pointer(p, [&] { surface.validate(); });
  const json modes_json = s.value("modes", json::object());
  fl::ModeSelection selection;
  selection.bending = modes_json.value("bending", 1);
  selection.torsion = modes_json.value("torsion", 1);
  selection.pitch = modes_json.value("pitch", false);
  const std::string shapes = modes_json.value("shapes", std::string("beam_eigenfunctions"));
  selection.shapes = shapes == "power_series"       ? fl::ShapeFamily::PowerSeries
                     : shapes == "seed_polynomials" ? fl::ShapeFamily::SeedPolynomials
                                                    : fl::ShapeFamily::BeamEigenfunctions;
  std::optional<fl::RigidPitch> pitch;
  if (selection.pitch) {
    if (!s.contains("pitch")) invalid_value(p, "a pitch mode needs \"pitch\": {\"axis_offset_m\": ...}");
    pitch = fl::RigidPitch{surface.sweep_rad, s.at("pitch").at("axis_offset_m").get<double>(), 0.0, 0.0};
  }
  Described d;
  try {
    d.modes.emplace(surface.elastic_axis_length_m(), selection, pitch);
  } catch (const std::invalid_argument& e) {
    invalid_value(p + "/modes", e.what());
  }
  d.planform = fl::planform_of(surface);
  d.surface = surface;
  return d;
}

Described describe_surface(const json& job) {
  if (job.contains("planform")) {
    Described d;
    d.planform = parse_planform(job.at("planform"));
    d.source = "planform";
    return d;
  }
  const json& model = job.at("model");
  if (model.contains("swept_surface")) {
    Described d = parse_surface(model.at("swept_surface"), "/model/swept_surface");
    d.source = "swept_surface";
    return d;
  }
  const std::string name = model.at("catalog").get<std::string>();
  const json* document = surface_catalog_document(name);
  if (document == nullptr) {
    std::string known;
    for (const std::string& n : surface_catalog_names()) known += (known.empty() ? "" : ", ") + n;
    throw_problem("unknown-surface", "no catalog surface '" + name + "'; known: " + known, "/model/catalog");
  }
  json surface = document->at("surface");
  if (model.contains("modes")) surface["modes"] = model.at("modes");
  Described d = parse_surface(surface, "/model");
  d.source = name;
  return d;
}

std::string edge_kind(double tan_sweep, double beta) { return std::abs(tan_sweep) < beta ? "supersonic" : "subsonic"; }

struct SteadyCoefficients {
  double cl_alpha, cm_alpha, x_cp;
};

// Whole mirrored wing: C_L = L/(q 2 S_half) with L = 2 L_half, so C_La = -Q_ha / S_half;
// C_ma about the pitch axis on the mean aerodynamic chord; x_cp = x_a + Q_aa / Q_ha.
SteadyCoefficients steady_coefficients(const fl::TrapezoidalPlanform& p, const Eigen::MatrixXcd& q, double axis) {
  const double area = p.half_area_m2(), chord = p.mean_aerodynamic_chord_m();
  return {-q(0, 1).real() / area, q(1, 1).real() / (area * chord), axis + q(1, 1).real() / q(0, 1).real()};
}

json steady_json(const SteadyCoefficients& c) {
  return {{"cl_alpha_per_rad", c.cl_alpha}, {"cm_alpha_per_rad", c.cm_alpha}, {"center_of_pressure_m", c.x_cp}};
}

// At most five strips for the pressure plots: near the root, at quarter spans, near the tip.
std::vector<int> pressure_stations(int strips) {
  std::vector<int> out;
  for (const double f : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const int s = std::clamp(static_cast<int>(std::lround(f * (strips - 1))), 0, strips - 1);
    if (out.empty() || out.back() != s) out.push_back(s);
  }
  return out;
}

// The request read and checked: everything the march needs, and the grid's size, before any box
// is built. Shared by the run and the estimate, so both refuse the same input.
struct LiftingSurfaceSetup {
  Described described;
  double mach = 0.0;
  int boxes = 0;
  std::string modes_kind;
  std::vector<double> ks;
  double b_ref = 0.0;
  double pitch_axis = 0.0;
  fl::MachBoxGridSize size;
};

LiftingSurfaceSetup setup_lifting_surface(const json& job) {
  LiftingSurfaceSetup setup;
  setup.described = describe_surface(job);
  const Described& described = setup.described;
  setup.mach = job.at("mach").get<double>();
  const double mach = setup.mach;
  if (!std::isfinite(mach) || !(mach > 1.0)) invalid_value("/mach", "the lifting-surface method needs a supersonic Mach number (> 1)");
  setup.boxes = job.value("boxes", 20);
  const int boxes = setup.boxes;
  setup.modes_kind = job.value("modes", std::string("rigid"));
  if (setup.modes_kind == "model" && !described.modes) invalid_value("/modes", "\"modes\": \"model\" needs a flutter model (model.swept_surface or model.catalog)");
  for (std::size_t i = 0; i < job.at("reduced_frequencies").size(); ++i) {
    const double k = job.at("reduced_frequencies").at(i).get<double>();
    if (!std::isfinite(k) || k < 0.0) invalid_value("/reduced_frequencies/" + std::to_string(i), "reduced frequencies must be >= 0");
    setup.ks.push_back(k);
  }
  const fl::TrapezoidalPlanform& planform = described.planform;
  setup.b_ref = job.contains("reference_semichord_m") ? job.at("reference_semichord_m").get<double>()
                : described.surface                  ? described.surface->reference_semichord_m()
                                                      : 0.5 * planform.mean_aerodynamic_chord_m();
  require_positive(setup.b_ref, "/reference_semichord_m", "reference_semichord_m");
  setup.pitch_axis = FieldReader(job).number_or("pitch_axis_m", 0.0);
  if (!std::isfinite(setup.pitch_axis)) invalid_value("/pitch_axis_m", "pitch_axis_m must be finite");
  try {
    setup.size = fl::mach_box_grid_size(planform, mach, boxes);
  } catch (const std::invalid_argument& e) {
    invalid_value(job.contains("planform") ? "/planform" : "/model", std::string("the planform is not valid: ") + e.what());
  }
  if (setup.size.boxes() > kMaxBoxes) {
    invalid_value("/boxes", "the Mach box grid would have " + std::to_string(setup.size.boxes()) + " boxes (at most " +
                std::to_string(kMaxBoxes) + "): use fewer boxes or a Mach number farther from 1");
  }
  return setup;
}

}  // namespace

JobEstimate estimate_lifting_surface_job(const json& job) {
  const LiftingSurfaceSetup setup = setup_lifting_surface(job);
  // A solve sums, for each box, the influence of the boxes in its forward Mach cone: about
  // 8e-4 us per pair of the grid's boxes, taken as 1.4e-3 to bound grids nearer Mach 1 (calibrated on the example at 20-80 spanwise boxes:
  // 40 boxes 8 ms, 80 boxes 94 ms per reduced frequency). One solve per reduced frequency and
  // the steady solves of the N, N/2 and N/4 grids.
  const double boxes = static_cast<double>(setup.size.boxes());
  const double solves = static_cast<double>(setup.ks.size()) + 1.3;
  const double motions = setup.modes_kind == "model" ? static_cast<double>(setup.described.modes->modes().size()) : 2.0;
  JobEstimate estimate;
  estimate.work = 1000.0 + solves * 1.4e-3 * boxes * boxes;
  // Per reduced frequency: Q and A (motions^2), and the pressure jump of each motion along at
  // most five strips of `rows` boxes; the span load, a strip each.
  estimate.result_bytes = 6000.0 + static_cast<double>(setup.boxes) * 120.0 +
                   static_cast<double>(setup.ks.size()) *
                       (motions * motions * 90.0 + motions * 5.0 * static_cast<double>(setup.size.rows) * 62.0);
  // The grid, its influence coefficients (one per box offset) and a pressure jump per motion.
  estimate.memory_bytes = boxes * 64.0 * (motions + 8.0);
  estimate.work_pointer = setup.ks.size() > 20 ? "/reduced_frequencies" : "/boxes";
  estimate.size_pointer = "/reduced_frequencies";
  return estimate;
}

namespace {

// The steady coefficients on grids of N/4, N/2 and N boxes, and the 1/N extrapolation.
struct SteadyResult {
  SteadyCoefficients steady;
  fl::LiftingSurfaceSolution solution;  // of the rigid motions, on the job's grid
  json convergence = json::array(), extrapolated = nullptr;
};

SteadyResult steady_result(const LiftingSurfaceSetup& setup, const fl::MachBoxLiftingSurface& surface,
                           const fl::SampledModes& rigid_samples, const std::vector<fl::PlanformMode>& rigid) {
  const fl::TrapezoidalPlanform& planform = setup.described.planform;
  SteadyResult out;
  std::vector<SteadyCoefficients> levels;
  for (const int n : {setup.boxes / 4, setup.boxes / 2}) {
    if (n < 2) continue;
    const fl::MachBoxLiftingSurface coarse(planform, setup.mach, n);
    const Eigen::MatrixXcd q = coarse.solve(coarse.sample(rigid), 0.0).Q;
    levels.push_back(steady_coefficients(planform, q, setup.pitch_axis));
    json entry = steady_json(levels.back());
    entry["spanwise_boxes"] = n;
    out.convergence.push_back(entry);
  }
  out.solution = surface.solve(rigid_samples, 0.0);
  out.steady = steady_coefficients(planform, out.solution.Q, setup.pitch_axis);
  json entry = steady_json(out.steady);
  entry["spanwise_boxes"] = setup.boxes;
  out.convergence.push_back(entry);
  if (setup.boxes % 2 == 0 && !levels.empty()) {
    // The method converges like 1/N (docs/physics/lifting-surface.md): 2 C(N) - C(N/2).
    const SteadyCoefficients& half = levels.back();
    out.extrapolated = steady_json({2.0 * out.steady.cl_alpha - half.cl_alpha, 2.0 * out.steady.cm_alpha - half.cm_alpha,
                                    2.0 * out.steady.x_cp - half.x_cp});
  }
  return out;
}

// Span load of the steady pitch: c c_l per rad = (lift per span)/(q alpha) = -Q_strip,ha / dy.
json span_load_json(const fl::MachBoxGrid& grid, const fl::LiftingSurfaceSolution& steady_solution) {
  json span_load = json::array();
  for (std::size_t s = 0; s < grid.strips.size(); ++s) {
    const fl::MachBoxStrip& strip = grid.strips[s];
    const double ccl = -steady_solution.strip_Q[s](0, 1).real() / grid.dy_m;
    const double chord = strip.trailing_edge_x_m - strip.leading_edge_x_m;
    span_load.push_back({{"y_m", strip.y_m}, {"chord_m", chord}, {"ccl_per_rad", ccl},
                         {"cl_per_rad", chord > 0.0 ? ccl / chord : 0.0}});
  }
  return span_load;
}

// The pressure jump of one motion along the chosen strips.
json pressure_strips_json(const fl::MachBoxLiftingSurface& surface, const Eigen::VectorXcd& dcp,
                          const std::vector<int>& stations) {
  const fl::MachBoxGrid& grid = surface.grid();
  json strips = json::array();
  for (const int s : stations) {
    const fl::MachBoxStrip& strip = grid.strips[static_cast<std::size_t>(s)];
    json x = json::array(), re = json::array(), im = json::array();
    if (strip.first_row >= 0) {
      for (int row = strip.first_row; row <= strip.last_row; ++row) {
        const int box = grid.index(row, s);
        const auto slot = std::find(surface.wing_boxes().begin(), surface.wing_boxes().end(), box) - surface.wing_boxes().begin();
        x.push_back(grid.x_center_m(row));
        re.push_back(dcp(slot).real());
        im.push_back(dcp(slot).imag());
      }
    }
    strips.push_back({{"y_m", strip.y_m}, {"leading_edge_x_m", strip.leading_edge_x_m},
                      {"trailing_edge_x_m", strip.trailing_edge_x_m}, {"x_m", x}, {"dcp_real", re}, {"dcp_imag", im}});
  }
  return strips;
}

json planform_json(const fl::TrapezoidalPlanform& planform, double beta) {
  return {{"root_chord_m", planform.root_chord_m},
          {"tip_chord_m", planform.tip_chord_m},
          {"semispan_m", planform.semispan_m},
          {"sweep_le_deg", planform.sweep_le_rad / kDegree},
          {"sweep_te_deg", std::atan(planform.tan_sweep_te()) / kDegree},
          {"aspect_ratio", planform.aspect_ratio()},
          {"area_m2", 2.0 * planform.half_area_m2()},
          {"mean_aerodynamic_chord_m", planform.mean_aerodynamic_chord_m()},
          {"leading_edge", edge_kind(planform.tan_sweep_le(), beta)},
          {"trailing_edge", edge_kind(planform.tan_sweep_te(), beta)}};
}

json grid_json(const fl::MachBoxGrid& grid, int boxes) {
  int diaphragm = 0, wake = 0;
  for (const fl::BoxRegion r : grid.region) {
    diaphragm += r == fl::BoxRegion::Diaphragm ? 1 : 0;
    wake += r == fl::BoxRegion::Wake ? 1 : 0;
  }
  return {{"spanwise_boxes", boxes},
          {"dx_m", grid.dx_m},
          {"dy_m", grid.dy_m},
          {"rows", grid.rows},
          {"columns", grid.columns},
          {"wing_boxes", grid.wing_box_count()},
          {"diaphragm_boxes", diaphragm},
          {"wake_boxes", wake}};
}

}  // namespace

json run_lifting_surface_job(const json& job, JobContext& context) {
  const LiftingSurfaceSetup setup = setup_lifting_surface(job);
  const Described& described = setup.described;
  const std::vector<double>& ks = setup.ks;
  const fl::TrapezoidalPlanform& planform = described.planform;
  const double b_ref = setup.b_ref;
  const fl::MachBoxLiftingSurface surface(planform, setup.mach, setup.boxes);
  const fl::MachBoxGrid& grid = surface.grid();

  const std::vector<fl::PlanformMode> rigid = fl::rigid_plunge_and_pitch(setup.pitch_axis);
  const fl::SampledModes rigid_samples = surface.sample(rigid);
  const SteadyResult steady = steady_result(setup, surface, rigid_samples, rigid);

  // Generalized forces and pressure jumps at each k.
  std::vector<fl::PlanformMode> modes = rigid;
  std::vector<std::string> names = {"plunge", "pitch"};
  if (setup.modes_kind == "model") {
    modes = fl::planform_modes(*described.surface, *described.modes);
    names.clear();
    for (const fl::AssumedMode& m : described.modes->modes()) names.push_back(m.name());
  }
  const fl::SampledModes samples = setup.modes_kind == "model" ? surface.sample(modes) : rigid_samples;
  const std::vector<int> stations = pressure_stations(static_cast<int>(grid.strips.size()));
  json forces = json::array(), pressure = json::array();
  for (std::size_t i = 0; i < ks.size(); ++i) {
    const double omega_over_u = ks[i] / b_ref;
    const fl::LiftingSurfaceSolution solution = surface.solve(samples, omega_over_u);
    json entry = {{"reduced_frequency", ks[i]}, {"Q_real", matrix_rows_json(solution.Q.real())},
                  {"Q_imag", matrix_rows_json(solution.Q.imag())}};
    if (ks[i] > 0.0) {
      const Eigen::MatrixXcd a = solution.Q * (b_ref * b_ref / (2.0 * std::numbers::pi * ks[i] * ks[i]));
      entry["A_real"] = matrix_rows_json(a.real());
      entry["A_imag"] = matrix_rows_json(a.imag());
    }
    forces.push_back(std::move(entry));
    for (int motion = 0; motion < samples.count; ++motion) {
      const Eigen::VectorXcd dcp = surface.pressure_jump(solution, motion, omega_over_u);
      pressure.push_back({{"reduced_frequency", ks[i]}, {"motion", names[static_cast<std::size_t>(motion)]},
                          {"strips", pressure_strips_json(surface, dcp, stations)}});
    }
    context.progress(static_cast<double>(i + 1) / static_cast<double>(ks.size()));
  }

  return {{"kind", "lifting_surface"},
          {"method", "mach_box"},
          {"source", described.source},
          {"mach", setup.mach},
          {"beta", grid.beta},
          {"planform", planform_json(planform, grid.beta)},
          {"grid", grid_json(grid, setup.boxes)},
          {"reference_semichord_m", b_ref},
          {"pitch_axis_m", setup.pitch_axis},
          {"steady", steady_json(steady.steady)},
          {"steady_reference", {{"area_m2", 2.0 * planform.half_area_m2()}, {"chord_m", planform.mean_aerodynamic_chord_m()},
                                {"moment_axis_m", setup.pitch_axis}}},
          {"convergence", {{"levels", steady.convergence}, {"extrapolated", steady.extrapolated}}},
          {"span_load", span_load_json(grid, steady.solution)},
          {"modes", names},
          {"generalized_forces", forces},
          {"pressure_jump", pressure}};
}

JobKind lifting_surface_job_kind() {
  return {"lifting_surface", "Unsteady supersonic lifting-surface aerodynamics by the Mach box method",
          &run_lifting_surface_job, &plots::lifting_surface_plots, &figure_from_result<plots::lifting_surface_figure>, &csv::lifting_surface_tables,
          {"lifting_surface"}, &estimate_lifting_surface_job};
}

}  // namespace aeroresp::api
