// Google Benchmark: p-k sweeps of a 4-mode swept surface over 200 speeds x 10 Mach numbers.
// Goal: the whole sweep in < 100 ms.
// Run: <build>/tests/bench/flutter_surface_bench
// The surface is the catalog stabilizer SWS-1 with the seed's four assumed modes (first and
// second bending, torsion, rigid pitch at 98.3 Hz; App. I eqs. 1, 40-42), velocity-component
// strips at the reference chord, so each A(k, M) is one 2-D coefficient evaluation at
// M cos(43.2 deg) plus the precomputed span integrals. Mach 1.6..2.5 keeps the cross-flow
// Mach number supersonic (1.17..1.82). Building the model (quadrature of the mode products)
// is outside the loop; the sweep and crossing search are timed. The Tabulated variant tables
// A(k, M) once per Mach number first (part A's TabulatedAerodynamics; the table is timed).
// Counters per sweep (one Mach number): 2n x 2n eigen-solves, aerodynamic matrices, and the
// fraction of the 800 branch-speed solutions found by Newton tracking (PkStatistics). The
// EigenSolveOnly variant is the same sweep with PkOptions::newton_tracking off (the fallback
// path alone), for comparison in one session.

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/flutter/assumed_modes.hpp"
#include "core/flutter/pk_method.hpp"
#include "core/flutter/swept_surface.hpp"
#include "core/unsteady_aero/tabulated_aerodynamics.hpp"
#include "tests/core/flutter/flutter_test_models.hpp"

namespace {

using namespace aeroresp::flutter;

std::vector<double> speeds() {
  std::vector<double> out;
  for (int i = 0; i < 200; ++i) out.push_back(150.0 + 750.0 * i / 199.0);  // m/s
  return out;
}

// `tabulated`: A(k, M) tabulated once per Mach number over the k range of the sweep,
// 0.01..2 (k = omega b_0.75/U for 50..300 Hz at 150..900 m/s), table build timed.
void run_sweep(benchmark::State& state, AerodynamicTheory theory, double first_mach, bool tabulated = false,
               bool newton_tracking = true) {
  const FlutterModel exact = test_models::sws1_four_mode_model(theory);
  const std::vector<double> us = speeds();
  std::vector<double> machs;
  for (int i = 0; i < 10; ++i) machs.push_back(first_mach + 0.1 * i);
  std::size_t crossings = 0;
  double eigen_solves = 0.0, aerodynamic_evaluations = 0.0, tracked = 0.0, solutions = 0.0;
  PkOptions options;
  options.newton_tracking = newton_tracking;
  for (auto _ : state) {
    FlutterModel model = exact;
    if (tabulated) model.aerodynamic_matrix = TabulatedAerodynamics(exact.aerodynamic_matrix, machs, 0.01, 2.0).as_function();
    for (int i = 0; i < 10; ++i) {
      PkStatistics statistics;
      const FlutterSolution solution = solve_pk(model, {0.9, machs[i]}, us, options, statistics);
      crossings += solution.crossings.size();
      eigen_solves += statistics.eigen_solves, aerodynamic_evaluations += statistics.aerodynamic_evaluations;
      tracked += statistics.tracked, solutions += statistics.solutions;
      benchmark::DoNotOptimize(solution);
    }
  }
  state.counters["crossings_per_sweep"] =
      benchmark::Counter(static_cast<double>(crossings) / static_cast<double>(state.iterations()));
  const double sweeps = 10.0 * static_cast<double>(state.iterations());
  state.counters["eigen_solves_per_sweep"] = eigen_solves / sweeps;
  state.counters["aero_matrices_per_sweep"] = aerodynamic_evaluations / sweeps;
  state.counters["tracked_fraction"] = solutions > 0.0 ? tracked / solutions : 0.0;
}

void BM_PkSweepSurface4Modes200Speeds10MachsSupersonic(benchmark::State& state) {
  run_sweep(state, AerodynamicTheory::Supersonic, 1.6);
}
BENCHMARK(BM_PkSweepSurface4Modes200Speeds10MachsSupersonic)->Unit(benchmark::kMillisecond);

void BM_PkSweepSurface4Modes200Speeds10MachsSupersonicEigenSolveOnly(benchmark::State& state) {
  run_sweep(state, AerodynamicTheory::Supersonic, 1.6, false, false);
}
BENCHMARK(BM_PkSweepSurface4Modes200Speeds10MachsSupersonicEigenSolveOnly)->Unit(benchmark::kMillisecond);

void BM_PkSweepSurface4Modes200Speeds10MachsSupersonicTabulated(benchmark::State& state) {
  run_sweep(state, AerodynamicTheory::Supersonic, 1.6, true);
}
BENCHMARK(BM_PkSweepSurface4Modes200Speeds10MachsSupersonicTabulated)->Unit(benchmark::kMillisecond);

void BM_PkSweepSurface4Modes200Speeds10MachsPiston(benchmark::State& state) {
  run_sweep(state, AerodynamicTheory::PistonFirstOrder, 1.6);
}
BENCHMARK(BM_PkSweepSurface4Modes200Speeds10MachsPiston)->Unit(benchmark::kMillisecond);

void BM_PkSweepSurface4Modes200Speeds10MachsTheodorsen(benchmark::State& state) {
  run_sweep(state, AerodynamicTheory::Theodorsen, 0.0);
}
BENCHMARK(BM_PkSweepSurface4Modes200Speeds10MachsTheodorsen)->Unit(benchmark::kMillisecond);

}  // namespace
