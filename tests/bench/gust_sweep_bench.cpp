// Sinusoidal gust sweeps: a 400-wavelength single-mode sweep (goal < 20 ms) and a
// 100-wavelength coupled sweep with the impulsive responses already computed (goal < 500 ms),
// both for the catalog C-5 at 80 s, first bending mode, 3 gust cycles.

#include <benchmark/benchmark.h>

#include <map>
#include <numbers>

#include "api/process/freed_memory_reuse.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "core/dynamics/equations_of_motion.hpp"
#include "core/gust/coupled_gust_sweep.hpp"
#include "core/gust/gust_sweep.hpp"
#include "core/response/band_wind_response.hpp"
#include "core/response/output_coordinates.hpp"
#include "core/response/output_kernel.hpp"

namespace {

using namespace aeroresp;

const vehicle::Vehicle& c5() {
  static const auto v = api::catalog_vehicle("saturn-c5-like");
  return *v;
}

std::vector<double> wavelengths(int count, double from, double to) {
  std::vector<double> l;
  for (int i = 0; i < count; ++i) l.push_back(from + (to - from) * i / (count - 1));
  return l;
}

// The example job's model: attached flow, two separated regions.
gust::SingleModeGustModel example_model() {
  const auto& band = *c5().band_at(80.0);
  gust::GustAeroConfiguration c;
  c.reference_area_m2 = std::numbers::pi * 5.029 * 5.029;
  c.reference_length_m = 10.058;
  gust::SeparatedFlowRegion tower{1.1, 10.5, 11.5767, 0.6, 0.4, 0.15, 0.005, 0, 0, 0};
  gust::SeparatedFlowRegion flare{33.0, 40.5, 42.781, 0.5, 0.8, -0.3, 0, 0, 0, 0};
  c.separated_regions = {tower, flare};
  return gust::single_mode_gust_model(c5().body, band.bending_modes[0], 1, {band.velocity_mps, band.dynamic_pressure_pa}, c);
}

void BM_SingleModeSweep400(benchmark::State& state) {
  api::keep_freed_memory_for_reuse();  // as the CLI and server do
  const auto model = example_model();
  const auto l = wavelengths(400, 50.0, 3000.0);
  gust::GustSweepOptions s;
  s.amplitude_mps = 5.0;
  s.cycles = 3;
  s.characteristic_length_m = c5().body.length_m();
  for (auto _ : state) {
    auto rows = gust::single_mode_gust_sweep(model, l, s);
    auto ext = gust::extreme_force_wavelengths(rows);
    benchmark::DoNotOptimize(rows.data());
    benchmark::DoNotOptimize(ext.max.data());
  }
}
BENCHMARK(BM_SingleModeSweep400)->Unit(benchmark::kMillisecond);

void BM_CoupledSweep100Cached(benchmark::State& state) {
  api::keep_freed_memory_for_reuse();
  const auto& band = *c5().band_at(80.0);
  const auto model = dynamics::assemble_equations_of_motion(band, c5().body);
  const auto l = wavelengths(100, 100.0, 2000.0);
  const gust::CoupledSweepOptions cs;
  double record = 0.0;
  for (double x : l) record = std::max(record, gust::coupled_record_s({5.0, x, 3, band.velocity_mps}, cs));
  const auto kernels = response::band_impulse_responses(c5(), band, {aero::Representation::PurePenetration}, record + 1e-6, {});
  const auto& tr = kernels.at(aero::Representation::PurePenetration).trajectory;
  std::vector<Eigen::Index> indices;
  for (std::size_t i = 0; i < model.coordinates.size(); ++i) {
    if (model.coordinates[i] != "beta_c_dd" && model.coordinates[i] != "beta_c_4d") indices.push_back(static_cast<Eigen::Index>(i));
  }
  const auto n = static_cast<Eigen::Index>(model.size());
  for (auto _ : state) {
    double sum = 0.0;
    for (double x : l) {
      const auto m = gust::coupled_sinusoid_maxima(tr, n, indices, {5.0, x, 3, band.velocity_mps}, cs);
      sum += m[2].value;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["coordinates"] = static_cast<double>(indices.size());
  state.counters["record_s"] = record;
}
BENCHMARK(BM_CoupledSweep100Cached)->Unit(benchmark::kMillisecond);

// The coupled gust_sweep job's loop, 100 wavelengths, two representations (PP, PWLG) and the
// report's coordinates through output coordinates (a bending moment, an acceleration, q alpha,
// eta1), impulsive responses already computed: each wavelength projecting the trajectories onto
// the outputs again (`FromTrajectories`, the job before its prepared kernels) against the
// kernels tabulated once per representation (`PreparedKernels`, the job now). Same maxima.
struct CoupledJobSetup {
  std::vector<double> l = wavelengths(100, 100.0, 2000.0);
  gust::CoupledSweepOptions cs;
  std::vector<aero::Representation> reps{aero::Representation::PurePenetration,
                                         aero::Representation::PenetrationWithLiftGrowth};
  response::ImpulseResponses kernels;
  std::vector<response::OutputCoordinate> outputs;
  double velocity = 0.0;
  CoupledJobSetup() {
    const auto& band = *c5().band_at(80.0);
    velocity = band.velocity_mps;
    const auto model = dynamics::assemble_equations_of_motion(band, c5().body);
    double record = 0.0;
    for (double x : l) record = std::max(record, gust::coupled_record_s({5.0, x, 3, velocity}, cs));
    kernels = response::band_impulse_responses(c5(), band, reps, record + 1e-6, {});
    for (const char* name : {"eta1", "q_alpha", "bending_moment@sic_sii_interstage", "lateral_acceleration@instrument_unit"}) {
      outputs.push_back(*response::output_coordinate(model, band, name, c5().stations));
    }
  }
};

void BM_CoupledSweepJob100FromTrajectories(benchmark::State& state) {
  api::keep_freed_memory_for_reuse();
  const CoupledJobSetup s;
  for (auto _ : state) {
    double sum = 0.0;
    for (double x : s.l) {
      for (const auto rep : s.reps) sum += gust::coupled_sinusoid_maxima(s.kernels.at(rep), s.outputs, {5.0, x, 3, s.velocity}, s.cs)[0].value;
    }
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_CoupledSweepJob100FromTrajectories)->Unit(benchmark::kMillisecond);

void BM_CoupledSweepJob100PreparedKernels(benchmark::State& state) {
  api::keep_freed_memory_for_reuse();
  const CoupledJobSetup s;
  for (auto _ : state) {
    std::map<aero::Representation, std::vector<response::OutputKernelTable>> tables;
    for (const auto rep : s.reps) {
      for (const auto& o : s.outputs) tables[rep].push_back(response::output_kernel_table(s.kernels.at(rep), o));
    }
    double sum = 0.0;
    for (double x : s.l) {
      for (const auto rep : s.reps) sum += gust::coupled_sinusoid_maxima(tables.at(rep), {5.0, x, 3, s.velocity}, s.cs)[0].value;
    }
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_CoupledSweepJob100PreparedKernels)->Unit(benchmark::kMillisecond);

}  // namespace
