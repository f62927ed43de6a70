// Google Benchmark: the computation tests/reference/wind_response_reference.py does in SciPy,
// in process, for the like-for-like speed ratio against the SciPy reference (tests/reference/): saturn-c5-like's 70 s band, the
// impulsive responses of II, PP and PWLG (kernels computed, the model and growth functions
// included), and the Duhamel wind response of y0, phi, eta1, eta2, xi1, xi2, beta_c over the
// band's window. No extremes, no JSON: the reference computes neither.
//
// The wind: the reference's synthetic table (25 m from 5,000 to 14,500 m) read from the JSON
// file $AERORESP_REFERENCE_WIND ({"altitude_m": [...], "wind_mps": [...]}, which the reference
// script writes); without it, a table on the same altitudes (the cost depends on the grid, not
// the values). More benchmarks split the time: kernels only, convolution with cached kernels
// (their trajectories), one more profile of an ensemble, the bank made of computed kernels, and
// a cached band (the prepared kernels from the cache's bytes).
// Run: build/tests/bench/reference_band_bench

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "api/process/freed_memory_reuse.hpp"
#include "api/jobs/cached_kernels.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "api/inputs/wind_json.hpp"
#include "core/response/band_kernel_bank.hpp"
#include "core/response/band_wind_response.hpp"

namespace {

using namespace aeroresp;

const std::vector<aero::Representation> kReps{aero::Representation::InstantaneousImmersion,
                                              aero::Representation::PurePenetration,
                                              aero::Representation::PenetrationWithLiftGrowth};
const std::vector<std::string> kCoordinates{"y0", "phi", "eta1", "eta2", "xi1", "xi2", "beta_c"};
constexpr double kFlightTime = 70.0;

wind::WindProfile reference_wind() {
  if (const char* path = std::getenv("AERORESP_REFERENCE_WIND")) {
    std::ifstream in(path);
    nlohmann::json table = nlohmann::json::parse(in);
    table["component"] = "W-E";
    return api::parse_wind(table, "/wind");
  }
  nlohmann::json table{{"component", "W-E"}};
  std::vector<double> altitude, speed;
  for (double h = 5000.0; h <= 14500.0 + 1.0; h += 25.0) {
    altitude.push_back(h);
    speed.push_back(5.0 + 35.0 * std::exp(-std::pow((h - 12000.0) / 2500.0, 2)) + 1.5 * std::sin(h / 60.0));
  }
  table["altitude_m"] = altitude;
  table["wind_mps"] = speed;
  return api::parse_wind(table, "/wind");
}

void BM_ReferenceBandKernelsComputed(benchmark::State& state) {
  api::keep_freed_memory_for_reuse();  // as the CLI and server do
  const auto& v = *api::catalog_vehicle("saturn-c5-like");
  const auto& band = *v.band_at(kFlightTime);
  const auto wind = reference_wind();
  const response::WindResponseOptions settings;
  for (auto _ : state) {
    const auto r = response::band_wind_response(v, band, wind, kReps, kCoordinates, settings);
    benchmark::DoNotOptimize(r.responses.size());
  }
}

void BM_ReferenceBandKernelsOnly(benchmark::State& state) {
  api::keep_freed_memory_for_reuse();  // as the CLI and server do (run alone, it would time page faults)
  const auto& v = *api::catalog_vehicle("saturn-c5-like");
  const auto& band = *v.band_at(kFlightTime);
  const auto wind = reference_wind();
  const response::WindResponseOptions settings;
  const double duration = response::record_duration_s(band, wind) + 1e-9;
  for (auto _ : state) {
    const auto k = response::band_impulse_responses(v, band, kReps, duration, settings);
    benchmark::DoNotOptimize(k.size());
  }
}

// The band's kernels for the record of `wind`, computed outside the timed loop.
response::ImpulseResponses reference_kernels(const vehicle::Vehicle& v, const vehicle::VehicleBand& band,
                                             const wind::WindProfile& wind, const response::WindResponseOptions& settings) {
  return response::band_impulse_responses(v, band, kReps, response::record_duration_s(band, wind) + 1e-9, settings);
}

// The reference band, its wind and its kernels, computed outside the timed loops.
struct ReferenceBandWithKernels {
  const vehicle::Vehicle& vehicle = *api::catalog_vehicle("saturn-c5-like");
  const vehicle::VehicleBand& band = *vehicle.band_at(kFlightTime);
  const wind::WindProfile wind = reference_wind();
  const response::WindResponseOptions settings;
  const response::ImpulseResponses kernels = reference_kernels(vehicle, band, wind, settings);

  response::BandKernelBank bank() const {
    return {vehicle, band, kReps, kCoordinates, settings, kernels, wind.min_altitude_m()};
  }
};

void BM_ReferenceBandConvolutionCachedKernels(benchmark::State& state) {
  const ReferenceBandWithKernels r;
  for (auto _ : state) {
    const auto out = response::band_wind_response(r.vehicle, r.band, r.wind, kReps, kCoordinates, r.settings, &r.kernels);
    benchmark::DoNotOptimize(out.responses.size());
  }
}

// One more profile of an ensemble: the band's kernels computed once and
// prepared as a bank (core/response/band_kernel_bank.hpp); what each further wind costs, the
// same 21 convolutions at the window's samples. The reference's --ensemble route times the same.
void BM_ReferenceBandEnsembleProfile(benchmark::State& state) {
  api::keep_freed_memory_for_reuse();
  const ReferenceBandWithKernels r;
  response::BandKernelBank bank = r.bank();
  for (auto _ : state) {
    const auto out = bank.respond(r.wind);
    benchmark::DoNotOptimize(out.responses.size());
  }
}

// The bank made of computed kernels: their projection onto the coordinates, their sampling on
// the convolution grid and their spectra (what a job with cold kernels does once per band).
void BM_ReferenceBandBankFromKernels(benchmark::State& state) {
  api::keep_freed_memory_for_reuse();
  const ReferenceBandWithKernels r;
  for (auto _ : state) {
    response::BandKernelBank bank = r.bank();
    benchmark::DoNotOptimize(&bank);
  }
}

// A cached band: what a wind_response job of this band does on a cache hit, in process — the
// prepared kernels' bytes as the impulse-response cache returns them (api/jobs/cached_kernels.hpp)
// decoded, the bank made of them (its FFT plan included) and the wind convolved.
void BM_ReferenceBandCachedBand(benchmark::State& state) {
  api::keep_freed_memory_for_reuse();
  const ReferenceBandWithKernels r;
  const std::string bytes = api::encode_prepared_kernels(r.bank().prepared());
  state.counters["entry_bytes"] = static_cast<double>(bytes.size());
  for (auto _ : state) {
    response::BandKernelBank bank(r.band, r.settings, r.wind.min_altitude_m(), *api::decode_prepared_kernels(bytes));
    const auto out = bank.respond(r.wind);
    benchmark::DoNotOptimize(out.responses.size());
  }
}

BENCHMARK(BM_ReferenceBandKernelsComputed)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReferenceBandKernelsOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReferenceBandConvolutionCachedKernels)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReferenceBandEnsembleProfile)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReferenceBandBankFromKernels)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReferenceBandCachedBand)->Unit(benchmark::kMillisecond);

}  // namespace
