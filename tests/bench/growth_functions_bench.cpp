// Google Benchmark: CR-326 growth functions of the catalog vehicle at 70 s.
// Goal: the three step growth functions over 0.5 s at 0.0005 s steps in < 2 ms.
// Run: build/tests/bench/growth_functions_bench

#include <benchmark/benchmark.h>

#include "api/inputs/vehicle_json.hpp"
#include "core/aero/growth_functions.hpp"

namespace {

using namespace aeroresp;

aero::GrowthFunctions make_growth(aero::GrowthMethod method) {
  const auto v = api::catalog_vehicle("saturn-c5-like");
  const auto& band = *v->band_at(70.0);
  const auto shapes = band.mode_shapes();
  return aero::GrowthFunctions(v->body, {band.mach, band.velocity_mps, band.dynamic_pressure_pa}, band.cg_station_m,
                               shapes, method);
}

std::vector<double> grid() {
  std::vector<double> t;
  for (int i = 0; i <= 1000; ++i) t.push_back(0.0005 * i);
  return t;
}

void BM_StepGrowthFunctionsThreeRepresentations70s(benchmark::State& state) {
  const auto times = grid();
  const auto v = api::catalog_vehicle("saturn-c5-like");  // parse outside the timed loop
  for (auto _ : state) {
    // Construction is timed too: it fits the mode shapes and sets up the lift-growth integrals.
    const auto g = make_growth(aero::GrowthMethod::ClosedForm);
    for (auto rep : {aero::Representation::PenetrationWithLiftGrowth, aero::Representation::PurePenetration,
                     aero::Representation::InstantaneousImmersion}) {
      benchmark::DoNotOptimize(g.series(rep, aero::WindInput::Step, times));
    }
  }
}
BENCHMARK(BM_StepGrowthFunctionsThreeRepresentations70s)->Unit(benchmark::kMillisecond);

void BM_ImpulseGrowthFunctionPWLG70s(benchmark::State& state) {
  const auto times = grid();
  const auto g = make_growth(aero::GrowthMethod::ClosedForm);
  for (auto _ : state) {
    benchmark::DoNotOptimize(g.series(aero::Representation::PenetrationWithLiftGrowth, aero::WindInput::Impulse, times));
  }
}
BENCHMARK(BM_ImpulseGrowthFunctionPWLG70s)->Unit(benchmark::kMillisecond);

void BM_StepGrowthFunctionPWLGQuadrature70s(benchmark::State& state) {
  std::vector<double> times;
  for (int i = 0; i <= 100; ++i) times.push_back(0.005 * i);
  const auto g = make_growth(aero::GrowthMethod::Quadrature);
  for (auto _ : state) {
    benchmark::DoNotOptimize(g.series(aero::Representation::PenetrationWithLiftGrowth, aero::WindInput::Step, times));
  }
}
BENCHMARK(BM_StepGrowthFunctionPWLGQuadrature70s)->Unit(benchmark::kMillisecond);

}  // namespace
