// Google Benchmark: the turbulence response of one band of saturn-c5-like (70 s), three
// representations x 7 outputs x 2,000 log-spaced frequencies (0.01-20 Hz): transformed growth
// forcing, frequency responses, PSDs and spectral statistics (goal < 20 ms), plus
// the adequacy table, and the same job through api::run_job with and without its two-way check.
// Run: build/tests/bench/turbulence_response_bench

#include <benchmark/benchmark.h>

#include "api/process/freed_memory_reuse.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "core/frequency_domain/immersion_adequacy.hpp"
#include "core/frequency_domain/turbulence_response.hpp"

namespace {

using namespace aeroresp;

const std::vector<aero::Representation> kReps{aero::Representation::InstantaneousImmersion,
                                              aero::Representation::PurePenetration,
                                              aero::Representation::PenetrationWithLiftGrowth};
const std::vector<std::string> kOutputs{"phi", "eta1", "eta2", "xi1", "beta_c", "alpha", "q_alpha"};

void BM_TurbulenceBand(benchmark::State& state) {
  api::keep_freed_memory_for_reuse();
  const auto& v = *api::catalog_vehicle("saturn-c5-like");
  const auto& band = *v.band_at(70.0);
  const auto f = response::frequency_grid(0.01, 20.0, 2000, true);
  const wind::TurbulenceSpectrum spectrum{wind::TurbulenceForm::VonKarman, 2.0, 300.0};
  for (auto _ : state) {
    const auto r = response::band_turbulence_response(v, band, spectrum, kReps, kOutputs, f);
    const auto table = response::immersion_adequacy(r, aero::Representation::PenetrationWithLiftGrowth);
    benchmark::DoNotOptimize(table.size());
  }
}
BENCHMARK(BM_TurbulenceBand)->Unit(benchmark::kMillisecond);

void job(benchmark::State& state, bool verify) {
  api::keep_freed_memory_for_reuse();
  const nlohmann::json j = {{"kind", "turbulence_response"},
                            {"vehicle", "saturn-c5-like"},
                            {"flight_times_s", {70}},
                            {"coordinates", kOutputs},
                            {"spectrum", {{"sigma_mps", 2.0}, {"scale_m", 300}}},
                            {"frequency_hz", {{"from", 0.01}, {"to", 20}, {"count", 2000}}},
                            {"verify", verify}};
  for (auto _ : state) benchmark::DoNotOptimize(api::run_job(j).size());
}
void BM_TurbulenceJob(benchmark::State& state) { job(state, false); }
void BM_TurbulenceJobWithCheck(benchmark::State& state) { job(state, true); }
BENCHMARK(BM_TurbulenceJob)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TurbulenceJobWithCheck)->Unit(benchmark::kMillisecond);

}  // namespace
