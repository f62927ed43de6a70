// Google Benchmark: one 60 s trajectory of saturn-c5-like (40-100 s, coefficients interpolated
// between its bands), three representations x seven coordinates, output every 0.05 s, single
// threaded. Goal: < 50 ms on one core. Physical estimate: 60 s / 3.85 ms = 15,600 RK4 steps of
// the 18-state system (four stages of an 18 x 18 product per representation) plus the wind
// forces of PP and PWLG at two stages per step (the penetration kernels reach 0.3-1.3 km: some
// tens of wind-table intervals each). The wind is a deterministic test table over 0-40 km (the
// catalog profiles end at 19.5 km, below a 60 s vertical flight's end).
// Run: build/tests/bench/trajectory_response_bench

#include <benchmark/benchmark.h>

#include <cmath>

#include "api/process/freed_memory_reuse.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "core/response/trajectory_response.hpp"

namespace {

using namespace aeroresp;

wind::WindProfile bench_wind() {
  std::vector<double> alt, w;
  for (double h = 0.0; h <= 40000.0; h += 25.0) {
    alt.push_back(h);
    // A 60 m/s jet near 12 km with shears of a few hundred metres' to a few kilometres' scale.
    w.push_back(60.0 * std::exp(-std::pow((h - 12000.0) / 5000.0, 2)) + 4.0 * std::sin(h / 170.0) + 2.5 * std::sin(h / 61.0 + 1.0));
  }
  return wind::WindProfile(alt, w, "W-E");
}

void BM_Trajectory60s(benchmark::State& state) {
  api::keep_freed_memory_for_reuse();
  const auto& v = *api::catalog_vehicle("saturn-c5-like");
  const auto wind = bench_wind();
  const std::vector<aero::Representation> reps{aero::Representation::InstantaneousImmersion,
                                               aero::Representation::PurePenetration,
                                               aero::Representation::PenetrationWithLiftGrowth};
  const std::vector<std::string> coordinates{"eta1", "eta2", "xi1", "phi", "beta_c", "q_alpha",
                                             "bending_moment@sic_sii_interstage"};
  response::TrajectorySettings s;
  s.from_s = 40.0;
  s.to_s = 100.0;
  s.output_dt_s = 0.05;
  for (auto _ : state) {
    const auto r = response::trajectory_response(v, wind, reps, coordinates, s);
    benchmark::DoNotOptimize(r.time_s.data());
    state.counters["steps"] = static_cast<double>(r.steps);
  }
}
BENCHMARK(BM_Trajectory60s)->Unit(benchmark::kMillisecond);

// The same flight with its preparation (every band's model and growth-function kernels) done
// once: what each further wind costs, as each profile of a trajectory ensemble does.
void BM_Trajectory60sPreparedFlight(benchmark::State& state) {
  api::keep_freed_memory_for_reuse();
  const auto& v = *api::catalog_vehicle("saturn-c5-like");
  const auto wind = bench_wind();
  response::TrajectorySettings s;
  s.from_s = 40.0;
  s.to_s = 100.0;
  s.output_dt_s = 0.05;
  const response::TrajectoryFlight flight(
      v, {aero::Representation::InstantaneousImmersion, aero::Representation::PurePenetration, aero::Representation::PenetrationWithLiftGrowth},
      {"eta1", "eta2", "xi1", "phi", "beta_c", "q_alpha", "bending_moment@sic_sii_interstage"}, s);
  for (auto _ : state) {
    const auto r = flight.fly(wind);
    benchmark::DoNotOptimize(r.time_s.data());
  }
}
BENCHMARK(BM_Trajectory60sPreparedFlight)->Unit(benchmark::kMillisecond);

}  // namespace
