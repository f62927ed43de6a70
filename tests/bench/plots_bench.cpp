// Google Benchmark: what GET /v1/jobs/{id}/plots/{name}.svg and result.csv cost for the largest
// example results (wind_response: 5 bands x 3 representations x 6 coordinates; impulse_response:
// 20 s at 0.01 s, 3 representations x 7 coordinates). The route parses the stored result once per
// job (then keeps it), so parsing is measured apart from drawing.
// Run: build/tests/bench/plots_bench

#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "api/process/freed_memory_reuse.hpp"
#include "api/outputs/csv_export.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/outputs/plots/plot_catalog.hpp"
#include "api/resources.hpp"

namespace {

using nlohmann::json;

struct Example {
  json job, result;
  std::string text;
};

const Example& example(const std::string& name) {
  static std::map<std::string, Example> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    Example e;
    e.job = json::parse(*aeroresp::api::resource("api/examples/" + name + ".json"));
    e.result = aeroresp::api::run_job(e.job);
    e.text = e.result.dump();
    it = cache.emplace(name, std::move(e)).first;
  }
  return it->second;
}

void BM_ParseStoredResult(benchmark::State& state, const char* name) {
  const Example& e = example(name);
  for (auto _ : state) benchmark::DoNotOptimize(json::parse(e.text));
  state.counters["bytes"] = static_cast<double>(e.text.size());
}

void BM_RenderOnePlot(benchmark::State& state, const char* name, const char* plot) {
  const Example& e = example(name);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const auto svg = aeroresp::api::plots::render_plot(e.job, e.result, plot);
    bytes = svg->size();
    benchmark::DoNotOptimize(svg);
  }
  state.counters["svg_bytes"] = static_cast<double>(bytes);
}

// Every figure of the result, as a dashboard that opens them all would ask for.
void BM_RenderEveryPlot(benchmark::State& state, const char* name) {
  const Example& e = example(name);
  const auto list = aeroresp::api::plots::plots_for(e.job, e.result);
  for (auto _ : state) {
    for (const auto& p : list) benchmark::DoNotOptimize(aeroresp::api::plots::render_plot(e.job, e.result, p.name));
  }
  state.counters["plots"] = static_cast<double>(list.size());
}

void BM_RenderCsv(benchmark::State& state, const char* name, const char* table) {
  const Example& e = example(name);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const auto csv = aeroresp::api::render_csv(e.result, table);
    bytes = csv->size();
    benchmark::DoNotOptimize(csv);
  }
  state.counters["csv_bytes"] = static_cast<double>(bytes);
}

const bool kAllocator = (aeroresp::api::keep_freed_memory_for_reuse(), true);

BENCHMARK_CAPTURE(BM_ParseStoredResult, wind_response, "wind_response")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ParseStoredResult, impulse_response, "impulse_response")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderOnePlot, wind_70s_eta1, "wind_response", "wind_70s_eta1")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderOnePlot, response_eta1, "impulse_response", "response_eta1")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderEveryPlot, wind_response, "wind_response")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderCsv, wind_responses, "wind_response", "responses")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderCsv, impulse_responses, "impulse_response", "responses")->Unit(benchmark::kMillisecond);

}  // namespace
