// Google Benchmark: the wind_ensemble job in-process: generated profile-1-like
// profiles x 5 bands (50-90 s) x 3 representations x 4 coordinates, impulsive responses cached
// (a warm in-memory cache), single-threaded; and its parts: generating a profile, and one
// profile's five bands through the kernel banks with the paired statistics; and one statistic's
// summary over 1,000 profiles with its 1,000-resample bootstrap (a 1,000-profile ensemble of
// this job summarizes 150 of them).
// Run: build/tests/bench/wind_ensemble_bench [--benchmark_filter=...]

#include <benchmark/benchmark.h>

#include <map>

#include "api/process/freed_memory_reuse.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/jobs/wind_ensemble/ensemble_winds.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "core/response/band_kernel_bank.hpp"
#include "core/statistics/ensemble_statistics.hpp"
#include "core/wind/spectral_wind_model.hpp"
#include "core/statistics/paired_extremes.hpp"

namespace {

using namespace aeroresp;
using nlohmann::json;

class MapCache : public api::ResultCache {
 public:
  std::optional<std::string> find(std::string_view kind, std::string_view key) override {
    const auto it = entries_.find(std::string(kind) + '\n' + std::string(key));
    if (it == entries_.end()) return std::nullopt;
    return it->second;
  }
  void store(std::string_view kind, std::string_view key, std::string_view bytes) override {
    entries_[std::string(kind) + '\n' + std::string(key)] = std::string(bytes);
  }

 private:
  std::map<std::string, std::string> entries_;
};

json job(std::int64_t count) {
  return {{"kind", "wind_ensemble"},
          {"vehicle", "saturn-c5-like"},
          {"flight_times_s", {50, 60, 70, 80, 90}},
          {"aero", {"II", "PP", "PWLG"}},
          {"coordinates", {"eta1", "eta2", "xi1", "beta_c"}},
          {"winds", {{"generator", {{"model", "profile-1-like"}, {"count", count}, {"seed", 1}}}}}};
}

void BM_WindEnsembleJobCached(benchmark::State& state) {
  api::keep_freed_memory_for_reuse();
  MapCache cache;
  {
    api::JobContext warm({}, &cache);
    api::run_job(job(1), warm);  // fills the cache with the kernels
  }
  for (auto _ : state) {
    api::JobContext context({}, &cache);
    const json r = api::run_job(job(state.range(0)), context);
    benchmark::DoNotOptimize(r.size());
  }
  state.counters["profiles_per_s"] =
      benchmark::Counter(static_cast<double>(state.range(0)) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WindEnsembleJobCached)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_GenerateProfile(benchmark::State& state) {
  const api::EnsembleWinds winds(job(1000)["winds"], "/winds");
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(winds.profile(i++ % 1000));
}
BENCHMARK(BM_GenerateProfile)->Unit(benchmark::kMillisecond);

void BM_ProfileFiveBandsThroughBanks(benchmark::State& state) {
  const auto& v = *api::catalog_vehicle("saturn-c5-like");
  const std::vector<aero::Representation> reps{aero::Representation::InstantaneousImmersion,
                                               aero::Representation::PurePenetration,
                                               aero::Representation::PenetrationWithLiftGrowth};
  const std::vector<std::string> codes{"II", "PP", "PWLG"}, coordinates{"eta1", "eta2", "xi1", "beta_c"};
  const api::EnsembleWinds winds(job(1000)["winds"], "/winds");
  const auto wind = winds.profile(0);
  const response::WindResponseOptions settings;
  std::vector<response::BandKernelBank> banks;
  for (double t : {50.0, 60.0, 70.0, 80.0, 90.0}) {
    const auto& band = *v.band_at(t);
    const auto kernels = response::band_impulse_responses(v, band, reps, response::record_duration_s(band, *wind) + 0.1,
                                                          settings);
    banks.emplace_back(v, band, reps, coordinates, settings, kernels, wind->min_altitude_m());
  }
  const statistics::PairingOptions pairing = [] {
    statistics::PairingOptions p;
    p.selection.min_range_fraction = 0.0;
    return p;
  }();
  for (auto _ : state) {
    std::size_t rows = 0;
    for (auto& bank : banks) {
      const auto r = bank.respond(*wind);
      rows += statistics::analyze_band(r.altitude_m, r.responses, codes, coordinates, "PWLG", r.flight_time_s, pairing)
                  .rows.size();
    }
    benchmark::DoNotOptimize(rows);
  }
}
BENCHMARK(BM_ProfileFiveBandsThroughBanks)->Unit(benchmark::kMillisecond);

void BM_SummarizeSampleBootstrap(benchmark::State& state) {
  std::vector<double> values(1000);
  wind::SplitMix64 rng(3);
  for (double& v : values) v = 1.0 + 0.1 * rng.uniform();
  for (auto _ : state) benchmark::DoNotOptimize(statistics::summarize_sample(values, 0.95, 1000, 11).ci_lower);
}
BENCHMARK(BM_SummarizeSampleBootstrap)->Unit(benchmark::kMillisecond);

}  // namespace
