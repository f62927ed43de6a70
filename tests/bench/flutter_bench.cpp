// Google Benchmark: p-k sweeps of a 4-mode flutter model over 200 speeds x 10 Mach numbers
// with the exact linearized supersonic coefficients (Garrick & Rubinow kernel).
// Goal: the whole sweep in < 100 ms.
// Run: <build>/tests/bench/flutter_bench
// The model is two typical-section strips (plunge and pitch each, seed App. I section:
// a = -0.2, x_alpha = 0.2, r_alpha^2 = 0.25, mu = 30) joined by plunge and pitch springs, so
// every eigenproblem is a full 8 x 8 one. "Tabulated" tables A(k) once per Mach number
// (TabulatedAerodynamics on k in [1e-3, 6], 24 points per decade, dk <= 0.05; its
// construction is included in the timing); "Exact" evaluates
// the kernel quadrature at every p-k iteration.

#include <benchmark/benchmark.h>

#include <vector>

#include "core/flutter/pk_method.hpp"
#include "core/unsteady_aero/tabulated_aerodynamics.hpp"
#include "core/flutter/typical_section.hpp"

namespace {

using namespace aeroresp::flutter;

FlutterModel two_strip_model() {
  TypicalSection root;
  root.elastic_axis_a = -0.2;
  root.center_of_gravity_x_alpha = 0.2;
  root.radius_of_gyration_squared = 0.25;
  root.mass_ratio_mu = 30.0;
  root.frequency_ratio_sigma = 0.5;
  root.theory = AerodynamicTheory::Supersonic;
  TypicalSection tip = root;
  tip.frequency_ratio_sigma = 0.8;
  tip.pitch_frequency_rad_s = 1.3;
  const FlutterModel a = typical_section_model(root), b = typical_section_model(tip);
  FlutterModel m = a;
  m.mass = Eigen::MatrixXd::Zero(4, 4);
  m.stiffness = Eigen::MatrixXd::Zero(4, 4);
  m.mass.topLeftCorner(2, 2) = 0.5 * a.mass;  // each strip is half the span
  m.mass.bottomRightCorner(2, 2) = 0.5 * b.mass;
  m.stiffness.topLeftCorner(2, 2) = 0.5 * a.stiffness;
  m.stiffness.bottomRightCorner(2, 2) = 0.5 * b.stiffness;
  for (int dof : {0, 1}) {  // couple h1-h2 and alpha1-alpha2
    const double kc = 0.3 * a.stiffness(dof, dof);
    m.stiffness(dof, dof) += kc;
    m.stiffness(dof + 2, dof + 2) += kc;
    m.stiffness(dof, dof + 2) -= kc;
    m.stiffness(dof + 2, dof) -= kc;
  }
  m.structural_damping_g = Eigen::VectorXd::Constant(4, 0.01);
  m.coordinate_names = {"h1", "alpha1", "h2", "alpha2"};
  // Both strips have the same chord and axis, so one set of 2-D coefficients serves both.
  m.aerodynamic_matrix = [a_axis = root.elastic_axis_a, b = root.semichord_m](double k, double mach) {
    const Eigen::Matrix2cd strip =
        0.5 * plunge_pitch_aerodynamic_matrix(oscillatory_coefficients(AerodynamicTheory::Supersonic, k, mach), a_axis, b);
    Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(4, 4);
    out.topLeftCorner(2, 2) = strip;
    out.bottomRightCorner(2, 2) = strip;
    return out;
  };
  return m;
}

std::vector<double> machs() {
  std::vector<double> out;
  for (int i = 0; i < 10; ++i) out.push_back(1.2 + 0.2 * i);
  return out;
}

std::vector<double> speeds(int count) {
  std::vector<double> out;
  for (int i = 0; i < count; ++i) out.push_back(0.5 + 11.5 * i / (count - 1));  // U/(b omega_alpha) 0.5..12
  return out;
}

void BM_PkSweep4ModesTabulated(benchmark::State& state) {
  const FlutterModel exact = two_strip_model();
  const auto ms = machs();
  const auto us = speeds(200);
  std::size_t crossings = 0, unconverged = 0;
  for (auto _ : state) {
    FlutterModel model = exact;
    model.aerodynamic_matrix = TabulatedAerodynamics(exact.aerodynamic_matrix, ms, 1e-3, 6.0).as_function();
    for (double mach : ms) {
      const FlutterSolution s = solve_pk(model, {1.225, mach}, us);
      crossings += s.crossings.size();
      for (const auto& b : s.branches)
        for (const auto& p : b.points) unconverged += p.converged ? 0 : 1;
      benchmark::DoNotOptimize(s.branches.data());
    }
  }
  state.counters["crossings_per_sweep"] = static_cast<double>(crossings) / state.iterations();
  state.counters["unconverged_points"] = static_cast<double>(unconverged) / state.iterations();
}
BENCHMARK(BM_PkSweep4ModesTabulated)->Unit(benchmark::kMillisecond);

// The parts: building the ten tables, and the sweep with the tables already built.
void BM_AerodynamicTables10Mach(benchmark::State& state) {
  const FlutterModel exact = two_strip_model();
  const auto ms = machs();
  for (auto _ : state) {
    const TabulatedAerodynamics table(exact.aerodynamic_matrix, ms, 1e-3, 6.0);
    benchmark::DoNotOptimize(&table);
  }
}
BENCHMARK(BM_AerodynamicTables10Mach)->Unit(benchmark::kMillisecond);

void BM_PkSweep4ModesPrebuiltTables(benchmark::State& state) {
  FlutterModel model = two_strip_model();
  const auto ms = machs();
  const auto us = speeds(200);
  model.aerodynamic_matrix = TabulatedAerodynamics(model.aerodynamic_matrix, ms, 1e-3, 6.0).as_function();
  for (auto _ : state) {
    for (double mach : ms) {
      const FlutterSolution s = solve_pk(model, {1.225, mach}, us);
      benchmark::DoNotOptimize(s.branches.data());
    }
  }
}
BENCHMARK(BM_PkSweep4ModesPrebuiltTables)->Unit(benchmark::kMillisecond);

// The same sweeps with k converged to 1e-5 instead of the default 1e-6 (frequencies to 1e-5).
void BM_PkSweep4ModesPrebuiltTablesLooseK(benchmark::State& state) {
  FlutterModel model = two_strip_model();
  const auto ms = machs();
  const auto us = speeds(200);
  model.aerodynamic_matrix = TabulatedAerodynamics(model.aerodynamic_matrix, ms, 1e-3, 6.0).as_function();
  PkOptions options;
  options.reduced_frequency_tolerance = 1e-5;
  for (auto _ : state) {
    for (double mach : ms) {
      const FlutterSolution s = solve_pk(model, {1.225, mach}, us, options);
      benchmark::DoNotOptimize(s.branches.data());
    }
  }
}
BENCHMARK(BM_PkSweep4ModesPrebuiltTablesLooseK)->Unit(benchmark::kMillisecond);

void BM_PkSweep4ModesExact(benchmark::State& state) {
  const FlutterModel model = two_strip_model();
  const auto ms = machs();
  const auto us = speeds(200);
  for (auto _ : state) {
    for (double mach : ms) {
      const FlutterSolution s = solve_pk(model, {1.225, mach}, us);
      benchmark::DoNotOptimize(s.branches.data());
    }
  }
}
BENCHMARK(BM_PkSweep4ModesExact)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
