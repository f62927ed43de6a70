// Google Benchmark: impulsive response of the 18-state saturn-c5-like system at 70 s, 20 s
// record (goals: exact < 5 ms, rk4-paper < 50 ms). Includes the growth-function
// forcing, excludes model assembly.
// Run: build/tests/bench/impulse_response_bench

#include <benchmark/benchmark.h>

#include "api/process/freed_memory_reuse.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "core/dynamics/gust_entry_response.hpp"

namespace {

using namespace aeroresp;

struct Setup {
  const vehicle::Vehicle& v = *api::catalog_vehicle("saturn-c5-like");
  const vehicle::VehicleBand& band = *v.band_at(70.0);
  dynamics::SecondOrderModel model = dynamics::assemble_equations_of_motion(band, v.body);
  dynamics::LinearSystem sys = model.state_space();
  aero::GrowthFunctions growth = [this] {
    const auto shapes = band.mode_shapes();
    return aero::GrowthFunctions(v.body, {band.mach, band.velocity_mps, band.dynamic_pressure_pa}, band.cg_station_m,
                                 shapes);
  }();
};

void run(benchmark::State& state, dynamics::Integrator integrator) {
  api::keep_freed_memory_for_reuse();  // as the CLI and server do
  static const Setup s;
  dynamics::GustEntryOptions settings;
  settings.integrator = integrator;
  settings.schedule = s.band.rk4_schedule;
  for (auto _ : state) {
    benchmark::DoNotOptimize(dynamics::gust_entry_response(s.model, s.sys, s.growth,
                                                           aero::Representation::PenetrationWithLiftGrowth,
                                                           aero::WindInput::Impulse, settings));
  }
}

void BM_ImpulseResponse20sExact(benchmark::State& state) { run(state, dynamics::Integrator::Exact); }
void BM_ImpulseResponse20sRk4Paper(benchmark::State& state) { run(state, dynamics::Integrator::Rk4Paper); }
BENCHMARK(BM_ImpulseResponse20sExact)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ImpulseResponse20sRk4Paper)->Unit(benchmark::kMillisecond);

}  // namespace
