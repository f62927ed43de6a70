// The supervisor and its worker processes (a job that crashes takes only its worker down): the real aeroresp-server binary started
// with --worker, a real SQLite store and cache, jobs that crash, spin or allocate through the
// hidden test faults (server/worker/worker_main.hpp), and real jobs.

#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"
#include "server/store/job_store.hpp"
#include "server/store/sqlite/sqlite_job_store.hpp"
#include "server/store/sqlite/sqlite_result_cache.hpp"
#include "server/worker/worker_pool.hpp"
#include "server/worker/worker_process.hpp"
#include "server/worker/worker_protocol.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define AERORESP_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AERORESP_TEST_ASAN 1
#endif
#endif

namespace aeroresp::server {
namespace {

namespace fs = std::filesystem;
namespace wp = worker_protocol;
using json = nlohmann::json;
using namespace std::chrono_literals;

const json kGrowthJob = json::parse(
    R"({"kind":"growth_functions","vehicle":"saturn-c5-like","flight_time_s":70,)"
    R"("input":"step","t_end_s":0.1,"dt_s":0.001})");

// A valid job that the test faults turn into a crash / a loop / an allocation: t_end_s marks it.
json marked_job(double mark) {
  json job = kGrowthJob;
  job["t_end_s"] = mark;
  return job;
}

constexpr double kSegvMark = 0.101, kSpinMark = 0.102, kAllocateMark = 0.103, kExitMark = 0.104;

std::string test_faults() {
  return json::array({{{"match", {{"t_end_s", kSegvMark}}}, {"action", "segv"}},
                      {{"match", {{"t_end_s", kSpinMark}}}, {"action", "spin"}},
                      {{"match", {{"t_end_s", kAllocateMark}}}, {"action", "allocate"}},
                      {{"match", {{"t_end_s", kExitMark}}}, {"action", "exit"}}})
      .dump();
}

TEST(WorkerProtocolTest, FramesRoundTripOverASocketPair) {
  int fds[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, fds), 0);
  const std::string big(1 << 20, 'x');  // larger than a socket buffer: written while read
  std::thread writer([&] {
    wp::write_frame(fds[0], {wp::Type::kCacheStore, {"impulse_response", "", big}});
    wp::write_frame(fds[0], {wp::Type::kGo, {}});
  });
  const wp::Frame first = wp::read_frame(fds[1]);
  EXPECT_EQ(first.type, wp::Type::kCacheStore);
  ASSERT_EQ(first.fields.size(), 3u);
  EXPECT_EQ(first.fields[0], "impulse_response");
  EXPECT_EQ(first.fields[1], "");
  EXPECT_EQ(first.fields[2], big);
  const std::optional<wp::Frame> second = wp::read_frame(fds[1], 5000ms);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->type, wp::Type::kGo);
  EXPECT_TRUE(second->fields.empty());
  writer.join();
  EXPECT_FALSE(wp::read_frame(fds[1], 20ms));  // nothing sent: a timeout, not an error
  ::close(fds[0]);
  EXPECT_THROW(wp::read_frame(fds[1], 1000ms), wp::ProtocolError);  // end of stream
  EXPECT_THROW(wp::write_frame(fds[1], {wp::Type::kGo, {}}), wp::ProtocolError);  // no SIGPIPE
  ::close(fds[1]);
}

TEST(WorkerProtocolTest, ATruncatedFrameIsAnError) {
  int fds[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, fds), 0);
  const char partial[] = {'D', 1, 0, 0, 0, 100, 0, 0, 0, 0, 0, 0, 0, 'a', 'b'};  // 100 announced, 2 sent
  ASSERT_EQ(::send(fds[0], partial, sizeof partial, 0), static_cast<ssize_t>(sizeof partial));
  ::close(fds[0]);
  EXPECT_THROW(wp::read_frame(fds[1]), wp::ProtocolError);
  ::close(fds[1]);
}

class WorkerPoolProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device device;
    dir_ = fs::temp_directory_path() / ("aeroresp-workers-" + std::to_string(::getpid()) + "-" + std::to_string(device()));
    fs::create_directories(dir_);
    store_ = std::make_unique<SqliteJobStore>((dir_ / "jobs.db").string());
  }
  void TearDown() override {
    pool_.reset();
    cache_.reset();
    store_.reset();
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  WorkerPoolOptions process_options(int workers = 1) {
    WorkerPoolOptions options;
    options.workers = workers;
    options.idle_poll = 50ms;
    WorkerLaunch launch;
    launch.executable = AERORESP_SERVER_PATH;
    launch.test_faults = test_faults();
    options.processes = launch;
    return options;
  }
  void start(WorkerPoolOptions options) { pool_ = std::make_unique<WorkerPool>(*store_, options); }
  // One worker process whose cache lookups go to a 64 MiB SQLite cache beside the store.
  void start_with_cache() {
    cache_ = std::make_unique<SqliteResultCache>((dir_ / "jobs.db").string(), std::int64_t{64} << 20);
    WorkerPoolOptions options = process_options();
    options.cache = cache_.get();
    start(options);
  }
  // A short impulse response of the catalog band, whose kernels the cache keeps.
  static json cached_impulse_job() {
    return json::parse(
        R"({"kind":"impulse_response","vehicle":"saturn-c5-like","flight_time_s":70,"input":"impulse",)"
        R"("duration_s":1,"aero":["PP"],"include_events":false})");
  }

  std::string submit(const json& job) {
    const std::string id = store_->submit(job.at("kind"), job).job.id;
    pool_->notify();
    return id;
  }
  JobRecord wait_end(const std::string& id, std::chrono::seconds within = 60s) {
    const auto job = pool_->wait_for_end(id, std::chrono::steady_clock::now() + within);
    EXPECT_TRUE(job);
    return *store_->get(id);
  }
  JobRecord wait_running(const std::string& id) {
    const auto until = std::chrono::steady_clock::now() + 30s;
    while (std::chrono::steady_clock::now() < until) {
      const auto job = store_->get(id, false);
      if (job->status != "queued") return *job;
      std::this_thread::sleep_for(5ms);
    }
    return *store_->get(id, false);
  }

  fs::path dir_;
  std::unique_ptr<JobStore> store_;
  std::unique_ptr<SqliteResultCache> cache_;
  std::unique_ptr<WorkerPool> pool_;
};

TEST_F(WorkerPoolProcessTest, AJobRunsInAWorkerProcessWithTheSameResultAsInProcess) {
  start(process_options());
  const std::string id = submit(kGrowthJob);
  const JobRecord job = wait_end(id);
  ASSERT_EQ(job.status, "succeeded") << (job.error ? job.error->dump() : "");
  EXPECT_EQ(*job.result, api::run_job(kGrowthJob));
  EXPECT_EQ(job.progress, 1.0);
  EXPECT_EQ(job.attempts, 1);
  EXPECT_EQ(pool_->workers_started(), 1u);
  EXPECT_EQ(pool_->workers_lost(), 0u);
  // The next job goes to the same (persistent) worker.
  EXPECT_EQ(wait_end(submit(marked_job(0.05))).status, "succeeded");
  EXPECT_EQ(pool_->workers_started(), 1u);
}

TEST_F(WorkerPoolProcessTest, CacheLookupsAndStoresAreProxiedToTheSupervisorsCache) {
  start_with_cache();
  const json impulse = cached_impulse_job();
  const JobRecord first = wait_end(submit(impulse));
  ASSERT_EQ(first.status, "succeeded");
  EXPECT_EQ(first.result->at("cache"), (json{{"hits", 0}, {"misses", 1}}));
  EXPECT_GT(cache_->stats().entries, 0);
  const JobRecord second = wait_end(submit(impulse));
  ASSERT_EQ(second.status, "succeeded");
  EXPECT_EQ(second.result->at("cache"), (json{{"hits", 1}, {"misses", 0}}));
  EXPECT_EQ(first.result->at("responses"), second.result->at("responses"));
}

// The worker keeps the entries it was sent; the supervisor's cache still decides: a hit on held
// bytes is answered without them (the same result), and after a clear the next lookup is a miss
// although the worker still holds the bytes.
TEST_F(WorkerPoolProcessTest, AWorkerHoldsTheEntriesItWasSentButTheSupervisorsCacheDecides) {
  start_with_cache();
  const json impulse = cached_impulse_job();
  const json hit = {{"hits", 1}, {"misses", 0}}, miss = {{"hits", 0}, {"misses", 1}};
  const JobRecord computed = wait_end(submit(impulse));
  ASSERT_EQ(computed.status, "succeeded");
  EXPECT_EQ(computed.result->at("cache"), miss);
  const JobRecord sent = wait_end(submit(impulse));  // the bytes sent, and held from now on
  const JobRecord held = wait_end(submit(impulse));  // answered "the same": no bytes sent
  for (const JobRecord* job : {&sent, &held}) {
    ASSERT_EQ(job->status, "succeeded");
    EXPECT_EQ(job->result->at("cache"), hit);
    EXPECT_EQ(job->result->at("responses"), computed.result->at("responses"));
  }
  EXPECT_EQ(pool_->workers_started(), 1u);  // one worker ran them all

  EXPECT_GT(cache_->clear(), 0);
  const JobRecord after_clear = wait_end(submit(impulse));
  ASSERT_EQ(after_clear.status, "succeeded");
  EXPECT_EQ(after_clear.result->at("cache"), miss);
  EXPECT_EQ(after_clear.result->at("responses"), computed.result->at("responses"));
  EXPECT_EQ(wait_end(submit(impulse)).result->at("cache"), hit);
}

TEST_F(WorkerPoolProcessTest, AJobThatKillsItsWorkerIsRetriedThenFailedAsPoison) {
  start(process_options());
  const std::string poison = submit(marked_job(kSegvMark));
  const JobRecord job = wait_end(poison);
  ASSERT_EQ(job.status, "failed");
  EXPECT_EQ(job.attempts, 2);  // --max-attempts 2: re-queued once, then poison
  ASSERT_TRUE(job.error);
  EXPECT_EQ(job.error->at("type"), api::problem_type("worker-crashed"));
  EXPECT_EQ(job.error->at("signal"), "SIGSEGV");
  EXPECT_EQ(job.error->at("attempts"), 2);
  EXPECT_NE(job.error->at("detail").get<std::string>().find("signal 11 (SIGSEGV)"), std::string::npos);
  EXPECT_EQ(pool_->workers_lost(), 2u);
  // A new worker took over; the pool keeps serving.
  EXPECT_EQ(wait_end(submit(kGrowthJob)).status, "succeeded");
  EXPECT_EQ(pool_->workers_started(), 3u);
  // Never re-queued again: still failed after a reopen of the store.
  pool_.reset();
  store_ = std::make_unique<SqliteJobStore>((dir_ / "jobs.db").string());
  EXPECT_EQ(store_->get(poison)->status, "failed");
}

TEST_F(WorkerPoolProcessTest, MaxAttemptsOneFailsAtTheFirstCrashAndAnExitWithoutAnswerIsACrash) {
  WorkerPoolOptions options = process_options();
  options.max_attempts = 1;
  start(options);
  const JobRecord job = wait_end(submit(marked_job(kExitMark)));
  ASSERT_EQ(job.status, "failed");
  EXPECT_EQ(job.attempts, 1);
  EXPECT_EQ(job.error->at("type"), api::problem_type("worker-crashed"));
  EXPECT_TRUE(job.error->at("signal").is_null());
  EXPECT_NE(job.error->at("detail").get<std::string>().find("exit status 3"), std::string::npos);
}

TEST_F(WorkerPoolProcessTest, DeleteEndsAJobThatNeverReportsProgressWithinASecond) {
  start(process_options());
  const std::string id = submit(marked_job(kSpinMark));
  ASSERT_EQ(wait_running(id).status, "running");
  std::this_thread::sleep_for(200ms);  // well inside its loop
  const auto asked = std::chrono::steady_clock::now();
  ASSERT_TRUE(store_->cancel(id));
  const JobRecord job = wait_end(id, 5s);
  const auto took = std::chrono::steady_clock::now() - asked;
  EXPECT_EQ(job.status, "cancelled");
  EXPECT_LT(took, 1s);
  EXPECT_EQ(pool_->workers_lost(), 1u);
  EXPECT_EQ(wait_end(submit(kGrowthJob)).status, "succeeded");
}

// Jobs queued together (an ensemble's shards) wake as many idle workers: with an idle poll of an
// hour, two jobs that never end are both running, which one woken worker could never make so
// (it would hold the first for good and the second would wait out the poll).
TEST_F(WorkerPoolProcessTest, JobsQueuedTogetherWakeAsManyIdleWorkers) {
  WorkerPoolOptions options = process_options(2);
  options.idle_poll = std::chrono::hours(1);
  start(options);
  std::this_thread::sleep_for(200ms);  // both workers past their first look at the empty queue
  const std::string first = store_->submit("growth_functions", marked_job(kSpinMark)).job.id;
  const std::string second = store_->submit("growth_functions", marked_job(kSpinMark)).job.id;
  pool_->notify(2);
  EXPECT_EQ(wait_running(first).status, "running");
  EXPECT_EQ(wait_running(second).status, "running");
  ASSERT_TRUE(store_->cancel(first));
  ASSERT_TRUE(store_->cancel(second));
  EXPECT_EQ(wait_end(first, 10s).status, "cancelled");
  EXPECT_EQ(wait_end(second, 10s).status, "cancelled");
}

TEST_F(WorkerPoolProcessTest, DeleteStopsACooperativeJobAtItsNextProgressReportWithoutAKill) {
  start(process_options());
  const json long_wind = json::parse(
      R"({"kind":"wind_response","vehicle":"saturn-c5-like","flight_times_s":[50,60,70,80,90],)"
      R"("wind":"profile-1-like","include_responses":false})");
  const std::string id = submit(long_wind);
  ASSERT_EQ(wait_running(id).status, "running");
  const auto asked = std::chrono::steady_clock::now();
  store_->cancel(id);
  const JobRecord job = wait_end(id, 30s);
  EXPECT_EQ(job.status, "cancelled");
  // Progress reports come every few milliseconds of the job's work: 5 s is a margin of ten on a
  // loaded, sanitized build.
  EXPECT_LT(std::chrono::steady_clock::now() - asked, 5s);
  if (pool_->workers_lost() == 0u) {
    EXPECT_EQ(pool_->workers_started(), 1u);
  }
}

TEST_F(WorkerPoolProcessTest, TheWallClockDeadlineFailsAJobNamingTheLimit) {
  WorkerPoolOptions options = process_options();
  // The spinning job exceeds any limit by construction; the limit leaves the small job after it
  // (a fresh worker process's start included) a margin of ten on a slow, sanitized build.
  options.job_wall_s = 5.0;
  start(options);
  const auto began = std::chrono::steady_clock::now();
  const JobRecord job = wait_end(submit(marked_job(kSpinMark)));
  EXPECT_LT(std::chrono::steady_clock::now() - began, 30s);
  ASSERT_EQ(job.status, "failed");
  EXPECT_EQ(job.error->at("type"), api::problem_type("job-limit-exceeded"));
  EXPECT_EQ(job.error->at("limit"), "wall");
  EXPECT_EQ(job.error->at("flag"), "--job-wall-s");
  EXPECT_EQ(job.attempts, 1);  // a limit is not a crash: not retried
  EXPECT_EQ(wait_end(submit(kGrowthJob)).status, "succeeded");
}

TEST_F(WorkerPoolProcessTest, TheCpuLimitFailsAJobNamingTheLimit) {
  WorkerPoolOptions options = process_options();
  options.processes->job_cpu_s = 0.2;  // whole seconds of process CPU time: a budget of 0.2..1.2 s
  start(options);
  // The first job's CPU time does not count against the second's (RLIMIT_CPU is per process).
  EXPECT_EQ(wait_end(submit(kGrowthJob)).status, "succeeded");
  const JobRecord job = wait_end(submit(marked_job(kSpinMark)));
  ASSERT_EQ(job.status, "failed");
  EXPECT_EQ(job.error->at("type"), api::problem_type("job-limit-exceeded"));
  EXPECT_EQ(job.error->at("limit"), "cpu");
  EXPECT_NE(job.error->at("detail").get<std::string>().find("RLIMIT_CPU"), std::string::npos);
  EXPECT_EQ(job.attempts, 1);
  EXPECT_EQ(wait_end(submit(kGrowthJob)).status, "succeeded");
}

TEST_F(WorkerPoolProcessTest, TheMemoryLimitFailsAJobNamingTheLimit) {
#ifdef AERORESP_TEST_ASAN
  GTEST_SKIP() << "RLIMIT_AS is not applied under AddressSanitizer (its shadow needs terabytes)";
#endif
  WorkerPoolOptions options = process_options();
  options.processes->job_memory_mb = 64.0;
  start(options);
  EXPECT_EQ(wait_end(submit(kGrowthJob)).status, "succeeded");  // a small job fits
  const JobRecord job = wait_end(submit(marked_job(kAllocateMark)));
  ASSERT_EQ(job.status, "failed");
  EXPECT_EQ(job.error->at("type"), api::problem_type("job-limit-exceeded"));
  EXPECT_EQ(job.error->at("limit"), "memory");
  EXPECT_NE(job.error->at("detail").get<std::string>().find("RLIMIT_AS"), std::string::npos);
  EXPECT_EQ(job.attempts, 1);
  EXPECT_EQ(wait_end(submit(kGrowthJob)).status, "succeeded");  // in a fresh worker
  EXPECT_EQ(pool_->workers_started(), 2u);
}

TEST_F(WorkerPoolProcessTest, ShutdownGivesBackAJobThatDoesNotYieldByKillingItsWorker) {
  start(process_options());
  const std::string id = submit(marked_job(kSpinMark));
  ASSERT_EQ(wait_running(id).status, "running");
  const auto began = std::chrono::steady_clock::now();
  EXPECT_EQ(pool_->shutdown(0ms), 1);
  EXPECT_LT(std::chrono::steady_clock::now() - began, 2s);
  const auto job = store_->get(id, false);
  EXPECT_EQ(job->status, "queued");
  EXPECT_EQ(job->attempts, 1);  // counted (attempts fence writes, so they never go down)
}

TEST_F(WorkerPoolProcessTest, AWorkerKilledWhileIdleIsReplacedWithoutLosingAJob) {
  std::string log;
  WorkerPoolOptions options = process_options();
  options.on_worker_log = [&log](const std::string& line) { log += line + "\n"; };
  start(options);
  const JobRecord first = wait_end(submit(kGrowthJob));
  ASSERT_EQ(first.status, "succeeded");
  // Find the worker: the only child of this process running --worker.
  pid_t child = 0;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string pid, comm, state;
    pid_t parent = 0;
    if (stat >> pid >> comm >> state >> parent && parent == ::getpid()) {
      std::ifstream cmdline(entry.path() / "cmdline");
      std::string args((std::istreambuf_iterator<char>(cmdline)), {});
      if (args.find("--worker") != std::string::npos) child = static_cast<pid_t>(std::stol(pid));
    }
  }
  ASSERT_GT(child, 0);
  ASSERT_EQ(::kill(child, SIGKILL), 0);
  std::this_thread::sleep_for(100ms);
  const JobRecord second = wait_end(submit(kGrowthJob));
  EXPECT_EQ(second.status, "succeeded");
  EXPECT_EQ(second.attempts, 1);
  EXPECT_EQ(pool_->workers_started(), 2u);
  pool_.reset();
  EXPECT_NE(log.find("ended while idle"), std::string::npos) << log;
}

TEST_F(WorkerPoolProcessTest, AMissingWorkerBinaryLeavesJobsQueuedAndSaysWhy) {
  std::string log;
  WorkerPoolOptions options = process_options();
  options.processes->executable = (dir_ / "no-such-binary").string();
  options.on_worker_log = [&log](const std::string& line) { log += line + "\n"; };
  start(options);
  const std::string id = submit(kGrowthJob);
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(store_->get(id, false)->status, "queued");
  EXPECT_EQ(store_->get(id, false)->attempts, 0);
  pool_.reset();
  EXPECT_NE(log.find("no-such-binary"), std::string::npos) << log;
}

}  // namespace
}  // namespace aeroresp::server
