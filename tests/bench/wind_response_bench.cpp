// Google Benchmark: wind responses of saturn-c5-like to profile-1-like, five bands (50-90 s) x
// three representations x six coordinates, with extremes and ratio tables, single-threaded.
// Goals: impulsive responses cached < 300 ms; cold (computed too) < 1 s.
// Run: build/tests/bench/wind_response_bench

#include <benchmark/benchmark.h>

#include "api/process/freed_memory_reuse.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "api/inputs/wind_json.hpp"
#include "core/response/band_wind_response.hpp"
#include "core/statistics/extreme_excursions.hpp"
#include "core/statistics/ratio_table.hpp"

namespace {

using namespace aeroresp;

const std::vector<aero::Representation> kReps{aero::Representation::InstantaneousImmersion,
                                              aero::Representation::PurePenetration,
                                              aero::Representation::PenetrationWithLiftGrowth};
const std::vector<std::string> kCoordinates{"eta1", "eta2", "xi1", "xi2", "beta_c", "phi"};

std::size_t statistics_and_ratios(const response::BandWindResponse& r) {
  statistics::EnvelopeSelection selection;
  selection.min_range_fraction = 0.0;  // as the wind_response job
  statistics::BandStatistics stats;
  for (const auto& [code, per] : r.responses) {
    for (const auto& [name, series] : per) {
      try {
        stats[code][name] =
            statistics::analyze_extremes(statistics::select_envelope_extremes(r.altitude_m, series, selection));
      } catch (const std::invalid_argument&) {
      }
    }
  }
  try {
    return statistics::ratio_table(stats, r.flight_time_s, "PWLG").size();
  } catch (const std::invalid_argument&) {
    return 0;
  }
}

void run(benchmark::State& state, bool cached) {
  api::keep_freed_memory_for_reuse();
  const auto& v = *api::catalog_vehicle("saturn-c5-like");
  const auto wind = api::catalog_wind("profile-1-like");
  const response::WindResponseOptions settings;
  std::map<double, response::ImpulseResponses> cache;
  if (cached) {
    for (double t : {50.0, 60.0, 70.0, 80.0, 90.0}) {
      const auto& band = *v.band_at(t);
      cache[t] = response::band_impulse_responses(v, band, kReps, response::record_duration_s(band, *wind) + 0.1, settings);
    }
  }
  for (auto _ : state) {
    std::size_t rows = 0;
    for (double t : {50.0, 60.0, 70.0, 80.0, 90.0}) {
      const auto& band = *v.band_at(t);
      const auto r = response::band_wind_response(v, band, *wind, kReps, kCoordinates, settings,
                                                  cached ? &cache.at(t) : nullptr);
      rows += statistics_and_ratios(r);
    }
    benchmark::DoNotOptimize(rows);
  }
}

void BM_WindResponseFiveBandsCached(benchmark::State& state) { run(state, true); }
void BM_WindResponseFiveBandsCold(benchmark::State& state) { run(state, false); }
BENCHMARK(BM_WindResponseFiveBandsCached)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WindResponseFiveBandsCold)->Unit(benchmark::kMillisecond);

}  // namespace
