// Google Benchmark: p-k sweeps of the 4-mode SWS-1 stabilizer under the Mach box lifting
// surface: 200 speeds x 10 Mach numbers, the Q(k) tables built once per Mach
// number INSIDE the timed loop. Goal: the whole sweep, tables included, under 2 s.
// Run: <build>/tests/bench/lifting_surface_bench
// The surface and modes are flutter_surface_bench's (first and second bending, torsion, rigid
// pitch at 98.3 Hz; seed App. I), the aerodynamics `lifting_surface_flutter_model` with 16
// boxes per semispan (the flutter job's default), Mach 1.3..2.2 (the tunnel's 1.35-2.07 and a
// little beyond; the lower the Mach number, the more box rows: dx = beta dy). The table spans
// the k range the flutter job tabulates for this speed range, [0.1 omega_min b/U_max,
// 2 omega_max b/U_min], on the job's grid (kLiftingSurfaceTable*, lifting_surface_aerodynamics.hpp)
// (api/jobs/flutter/flutter_job.cpp). Each iteration builds the model
// afresh, so the per-Mach grids and mode samples are timed too. The TableOnly and SweepOnly
// variants split the time.

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/flutter/assumed_modes.hpp"
#include "core/unsteady_aero/lifting_surface_aerodynamics.hpp"
#include "core/flutter/pk_method.hpp"
#include "core/flutter/structural_matrices.hpp"
#include "core/unsteady_aero/tabulated_aerodynamics.hpp"
#include "tests/core/flutter/flutter_test_models.hpp"

namespace {

using namespace aeroresp::flutter;

constexpr double kFirstSpeed = 150.0, kLastSpeed = 900.0;

std::vector<double> speeds() {
  std::vector<double> out;
  for (int i = 0; i < 200; ++i) out.push_back(kFirstSpeed + (kLastSpeed - kFirstSpeed) * i / 199.0);  // m/s
  return out;
}

std::vector<double> machs() {
  std::vector<double> out;
  for (int i = 0; i < 10; ++i) out.push_back(1.3 + 0.1 * i);
  return out;
}

FlutterModel sws1_lifting_surface_model() {
  const SweptSurface s = test_models::sws1_planform();
  const AssumedModes modes(s.elastic_axis_length_m(), {2, 1, true, ShapeFamily::SeedPolynomials},
                           RigidPitch{s.sweep_rad, 0.061722, 0.00115, 0.0});
  const Eigen::MatrixXd mass = generalized_mass(s.beam(), modes);
  const Eigen::Vector4d omega = 2.0 * std::numbers::pi * Eigen::Vector4d(64.5, 239.0, 214.0, 98.3);
  return lifting_surface_flutter_model(s, modes, stiffness_from_uncoupled_frequencies(mass, omega),
                                       Eigen::VectorXd::Zero(4), omega(2), {16});
}

// The flutter job's tabulated k range for the speed range.
std::pair<double, double> k_range(const FlutterModel& model) {
  const Eigen::VectorXd natural = natural_frequencies_rad_s(model.mass, model.stiffness);
  const double b = model.reference_semichord_m;
  return {0.1 * natural.minCoeff() * b / kLastSpeed, 2.0 * natural.maxCoeff() * b / kFirstSpeed};
}

void run(benchmark::State& state, bool table, bool sweep) {
  const std::vector<double> us = speeds(), ms = machs();
  std::size_t crossings = 0;
  double points = 0.0;
  FlutterModel tabulated;
  if (!table) {  // SweepOnly: the tables once, outside the timing
    tabulated = sws1_lifting_surface_model();
    const auto [k_min, k_max] = k_range(tabulated);
    tabulated.aerodynamic_matrix = TabulatedAerodynamics(tabulated.aerodynamic_matrix, ms, k_min, k_max,
                                                          kLiftingSurfaceTablePointsPerDecade,
                                                          kLiftingSurfaceTableMaxKStep)
                                        .as_function();
  }
  for (auto _ : state) {
    FlutterModel model = tabulated;
    if (table) {
      model = sws1_lifting_surface_model();
      const auto [k_min, k_max] = k_range(model);
      const TabulatedAerodynamics tables(model.aerodynamic_matrix, ms, k_min, k_max, kLiftingSurfaceTablePointsPerDecade,
                                         kLiftingSurfaceTableMaxKStep);
      model.aerodynamic_matrix = tables.as_function();
    }
    if (!sweep) continue;
    for (double mach : ms) {
      const FlutterSolution solution = solve_pk(model, {0.9, mach}, us);
      crossings += solution.crossings.size();
      for (const FlutterBranch& b : solution.branches) points += static_cast<double>(b.points.size());
      benchmark::DoNotOptimize(solution);
    }
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["crossings_per_run"] = benchmark::Counter(static_cast<double>(crossings) / iterations);
  state.counters["points_per_run"] = benchmark::Counter(points / iterations);
}

void BM_LiftingSurfacePkSweep4Modes200Speeds10MachsWithTables(benchmark::State& state) { run(state, true, true); }
BENCHMARK(BM_LiftingSurfacePkSweep4Modes200Speeds10MachsWithTables)->Unit(benchmark::kMillisecond);

void BM_LiftingSurfaceTablesOnly10Machs(benchmark::State& state) { run(state, true, false); }
BENCHMARK(BM_LiftingSurfaceTablesOnly10Machs)->Unit(benchmark::kMillisecond);

void BM_LiftingSurfacePkSweepOnly4Modes200Speeds10Machs(benchmark::State& state) { run(state, false, true); }
BENCHMARK(BM_LiftingSurfacePkSweepOnly4Modes200Speeds10Machs)->Unit(benchmark::kMillisecond);

}  // namespace
