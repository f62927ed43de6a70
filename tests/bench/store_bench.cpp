// Google Benchmark of the job stores (docs/scale-out.md), against a real PostgreSQL
// (the cluster at AERORESP_TEST_PG_URL: scripts/pg-test-cluster start DIR) and a real SQLite
// file in /tmp.
//
//   BM_ClaimComplete/<backend>/threads:8   claim + complete of empty jobs by 8 concurrent
//                                          workers (one node): jobs/s is the items rate.
//   BM_Batch/<backend>/nodes:N/workers:W   a batch of 48 real impulse_response jobs drained by N
//                                          nodes (each a store, its pool, listener and WorkerPool
//                                          with W workers), the same total workers: the wall
//                                          time, whose ratio between 2 and 1 node is the
//                                          coordination overhead.
//
// Run: AERORESP_TEST_PG_URL=... build/tests/bench/store_bench --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/process/freed_memory_reuse.hpp"
#include "server/store/postgresql/pg_connection.hpp"
#include "server/store/postgresql/pg_job_store.hpp"
#include "server/store/sqlite/sqlite_job_store.hpp"
#include "server/worker/worker_pool.hpp"

namespace {

using namespace aeroresp::server;
using nlohmann::json;

std::optional<std::string> pg_url() {
  const char* url = std::getenv("AERORESP_TEST_PG_URL");
  if (url == nullptr || *url == '\0') return std::nullopt;
  return std::string(url);
}

std::string suffix() {
  std::random_device device;
  return std::to_string(device()) + std::to_string(::getpid());
}

// A fresh place for a store: a schema of the cluster, or an SQLite file; removed at the end.
class Place {
 public:
  explicit Place(bool postgresql) {
    if (postgresql) {
      admin_ = std::make_unique<PgConnection>(*pg_url());
      schema_ = "bench_" + suffix();
      admin_->exec("CREATE SCHEMA " + schema_);
      location_ = *pg_url() + (pg_url()->find('?') == std::string::npos ? "?" : "&") +
                  "options=-csearch_path%3D" + schema_;
    } else {
      dir_ = std::filesystem::temp_directory_path() / ("aeroresp-bench-" + suffix());
      std::filesystem::create_directories(dir_);
      location_ = (dir_ / "jobs.db").string();
    }
  }
  ~Place() {
    if (admin_) admin_->exec("DROP SCHEMA " + schema_ + " CASCADE");
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }
  std::unique_ptr<JobStore> open(const std::string& node, int connections) const {
    StoreOptions options;
    options.node = node;
    options.connections = connections;
    return open_job_store(location_, options);
  }

 private:
  std::unique_ptr<PgConnection> admin_;
  std::string schema_;
  std::filesystem::path dir_;
  std::string location_;
};

bool skip_without_postgresql(benchmark::State& state, bool postgresql) {
  if (postgresql && !pg_url()) {
    state.SkipWithError("no AERORESP_TEST_PG_URL (scripts/pg-test-cluster start DIR)");
    return true;
  }
  return false;
}

// Claim + complete of empty jobs: the queue's own cost per job, with 8 workers at once.
void BM_ClaimComplete(benchmark::State& state, bool postgresql) {
  if (skip_without_postgresql(state, postgresql)) return;
  static std::unique_ptr<Place> place;
  static std::unique_ptr<JobStore> store;
  constexpr int kJobsPerThread = 250;
  if (state.thread_index() == 0) {
    // The previous run's threads are joined: replace its store by a fresh one with a full queue.
    store.reset();
    place = std::make_unique<Place>(postgresql);
    store = place->open("bench", state.threads() + 2);
    for (int i = 0; i < kJobsPerThread * state.threads(); ++i) store->submit("extremes", json{{"n", i}});
  }
  std::int64_t done = 0;
  for (auto _ : state) {  // the threads start together here
    while (const auto job = store->claim_next()) {
      if (store->complete(job->id, json::object(), job->attempts)) ++done;
    }
  }
  state.SetItemsProcessed(done);  // summed over the threads: items_per_second is jobs/s
}

json quick_job(int i) {
  return {{"kind", "impulse_response"}, {"vehicle", "saturn-c5-like"}, {"flight_time_s", 30 + 10 * (i % 8)},
          {"aero", {"PWLG"}}, {"input", "impulse"}, {"duration_s", 5}, {"output_dt_s", 0.05},
          {"include_events", false}};
}

// A batch of real jobs on N nodes with W workers each.
void BM_Batch(benchmark::State& state, bool postgresql) {
  if (skip_without_postgresql(state, postgresql)) return;
  aeroresp::api::keep_freed_memory_for_reuse();
  const int nodes = static_cast<int>(state.range(0));
  const int workers = static_cast<int>(state.range(1));
  constexpr int kJobs = 48;
  for (auto _ : state) {
    state.PauseTiming();
    Place place(postgresql);
    std::vector<std::unique_ptr<JobStore>> stores;
    for (int n = 0; n < nodes; ++n) stores.push_back(place.open("node-" + std::to_string(n), workers + 2));
    std::vector<std::string> ids;
    for (int i = 0; i < kJobs; ++i) ids.push_back(stores[static_cast<std::size_t>(i % nodes)]->submit("impulse_response", quick_job(i)).job.id);
    WorkerPoolOptions options;
    options.workers = workers;
    options.idle_poll = std::chrono::milliseconds(2000);  // wake-ups come from NOTIFY, not polling
    state.ResumeTiming();
    const auto started = std::chrono::steady_clock::now();
    {
      std::vector<std::unique_ptr<WorkerPool>> pools;
      for (auto& store : stores) pools.push_back(std::make_unique<WorkerPool>(*store, options));
      while (stores[0]->count_by_status().at("succeeded") < static_cast<std::size_t>(kJobs)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      for (auto& pool : pools) pool->stop();
    }
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    state.PauseTiming();
    stores.clear();
    state.ResumeTiming();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kJobs);
}

BENCHMARK_CAPTURE(BM_ClaimComplete, postgresql, true)->Threads(8)->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClaimComplete, sqlite, false)->Threads(8)->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
// The same total workers on one node and on two.
BENCHMARK_CAPTURE(BM_Batch, postgresql, true)
    ->Args({1, 2})
    ->Args({2, 1})
    ->Args({1, 4})
    ->Args({2, 2})
    ->ArgNames({"nodes", "workers"})
    ->Iterations(3)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Batch, sqlite, false)->Args({1, 2})->ArgNames({"nodes", "workers"})->Iterations(3)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
