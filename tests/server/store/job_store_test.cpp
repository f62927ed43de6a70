#include "server/store/sqlite/sqlite_job_store.hpp"
#include "tests/server/store/store_test_support.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <regex>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace aeroresp::server {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A fresh directory per test (or, for the "postgresql." ctest entries, a fresh PostgreSQL
// schema: tests/server/store/store_test_support.hpp), removed afterwards, so tests share no database.
// The tests that use open_store() run against both backends; SQLITE_ONLY() ones test the file.
class JobStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    location_ = std::make_unique<TestStore>();
    if (!location_->skip_reason().empty()) GTEST_SKIP() << location_->skip_reason();
    dir_ = location_->dir();
  }
  void TearDown() override { location_.reset(); }
  std::string db_path() const { return (dir_ / "jobs.sqlite").string(); }
  std::unique_ptr<JobStore> open_store(StoreOptions options = {}) const {
    if (location_->postgresql()) return location_->open(std::move(options));
    if (options.node.empty()) options.node = "test-node";
    return std::make_unique<SqliteJobStore>(db_path(), options);
  }
  bool postgresql() const { return location_->postgresql(); }

  std::unique_ptr<TestStore> location_;
  fs::path dir_;
};

// Tests of the SQLite file itself (WAL, permissions, its migrations) skip on PostgreSQL.
#define SQLITE_ONLY() \
  if (postgresql()) GTEST_SKIP() << "tests the SQLite file"

using JobStoreDatabaseTest = JobStoreTest;

json sample_request(double flight_time = 60.0) {
  return {{"kind", "impulse_response"},
          {"vehicle", "saturn-c5-like"},
          {"flight_time_s", flight_time},
          {"aero", {"II", "PP"}}};
}

bool is_rfc3339_ms(const std::string& text) {
  static const std::regex pattern(R"(\d{4}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}\.\d{3}Z)");
  return std::regex_match(text, pattern);
}

TEST_F(JobStoreTest, SubmitGetListRoundTrip) {
  auto owned = open_store();
  JobStore& store = *owned;
  EXPECT_EQ(store.schema_version(), 6);
  const auto outcome = store.submit("impulse_response", sample_request(), 0);
  EXPECT_TRUE(outcome.created);
  EXPECT_FALSE(outcome.conflict);
  const JobRecord& job = outcome.job;
  EXPECT_EQ(job.id.size(), 32u);
  EXPECT_EQ(job.status, "queued");
  EXPECT_EQ(job.progress, 0.0);
  EXPECT_TRUE(is_rfc3339_ms(job.submitted_at)) << job.submitted_at;
  EXPECT_TRUE(job.started_at.empty());
  EXPECT_EQ(job.attempts, 0);

  const auto fetched = store.get(job.id);
  ASSERT_TRUE(fetched);
  EXPECT_EQ(fetched->request, sample_request());
  EXPECT_EQ(fetched->submitted_at, job.submitted_at);
  EXPECT_FALSE(fetched->result);
  EXPECT_FALSE(store.get("no-such-job"));

  const json object = fetched->to_json();
  EXPECT_EQ(object.size(), 8u);
  EXPECT_EQ(object["id"], job.id);
  EXPECT_EQ(object["kind"], "impulse_response");
  EXPECT_EQ(object["status"], "queued");
  EXPECT_EQ(object["progress"], 0.0);
  EXPECT_EQ(object["submitted_at"], job.submitted_at);
  EXPECT_TRUE(object["started_at"].is_null());
  EXPECT_TRUE(object["finished_at"].is_null());
  EXPECT_TRUE(object["error"].is_null());

  const auto second = store.submit("extremes", {{"kind", "extremes"}}).job;
  const auto all = store.list({}, {}, 10);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].id, second.id);  // newest first
  EXPECT_EQ(all[1].id, job.id);
  EXPECT_EQ(store.list({}, std::string("extremes"), 10).size(), 1u);
  EXPECT_EQ(store.list(std::string("queued"), {}, 1).size(), 1u);
  EXPECT_TRUE(store.list(std::string("running"), {}, 10).empty());
  EXPECT_THROW(store.list({}, {}, 0), std::invalid_argument);
  EXPECT_THROW(store.list({}, {}, 1001), std::invalid_argument);
  EXPECT_THROW(store.list(std::string("done"), {}, 10), std::invalid_argument);

  EXPECT_EQ(store.queue_depth(), 2u);
  const auto counts = store.count_by_status();
  EXPECT_EQ(counts.size(), 5u);
  EXPECT_EQ(counts.at("queued"), 2u);
  EXPECT_EQ(counts.at("succeeded"), 0u);
}

TEST_F(JobStoreTest, ClaimsByPriorityThenSubmissionOrder) {
  auto owned = open_store();
  JobStore& store = *owned;
  const auto low1 = store.submit("extremes", sample_request(1), 0).job.id;
  const auto high1 = store.submit("extremes", sample_request(2), 5).job.id;
  const auto low2 = store.submit("extremes", sample_request(3), 0).job.id;
  const auto high2 = store.submit("extremes", sample_request(4), 5).job.id;
  const auto negative = store.submit("extremes", sample_request(5), -1).job.id;

  std::vector<std::string> order;
  while (auto job = store.claim_next()) {
    EXPECT_EQ(job->status, "running");
    EXPECT_EQ(job->attempts, 1);
    EXPECT_TRUE(is_rfc3339_ms(job->started_at));
    order.push_back(job->id);
  }
  EXPECT_EQ(order, (std::vector<std::string>{high1, high2, low1, low2, negative}));
  EXPECT_EQ(store.queue_depth(), 0u);
  EXPECT_EQ(store.count_by_status().at("running"), 5u);
}

// Group commit: a submit is committed at once but flushed by make_durable (the POST route calls
// it before its reply); a job's end and a cancel are flushed before their call returns; one flush
// covers every write committed before it, and claims and progress take none of their own.
TEST_F(JobStoreDatabaseTest, EveryAcknowledgedStateIsFlushedOneFlushForAGroup) {
  SQLITE_ONLY();
  SqliteJobStore store(db_path());
  const auto first = store.submit("impulse_response", sample_request());
  EXPECT_FALSE(store.is_durable(first.commit_position));
  const std::uint64_t flushes = store.log_flushes();
  store.make_durable(first.commit_position);
  EXPECT_TRUE(store.is_durable(first.commit_position));
  EXPECT_EQ(store.log_flushes(), flushes + 1);
  store.make_durable(first.commit_position);  // already on disk: no flush
  EXPECT_EQ(store.log_flushes(), flushes + 1);

  // A ?wait= round trip: submitted, claimed, progress, ended; the end's flush covers the submit.
  const auto second = store.submit("impulse_response", sample_request(70.0));
  const auto claimed = store.claim_next();
  ASSERT_TRUE(claimed);
  EXPECT_TRUE(store.set_progress(claimed->id, 0.5, claimed->attempts));
  EXPECT_EQ(store.log_flushes(), flushes + 1);
  EXPECT_FALSE(store.is_durable(second.commit_position));
  EXPECT_TRUE(store.complete(claimed->id, {{"bands", {1, 2}}}, claimed->attempts));
  EXPECT_EQ(store.log_flushes(), flushes + 2);
  EXPECT_TRUE(store.is_durable(second.commit_position));
  store.make_durable(second.commit_position);
  EXPECT_EQ(store.log_flushes(), flushes + 2);

  // A cancel is on disk when it returns; so is a replay of an idempotency key's submit.
  const auto third = store.submit("impulse_response", sample_request(80.0), 0, std::string("key-1"));
  ASSERT_TRUE(store.cancel(third.job.id));
  EXPECT_EQ(store.log_flushes(), flushes + 3);
  EXPECT_TRUE(store.is_durable(third.commit_position));
  const auto replay = store.submit("impulse_response", sample_request(80.0), 0, std::string("key-1"));
  EXPECT_FALSE(replay.created);
  store.make_durable(replay.commit_position);
  EXPECT_EQ(store.log_flushes(), flushes + 3);
}

TEST_F(JobStoreTest, CompletesExactlyOnce) {
  auto owned = open_store();
  JobStore& store = *owned;
  const auto id = store.submit("impulse_response", sample_request()).job.id;
  EXPECT_FALSE(store.complete(id, {{"too", "early"}}));  // still queued
  ASSERT_TRUE(store.claim_next());
  EXPECT_TRUE(store.set_progress(id, 0.5));
  EXPECT_TRUE(store.set_progress(id, 0.25));  // accepted, but progress never goes back
  EXPECT_EQ(store.get(id)->progress, 0.5);

  const json result = {{"bands", {1, 2, 3}}};
  EXPECT_TRUE(store.complete(id, result));
  EXPECT_FALSE(store.complete(id, {{"second", "write"}}));
  EXPECT_FALSE(store.fail(id, {{"title", "late"}}));
  EXPECT_FALSE(store.set_progress(id, 0.9));

  const auto job = store.get(id);
  EXPECT_EQ(job->status, "succeeded");
  EXPECT_EQ(job->progress, 1.0);
  EXPECT_EQ(job->result, result);
  EXPECT_FALSE(job->error);
  EXPECT_TRUE(is_rfc3339_ms(job->finished_at));
  EXPECT_EQ(store.result_text(id), result.dump());
  EXPECT_FALSE(store.get(id, /*with_result=*/false)->result);
}

TEST_F(JobStoreTest, FailStoresTheProblem) {
  auto owned = open_store();
  JobStore& store = *owned;
  const auto id = store.submit("wind_response", sample_request()).job.id;
  ASSERT_TRUE(store.claim_next());
  const json problem = {{"type", "about:blank"}, {"title", "Diverged"}, {"status", 422},
                        {"pointer", "/flight_time_s"}};
  EXPECT_TRUE(store.fail(id, problem));
  EXPECT_FALSE(store.fail(id, problem));
  EXPECT_FALSE(store.complete(id, {{"late", true}}));
  const auto job = store.get(id);
  EXPECT_EQ(job->status, "failed");
  EXPECT_EQ(job->to_json()["error"], problem);
  EXPECT_FALSE(job->result);
  EXPECT_FALSE(job->finished_at.empty());
}

TEST_F(JobStoreTest, CancelQueuedJobAtOnce) {
  auto owned = open_store();
  JobStore& store = *owned;
  const auto id = store.submit("extremes", sample_request()).job.id;
  const auto cancelled = store.cancel(id);
  ASSERT_TRUE(cancelled);
  EXPECT_EQ(cancelled->status, "cancelled");
  EXPECT_FALSE(cancelled->finished_at.empty());
  EXPECT_FALSE(store.claim_next());  // no longer in the queue
  EXPECT_EQ(store.queue_depth(), 0u);
  EXPECT_FALSE(store.cancel("no-such-job"));
  EXPECT_EQ(store.cancel(id)->status, "cancelled");  // idempotent
}

TEST_F(JobStoreTest, CancelRunningJobAtNextProgressStep) {
  auto owned = open_store();
  JobStore& store = *owned;
  const auto id = store.submit("extremes", sample_request()).job.id;
  ASSERT_TRUE(store.claim_next());
  ASSERT_TRUE(store.set_progress(id, 0.3));

  const auto requested = store.cancel(id);
  EXPECT_EQ(requested->status, "running");  // the worker has not seen it yet
  EXPECT_TRUE(requested->cancel_requested);

  EXPECT_FALSE(store.set_progress(id, 0.6));  // the worker stops here
  EXPECT_FALSE(store.complete(id, {{"discarded", true}}));
  const auto job = store.get(id);
  EXPECT_EQ(job->status, "cancelled");
  EXPECT_FALSE(job->result);
  EXPECT_FALSE(store.result_text(id));
  EXPECT_FALSE(job->finished_at.empty());

  // A worker that skips progress steps and completes directly also ends cancelled.
  const auto other = store.submit("extremes", sample_request(2)).job.id;
  ASSERT_TRUE(store.claim_next());
  store.cancel(other);
  EXPECT_FALSE(store.complete(other, {{"discarded", true}}));
  EXPECT_EQ(store.get(other)->status, "cancelled");
  EXPECT_FALSE(store.get(other)->result);

  // Finished jobs are left as they are.
  const auto done = store.submit("extremes", sample_request(3)).job.id;
  ASSERT_TRUE(store.claim_next());
  ASSERT_TRUE(store.complete(done, {{"ok", true}}));
  EXPECT_EQ(store.cancel(done)->status, "succeeded");
  EXPECT_EQ(store.get(done)->result, (json{{"ok", true}}));
}

TEST_F(JobStoreTest, IdempotencyKey) {
  auto owned = open_store();
  JobStore& store = *owned;
  const auto first = store.submit("impulse_response", sample_request(), 0, "key-1");
  EXPECT_TRUE(first.created);
  EXPECT_EQ(first.job.idempotency_key, "key-1");

  // The same body with its keys in another order is the same request.
  json reordered = json::object();
  reordered["aero"] = {"II", "PP"};
  reordered["flight_time_s"] = 60.0;
  reordered["vehicle"] = "saturn-c5-like";
  reordered["kind"] = "impulse_response";
  const auto again = store.submit("impulse_response", reordered, 0, "key-1");
  EXPECT_FALSE(again.created);
  EXPECT_FALSE(again.conflict);
  EXPECT_EQ(again.job.id, first.job.id);

  const auto other = store.submit("impulse_response", sample_request(70.0), 0, "key-1");
  EXPECT_TRUE(other.conflict);
  EXPECT_FALSE(other.created);
  EXPECT_EQ(other.job.id, first.job.id);

  const auto fresh = store.submit("impulse_response", sample_request(), 0, "key-2");
  EXPECT_TRUE(fresh.created);
  EXPECT_NE(fresh.job.id, first.job.id);
  EXPECT_EQ(store.list({}, {}, 100).size(), 2u);
}

TEST_F(JobStoreTest, RestartRequeuesRunningJobsAndEachFinishesOnce) {
  std::vector<std::string> ids;
  std::set<std::string> claimed_before_crash;
  {
    auto owned = open_store();
  JobStore& store = *owned;
    for (int i = 0; i < 3; ++i) ids.push_back(store.submit("extremes", sample_request(i)).job.id);
    for (int i = 0; i < 2; ++i) {
      const auto job = store.claim_next();
      ASSERT_TRUE(job);
      ASSERT_TRUE(store.set_progress(job->id, 0.5));
      claimed_before_crash.insert(job->id);
    }
    // The store goes away with two jobs running: the process "died".
  }
  auto owned = open_store();
  JobStore& store = *owned;
  EXPECT_EQ(store.requeued_at_open(), 2u);
  EXPECT_EQ(store.queue_depth(), 3u);
  for (const auto& id : claimed_before_crash) {
    const auto job = store.get(id);
    EXPECT_EQ(job->status, "queued");
    EXPECT_EQ(job->attempts, 1);
    EXPECT_EQ(job->progress, 0.0);
    EXPECT_TRUE(job->started_at.empty());
  }

  std::vector<std::string> finished;
  while (auto job = store.claim_next()) {
    EXPECT_TRUE(store.complete(job->id, {{"id", job->id}}));
    EXPECT_FALSE(store.complete(job->id, {{"id", "twice"}}));
    finished.push_back(job->id);
  }
  EXPECT_EQ(finished, ids);  // re-queued jobs keep their place in the submission order
  for (const auto& id : ids) {
    const auto job = store.get(id);
    EXPECT_EQ(job->status, "succeeded");
    EXPECT_EQ(job->result, (json{{"id", id}}));
    EXPECT_EQ(job->attempts, claimed_before_crash.count(id) ? 2 : 1);
  }
  owned.reset();
  EXPECT_EQ(open_store()->requeued_at_open(), 0u);
}

StoreOptions with_max_attempts(int max_attempts, std::chrono::milliseconds lease = std::chrono::milliseconds(30000)) {
  StoreOptions options;
  options.node = "test-node";
  options.lease = lease;
  options.max_attempts = max_attempts;
  return options;
}

TEST_F(JobStoreTest, AJobRunningAtMaxAttemptsCrashesOfTheServerFailsAsPoisonAtOpen) {
  // A job that takes the whole process down must not make a crash loop.
  std::string poison, once;
  {
    auto store = open_store(with_max_attempts(2));
    poison = store->submit("extremes", sample_request(1)).job.id;
    once = store->submit("extremes", sample_request(2)).job.id;
    ASSERT_EQ(store->claim_next()->id, poison);
  }
  {
    auto store = open_store(with_max_attempts(2));  // first crash: attempts 1 < 2, back to the queue
    EXPECT_EQ(store->requeued_at_open(), 1u);
    EXPECT_EQ(store->failed_at_open(), 0u);
    EXPECT_EQ(store->get(poison)->status, "queued");
    ASSERT_EQ(store->claim_next()->id, poison);  // attempt 2
    ASSERT_EQ(store->claim_next()->id, once);    // attempt 1
  }
  auto store = open_store(with_max_attempts(2));  // second crash with both running
  EXPECT_EQ(store->failed_at_open(), 1u);
  EXPECT_EQ(store->requeued_at_open(), 1u);
  const auto failed = store->get(poison);
  EXPECT_EQ(failed->status, "failed");
  EXPECT_FALSE(failed->finished_at.empty());
  ASSERT_TRUE(failed->error);
  EXPECT_EQ(failed->error->at("type"), "https://aeroresp.dev/problems/worker-crashed");
  EXPECT_EQ(failed->error->at("attempts"), 2);
  EXPECT_EQ(store->get(once)->status, "queued");
  EXPECT_FALSE(store->complete(poison, {{"late", true}}));  // never runs again
  store.reset();
  EXPECT_EQ(open_store(with_max_attempts(2))->get(poison)->status, "failed");
}

TEST_F(JobStoreTest, WithoutAnAttemptLimitARunningJobIsAlwaysRequeuedAtOpen) {
  std::string id;
  {
    auto store = open_store(with_max_attempts(0));
    id = store->submit("extremes", sample_request()).job.id;
    store->claim_next();
  }
  for (int crash = 2; crash <= 4; ++crash) {
    auto store = open_store(with_max_attempts(0));
    EXPECT_EQ(store->requeued_at_open(), 1u);
    EXPECT_EQ(store->claim_next()->attempts, crash);
  }
}

TEST_F(JobStoreTest, AnExpiredLeaseAtMaxAttemptsFailsAsPoison) {
  auto store = open_store(with_max_attempts(1, std::chrono::milliseconds(150)));
  const std::string id = store->submit("extremes", sample_request()).job.id;
  ASSERT_TRUE(store->claim_next());
  std::this_thread::sleep_for(std::chrono::milliseconds(250));
  EXPECT_EQ(store->requeue_expired(), 0u);
  const auto job = store->get(id);
  EXPECT_EQ(job->status, "failed");
  EXPECT_EQ(job->error->at("type"), "https://aeroresp.dev/problems/worker-crashed");
  EXPECT_FALSE(store->claim_next());
}

TEST_F(JobStoreTest, CompleteTextStoresTheSerializedResult) {
  auto store = open_store();
  const std::string id = store->submit("extremes", sample_request()).job.id;
  const int attempt = store->claim_next()->attempts;
  EXPECT_FALSE(store->complete_text(id, R"({"v":1})", attempt + 1));  // fenced like complete
  EXPECT_TRUE(store->complete_text(id, R"({"v":1})", attempt));
  EXPECT_EQ(store->get(id)->result, (json{{"v", 1}}));
  EXPECT_EQ(store->result_text(id), R"({"v":1})");
}

// A result given as a reader (a worker's spooled result), several 256 KiB pieces long and not a
// multiple of a piece: stored byte for byte with its checksum, fenced and exactly once like
// complete_text, and a cancel requested meanwhile ends the job cancelled with nothing stored.
class StringResultSource final : public ResultReader {
 public:
  explicit StringResultSource(std::string text) : text_(std::move(text)) {}
  std::size_t size() const noexcept override { return text_.size(); }
  bool read(std::size_t offset, char* out, std::size_t n) override {
    if (offset > text_.size() || n > text_.size() - offset) return false;
    std::copy_n(text_.data() + offset, n, out);
    ++reads;
    return true;
  }
  int reads = 0;

 private:
  std::string text_;
};

TEST_F(JobStoreTest, CompleteFromStoresAResultReadInPieces) {
  auto store = open_store();
  const std::string id = store->submit("extremes", sample_request()).job.id;
  const int attempt = store->claim_next()->attempts;
  json values = json::array();
  for (int k = 0; values.size() < 250000; ++k) values.push_back(0.1 * k + 1e-7 * (k % 97));
  const std::string text = json{{"kind", "extremes"}, {"values", values}}.dump();
  ASSERT_GT(text.size(), std::size_t{3} << 20);
  StringResultSource source(text);
  EXPECT_FALSE(store->complete_from(id, source, attempt + 1));  // fenced like complete
  source.reads = 0;
  EXPECT_TRUE(store->complete_from(id, source, attempt));
  EXPECT_GT(source.reads, 2);  // in pieces, not one read of the whole
  EXPECT_FALSE(store->complete_from(id, source, attempt));  // exactly once
  EXPECT_EQ(store->get(id, false)->status, "succeeded");
  EXPECT_EQ(store->get(id, false)->progress, 1.0);
  EXPECT_EQ(store->result_text(id), text);  // checks the stored checksum
  EXPECT_EQ(store->result_size(id), text.size());
  const std::unique_ptr<ResultReader> reader = store->open_result(id);  // likewise
  ASSERT_TRUE(reader);
  std::string tail(100, '\0');
  ASSERT_TRUE(reader->read(text.size() - 100, tail.data(), 100));
  EXPECT_EQ(tail, text.substr(text.size() - 100));

  const std::string cancelled = store->submit("extremes", json{{"kind", "extremes"}, {"n", 2}}).job.id;
  const int second = store->claim_next()->attempts;
  store->cancel(cancelled);
  EXPECT_FALSE(store->complete_from(cancelled, source, second));
  EXPECT_EQ(store->get(cancelled, false)->status, "cancelled");
  EXPECT_FALSE(store->result_size(cancelled));
}

TEST_F(JobStoreTest, CancelRequestedBeforeCrashEndsCancelled) {
  std::string id;
  {
    auto owned = open_store();
  JobStore& store = *owned;
    id = store.submit("extremes", sample_request()).job.id;
    ASSERT_TRUE(store.claim_next());
    store.cancel(id);
  }
  auto owned = open_store();
  JobStore& store = *owned;
  EXPECT_EQ(store.requeued_at_open(), 0u);
  EXPECT_EQ(store.get(id)->status, "cancelled");
}

TEST_F(JobStoreTest, PersistsAcrossReopen) {
  std::string queued, done;
  {
    auto owned = open_store();
  JobStore& store = *owned;
    done = store.submit("extremes", sample_request(1), 3, "k").job.id;
    queued = store.submit("extremes", sample_request(2)).job.id;
    ASSERT_EQ(store.claim_next()->id, done);
    ASSERT_TRUE(store.complete(done, {{"value", 42}}));
  }
  auto owned = open_store();
  JobStore& store = *owned;
  EXPECT_EQ(store.schema_version(), 6);
  EXPECT_EQ(store.get(done)->result, (json{{"value", 42}}));
  EXPECT_EQ(store.get(done)->priority, 3);
  EXPECT_EQ(store.get(queued)->status, "queued");
  EXPECT_EQ(store.get(queued)->request, sample_request(2));
  EXPECT_EQ(store.submit("extremes", sample_request(1), 3, "k").job.id, done);
  EXPECT_EQ(store.claim_next()->id, queued);
}

TEST_F(JobStoreTest, ConcurrentSubmitAndClaimLoseNothing) {
  auto owned = open_store();
  JobStore& store = *owned;
  constexpr int kSubmitters = 8, kPerSubmitter = 25, kTotal = kSubmitters * kPerSubmitter;
  std::vector<std::vector<std::string>> submitted(kSubmitters);
  std::vector<std::vector<std::string>> claimed(2);
  std::atomic<int> claimed_count{0};

  std::vector<std::thread> threads;
  for (int t = 0; t < kSubmitters; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < kPerSubmitter; ++i) {
        submitted[t].push_back(store.submit("extremes", sample_request(t * 100 + i)).job.id);
      }
    });
  }
  for (int c = 0; c < 2; ++c) {
    threads.emplace_back([&, c] {
      while (claimed_count.load() < kTotal) {
        auto job = store.claim_next();
        if (!job) {
          std::this_thread::yield();
          continue;
        }
        ++claimed_count;
        claimed[c].push_back(job->id);  // not completed: every commit costs an fsync
      }
    });
  }
  for (auto& thread : threads) thread.join();

  std::set<std::string> submitted_ids, claimed_ids;
  for (const auto& ids : submitted) submitted_ids.insert(ids.begin(), ids.end());
  std::size_t claims = 0;
  for (const auto& ids : claimed) {
    claimed_ids.insert(ids.begin(), ids.end());
    claims += ids.size();
  }
  EXPECT_EQ(submitted_ids.size(), static_cast<std::size_t>(kTotal));
  EXPECT_EQ(claims, static_cast<std::size_t>(kTotal));  // no job claimed twice
  EXPECT_EQ(claimed_ids, submitted_ids);                // none lost
  EXPECT_EQ(store.count_by_status().at("running"), static_cast<std::size_t>(kTotal));
  if (!postgresql()) EXPECT_EQ(dynamic_cast<SqliteJobStore&>(store).integrity_check(), "ok");
}

TEST_F(JobStoreTest, ClaimRecordsTheNodeAndANewAttempt) {
  auto owned = open_store({"node-a", std::chrono::seconds(30)});
  JobStore& store = *owned;
  EXPECT_EQ(store.node(), "node-a");
  const std::string id = store.submit("extremes", sample_request()).job.id;
  EXPECT_EQ(store.get(id)->node, "");
  const auto job = store.claim_next();
  ASSERT_TRUE(job);
  EXPECT_EQ(job->node, "node-a");
  EXPECT_EQ(job->attempts, 1);
  EXPECT_EQ(store.get(id)->node, "node-a");
  EXPECT_EQ(store.renew_leases({{id, 1}}), 1u);
  EXPECT_EQ(store.renew_leases({{id, 2}}), 0u);  // not this attempt's claim
  EXPECT_EQ(store.requeue_expired(), 0u);        // 30 s lease: nothing expired
}

// Fencing (several nodes share the store): after the lease of attempt 1 ran out and attempt 2 claimed the job, every
// write that names attempt 1 changes nothing, and attempt 2's result is the one kept.
TEST_F(JobStoreTest, WritesOfALostAttemptAreRefused) {
  auto owned = open_store({"node-a", std::chrono::milliseconds(200)});
  JobStore& store = *owned;
  const std::string id = store.submit("extremes", sample_request()).job.id;
  ASSERT_EQ(store.claim_next()->attempts, 1);
  ASSERT_TRUE(store.set_progress(id, 0.3, 1));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // attempt 1 is "paused"
  EXPECT_EQ(store.requeue_expired(), 1u);
  EXPECT_EQ(store.get(id)->status, "queued");
  EXPECT_EQ(store.get(id)->progress, 0.0);
  EXPECT_FALSE(store.complete(id, {{"from", "attempt 1"}}, 1));  // not running: refused
  const auto second = store.claim_next();
  ASSERT_TRUE(second);
  EXPECT_EQ(second->attempts, 2);

  EXPECT_FALSE(store.set_progress(id, 0.9, 1));
  EXPECT_FALSE(store.complete(id, {{"from", "attempt 1"}}, 1));
  EXPECT_FALSE(store.fail(id, {{"title", "attempt 1"}}, 1));
  EXPECT_FALSE(store.requeue(id, 1));
  EXPECT_EQ(store.renew_leases({{id, 1}}), 0u);
  EXPECT_EQ(store.get(id)->status, "running");
  EXPECT_EQ(store.get(id)->progress, 0.0);

  EXPECT_TRUE(store.set_progress(id, 0.5, 2));
  EXPECT_TRUE(store.complete(id, {{"from", "attempt 2"}}, 2));
  EXPECT_FALSE(store.complete(id, {{"from", "attempt 2 again"}}, 2));
  const auto job = store.get(id);
  EXPECT_EQ(job->status, "succeeded");
  EXPECT_EQ(job->attempts, 2);
  EXPECT_EQ(job->result, (json{{"from", "attempt 2"}}));
}

TEST_F(JobStoreTest, RenewedLeasesOutliveTheirFirstExpiry) {
  auto owned = open_store({"node-a", std::chrono::milliseconds(300)});
  JobStore& store = *owned;
  const std::string held = store.submit("extremes", sample_request(1)).job.id;
  const std::string orphan = store.submit("extremes", sample_request(2)).job.id;
  ASSERT_EQ(store.claim_next()->id, held);
  ASSERT_EQ(store.claim_next()->id, orphan);  // a claim no worker holds (its reply was lost)
  std::size_t requeued = 0;
  for (int beat = 0; beat < 5; ++beat) {  // 750 ms: more than twice the lease
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    EXPECT_EQ(store.renew_leases({{held, 1}}), 1u);
    requeued += store.requeue_expired();
  }
  EXPECT_EQ(requeued, 1u);  // the orphan, once
  EXPECT_EQ(store.get(held)->status, "running");
  EXPECT_EQ(store.get(orphan)->status, "queued");  // its lease ran out: it runs again
  EXPECT_EQ(store.get(orphan)->attempts, 1);
  EXPECT_EQ(store.claim_next()->id, orphan);
  EXPECT_EQ(store.get(orphan)->attempts, 2);
}

TEST_F(JobStoreTest, ExpiredLeaseWithACancelRequestEndsCancelled) {
  auto owned = open_store({"node-a", std::chrono::milliseconds(150)});
  JobStore& store = *owned;
  const std::string id = store.submit("extremes", sample_request()).job.id;
  ASSERT_TRUE(store.claim_next());
  store.cancel(id);
  std::this_thread::sleep_for(std::chrono::milliseconds(250));
  EXPECT_EQ(store.requeue_expired(), 0u);
  EXPECT_EQ(store.get(id)->status, "cancelled");
  EXPECT_FALSE(store.claim_next());
}

TEST_F(JobStoreTest, HealthNamesTheBackend) {
  auto owned = open_store();
  const StoreHealth health = owned->health();
  EXPECT_EQ(health.backend, postgresql() ? "postgresql" : "sqlite");
  EXPECT_TRUE(health.reachable);
  EXPECT_FALSE(health.detail.empty());
  EXPECT_EQ(health.detail.find("password"), std::string::npos);
}

TEST_F(JobStoreTest, UsesWalAndPassesIntegrityCheck) {
  SQLITE_ONLY();
  SqliteJobStore store(db_path());
  store.submit("extremes", sample_request());
  EXPECT_EQ(store.journal_mode(), "wal");
  EXPECT_EQ(store.integrity_check(), "ok");
  EXPECT_TRUE(fs::exists(db_path() + "-wal"));
}

TEST_F(JobStoreTest, ReadOnlyDirectoryGivesClearError) {
  SQLITE_ONLY();
  const fs::path locked = dir_ / "locked";
  fs::create_directory(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                              fs::perms::group_exec | fs::perms::others_read |
                              fs::perms::others_exec);
  {
    // Root ignores directory permissions; then there is nothing to test.
    std::ofstream probe(locked / "probe");
    if (probe) GTEST_SKIP() << "the read-only directory is writable (running as root?)";
  }
  const std::string path = (locked / "jobs.sqlite").string();
  try {
    SqliteJobStore store(path);
    FAIL() << "opened a database in a read-only directory";
  } catch (const DatabaseError& error) {
    EXPECT_EQ(error.code() & 0xff, SQLITE_CANTOPEN);
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("is not writable: Permission denied"),
              std::string::npos)
        << error.what();
  }
}

TEST_F(JobStoreTest, MissingDirectoryGivesClearError) {
  SQLITE_ONLY();
  const std::string path = (dir_ / "no" / "such" / "dir" / "jobs.sqlite").string();
  try {
    SqliteJobStore store(path);
    FAIL() << "opened a database in a missing directory";
  } catch (const DatabaseError& error) {
    EXPECT_EQ(error.code() & 0xff, SQLITE_CANTOPEN);
    const std::string what = error.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("unable to open database file"), std::string::npos) << what;
    EXPECT_NE(what.find("does not exist"), std::string::npos) << what;
  }
}

TEST_F(JobStoreTest, RequeueGivesARunningJobBack) {
  auto owned = open_store();
  JobStore& store = *owned;
  const std::string id = store.submit("extremes", sample_request()).job.id;
  ASSERT_EQ(store.claim_next()->id, id);
  ASSERT_TRUE(store.set_progress(id, 0.4));
  EXPECT_TRUE(store.requeue(id));
  const auto job = store.get(id);
  EXPECT_EQ(job->status, "queued");
  EXPECT_EQ(job->progress, 0.0);
  EXPECT_EQ(job->started_at, "");
  EXPECT_EQ(job->attempts, 1);
  EXPECT_FALSE(store.requeue(id));  // not running any more
  const auto again = store.claim_next();
  ASSERT_TRUE(again);
  EXPECT_EQ(again->attempts, 2);
  EXPECT_TRUE(store.complete(id, {{"v", 1}}));
}

TEST_F(JobStoreTest, RequeueForRecordsWhyAndASparedAttemptDoesNotCountTowardsPoison) {
  StoreOptions options;
  options.max_attempts = 2;
  std::string id;
  {
    auto store = open_store(options);
    id = store->submit("extremes", sample_request()).job.id;
    ASSERT_EQ(store->claim_next()->attempts, 1);
    ASSERT_TRUE(store->requeue_for(id, 1, {"storage-full", "the disk was full", true}));
    const auto job = store->get(id, false);
    EXPECT_EQ(job->status, "queued");
    EXPECT_EQ(job->spared_attempts, 1);
    ASSERT_TRUE(job->requeued);
    EXPECT_EQ(job->requeued->at("reason"), "storage-full");
    EXPECT_EQ(job->requeued->at("attempt"), 1);
    EXPECT_EQ(job->to_json().at("requeued").at("detail"), "the disk was full");
    EXPECT_FALSE(store->requeue_for(id, 1, {"worker-crashed", "x", false}));  // not running
    const auto again = store->claim_next();
    ASSERT_EQ(again->attempts, 2);
    EXPECT_EQ(again->spared_attempts, 1);
    EXPECT_FALSE(store->requeue_for(id, 1, {"worker-crashed", "x", false}));  // a lost attempt: fenced
  }
  // Cut off running at attempt 2 of which one is spared: one counted attempt of two, so it is
  // re-queued at open, not failed as poison.
  auto reopened = open_store(options);
  EXPECT_EQ(reopened->failed_at_open(), 0u);
  EXPECT_EQ(reopened->get(id, false)->status, "queued");
}

TEST_F(JobStoreTest, AResultDamagedInTheStoreFailsItsChecksumOnEveryRead) {
  auto owned = open_store();
  JobStore& store = *owned;
  const std::string id = store.submit("extremes", sample_request()).job.id;
  store.claim_next();
  const std::string text = R"({"kind":"extremes","values":[1.5,2.5,3.5]})";
  ASSERT_TRUE(store.complete_text(id, text));
  ASSERT_EQ(store.result_text(id), text);
  ASSERT_TRUE(store.open_result(id));
  const std::string damage = "UPDATE jobs SET result = substr(result, 1, 20) WHERE id = '" + id + "'";
  if (postgresql()) {
    location_->pg().admin().exec(damage);
  } else {
    Database db(db_path());
    db.exec(damage);
  }
  EXPECT_THROW(store.result_text(id), ResultCorrupt);
  EXPECT_THROW(store.open_result(id), ResultCorrupt);
}

TEST_F(JobStoreTest, ADatabaseFileReplacedUnderTheStoreRefusesWrites) {
  SQLITE_ONLY();
  SqliteJobStore store(db_path());
  store.submit("extremes", sample_request());
  EXPECT_TRUE(store.health().degraded_reason.empty());
  fs::rename(db_path(), db_path() + ".moved");
  EXPECT_THROW(store.submit("extremes", sample_request()), StoreReplaced);
  EXPECT_THROW(store.claim_next(), StoreReplaced);
  EXPECT_EQ(store.health().degraded_reason, "store-replaced");
  EXPECT_NE(store.health().degraded_detail.find("deleted"), std::string::npos) << store.health().degraded_detail;
  EXPECT_EQ(store.get(store.list().front().id, false)->status, "queued");  // reads still answer
}

TEST_F(JobStoreTest, RequeueOfACancelledRunningJobEndsIt) {
  auto owned = open_store();
  JobStore& store = *owned;
  const std::string id = store.submit("extremes", sample_request()).job.id;
  store.claim_next();
  EXPECT_FALSE(store.cancel_requested(id));
  store.cancel(id);
  EXPECT_TRUE(store.cancel_requested(id));
  EXPECT_FALSE(store.requeue(id));
  EXPECT_EQ(store.get(id)->status, "cancelled");
}

TEST_F(JobStoreTest, CountsByKindAndStatus) {
  auto owned = open_store();
  JobStore& store = *owned;
  store.submit("extremes", sample_request(1));
  store.submit("extremes", sample_request(2));
  const std::string id = store.submit("impulse_response", sample_request(3)).job.id;
  store.cancel(id);
  const auto counts = store.count_by_kind_and_status();
  EXPECT_EQ(counts.at({"extremes", "queued"}), 2u);
  EXPECT_EQ(counts.at({"impulse_response", "cancelled"}), 1u);
  EXPECT_EQ(counts.size(), 2u);
}

TEST_F(JobStoreTest, MigratesAVersionOneFileKeepingItsJobs) {
  SQLITE_ONLY();
  {
    // A file as the first release left it: only migration 1.
    Database db(db_path());
    db.exec("CREATE TABLE schema_version (version INTEGER NOT NULL)");
    db.exec(R"sql(CREATE TABLE jobs (
  seq INTEGER PRIMARY KEY AUTOINCREMENT, id TEXT NOT NULL UNIQUE, kind TEXT NOT NULL,
  status TEXT NOT NULL CHECK (status IN ('queued', 'running', 'succeeded', 'failed', 'cancelled')),
  progress REAL NOT NULL DEFAULT 0 CHECK (progress >= 0 AND progress <= 1),
  priority INTEGER NOT NULL DEFAULT 0, submitted_at TEXT NOT NULL, started_at TEXT, finished_at TEXT,
  request TEXT NOT NULL, result TEXT, error TEXT, idempotency_key TEXT,
  attempts INTEGER NOT NULL DEFAULT 0, cancel_requested INTEGER NOT NULL DEFAULT 0);
CREATE INDEX jobs_queue ON jobs (status, priority DESC, seq);
CREATE UNIQUE INDEX jobs_idempotency_key ON jobs (idempotency_key) WHERE idempotency_key IS NOT NULL;
INSERT INTO jobs (id, kind, status, submitted_at, request) VALUES ('old', 'extremes', 'queued', 't', '{}');
INSERT INTO schema_version (version) VALUES (1);)sql");
  }
  SqliteJobStore store(db_path());
  EXPECT_EQ(store.schema_version(), 6);
  EXPECT_EQ(store.get("old")->status, "queued");
  Database db(db_path());
  EXPECT_EQ(db.query_text("SELECT name FROM sqlite_master WHERE name = 'cache_entries'"), "cache_entries");
  // v6: result is the last column of a row (the piecewise writes of complete_from need it).
  EXPECT_EQ(db.query_text("SELECT name FROM pragma_table_info('jobs') ORDER BY cid DESC LIMIT 1"), "result");
  EXPECT_EQ(db.query_text("SELECT COUNT(*) FROM sqlite_master WHERE type = 'index' AND tbl_name = 'jobs' AND sql IS NOT NULL"), "5");
  EXPECT_EQ(store.integrity_check(), "ok");
}

TEST_F(JobStoreTest, RefusesNewerSchemaVersion) {
  SQLITE_ONLY();
  {
    SqliteJobStore store(db_path());
  }
  {
    Database db(db_path());
    db.exec("INSERT INTO schema_version (version) VALUES (99)");
  }
  EXPECT_THROW(SqliteJobStore store(db_path()), DatabaseError);
}

TEST_F(JobStoreDatabaseTest, TransactionRollsBackUnlessCommitted) {
  Database db(db_path());
  db.exec("CREATE TABLE t (x INTEGER)");
  {
    Transaction transaction(db);
    Statement(db, "INSERT INTO t (x) VALUES (?)").bind(1, 1).run();
  }  // dropped: rolled back
  {
    Transaction transaction(db);
    Statement insert(db, "INSERT INTO t (x) VALUES (?)");
    insert.bind(1, 2).run();
    insert.reset();
    insert.bind(1, 3).run();
    transaction.commit();
  }
  Statement sum(db, "SELECT COUNT(*), SUM(x) FROM t");
  ASSERT_TRUE(sum.step());
  EXPECT_EQ(sum.column_int64(0), 2);
  EXPECT_EQ(sum.column_int64(1), 5);
  EXPECT_FALSE(sum.step());
}

TEST_F(JobStoreDatabaseTest, StatementBindsAndReadsEveryType) {
  Database db(db_path());
  Statement row(db, "SELECT ?, ?, ?, ?");
  row.bind(1, std::int64_t{1} << 40).bind(2, 2.5).bind(3, std::string("text")).bind_null(4);
  ASSERT_TRUE(row.step());
  EXPECT_EQ(row.column_int64(0), std::int64_t{1} << 40);
  EXPECT_EQ(row.column_double(1), 2.5);
  EXPECT_EQ(row.column_text(2), "text");
  EXPECT_TRUE(row.is_null(3));
  EXPECT_EQ(row.column_text(3), "");
  EXPECT_EQ(db.query_text("PRAGMA synchronous"), "2");  // FULL
  EXPECT_EQ(db.query_text("PRAGMA foreign_keys"), "1");
}

TEST_F(JobStoreDatabaseTest, ErrorsCarryCodeAndMessage) {
  Database db(db_path());
  try {
    Statement(db, "SELECT * FROM missing_table");
    FAIL() << "prepared a statement on a missing table";
  } catch (const DatabaseError& error) {
    EXPECT_EQ(error.code(), SQLITE_ERROR);
    EXPECT_NE(std::string(error.what()).find("no such table: missing_table"), std::string::npos)
        << error.what();
  }
  db.exec("CREATE TABLE u (x INTEGER UNIQUE)");
  db.exec("INSERT INTO u VALUES (1)");
  try {
    db.exec("INSERT INTO u VALUES (1)");
    FAIL() << "inserted a duplicate";
  } catch (const DatabaseError& error) {
    EXPECT_EQ(error.code() & 0xff, SQLITE_CONSTRAINT);
  }
}


// A split job: a parent and its shards. The parent waits (queued, not claimable) until every
// shard has succeeded; its shards' results come back in shard order whatever order they ended in.
TEST_F(JobStoreTest, AShardedParentRunsAfterAllItsShardsInShardOrder) {
  auto store = open_store();
  const json parent_request = sample_request();
  std::vector<json> shards;
  for (int i = 0; i < 3; ++i) {
    json s = parent_request;
    s["shard"] = {{"first", 10 * i}, {"count", 10}};
    shards.push_back(s);
  }
  const auto outcome = store->submit_sharded("impulse_response", parent_request, shards);
  ASSERT_TRUE(outcome.created);
  const std::string parent = outcome.job.id;
  EXPECT_EQ(outcome.job.shards_total, 3);
  EXPECT_EQ(outcome.job.shards_done, 0);
  EXPECT_EQ(outcome.job.to_json().at("shards"), json({{"done", 0}, {"total", 3}}));
  std::vector<JobRecord> claimed;
  for (int i = 0; i < 3; ++i) {
    auto job = store->claim_next();
    ASSERT_TRUE(job);
    EXPECT_EQ(job->parent, parent);  // never the parent while a shard is unfinished
    EXPECT_EQ(job->shard, i);
    EXPECT_EQ(job->to_json().at("parent"), parent);
    claimed.push_back(*job);
  }
  EXPECT_FALSE(store->claim_next());
  // They end out of order: 2, 0, 1.
  for (int i : {2, 0}) ASSERT_TRUE(store->complete(claimed[i].id, {{"part", i}}, claimed[i].attempts));
  auto waiting = store->get(parent, false);
  EXPECT_EQ(waiting->status, "queued");
  EXPECT_EQ(waiting->shards_done, 2);
  // Two of three shards and none of the parent's own share (the aggregate) done: 2 of 4.
  EXPECT_EQ(waiting->to_json().at("status"), "running");  // its shards have started
  EXPECT_NEAR(waiting->to_json().at("progress").get<double>(), 2.0 / 4.0, 1e-12);
  EXPECT_FALSE(store->claim_next());
  EXPECT_TRUE(store->shard_results(parent).empty());  // not all succeeded yet
  ASSERT_TRUE(store->complete(claimed[1].id, {{"part", 1}}, claimed[1].attempts));
  auto run = store->claim_next();
  ASSERT_TRUE(run);
  EXPECT_EQ(run->id, parent);
  const auto results = store->shard_results(parent);
  ASSERT_EQ(results.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(json::parse(results[i]).at("part"), i);
}

TEST_F(JobStoreTest, CancellingAParentCancelsItsShardsAndAFailedShardFailsItsParent) {
  auto store = open_store();
  const json request = sample_request();
  const std::vector<json> shards(3, request);
  // DELETE of the parent: queued shards end now, a running one is asked to stop.
  const std::string a = store->submit_sharded("impulse_response", request, shards).job.id;
  auto running = store->claim_next();
  ASSERT_TRUE(running);
  const auto cancelled = store->cancel(a);
  EXPECT_EQ(cancelled->status, "cancelled");
  EXPECT_TRUE(store->cancel_requested(running->id));
  ASSERT_EQ(store->list({}, {}, 100, a).size(), 3u);
  for (const auto& job : store->list({}, {}, 100, a)) {
    EXPECT_EQ(job.parent, a);
    if (job.id != running->id) {
      EXPECT_EQ(job.status, "cancelled") << job.shard;
    }
  }
  EXPECT_FALSE(store->claim_next());
  // A shard that fails fails its parent with the shard's problem, and the other shards end.
  const std::string b = store->submit_sharded("impulse_response", request, shards).job.id;
  auto first = store->claim_next();
  ASSERT_TRUE(first);
  ASSERT_EQ(first->parent, b);
  const json problem = {{"type", "https://aeroresp.dev/problems/internal"}, {"title", "Internal error"}, {"status", 500}};
  ASSERT_TRUE(store->fail(first->id, problem, first->attempts));
  const auto failed = store->get(b, false);
  EXPECT_EQ(failed->status, "failed");
  EXPECT_EQ(failed->error->at("type"), problem.at("type"));
  ASSERT_EQ(store->list({}, {}, 100, b).size(), 3u);
  for (const auto& job : store->list({}, {}, 100, b)) {
    EXPECT_EQ(job.parent, b);
    if (job.id != first->id) {
      EXPECT_EQ(job.status, "cancelled") << job.shard;
    }
  }
  EXPECT_EQ(store->list({}, {}, 100).size(), 2u);  // the two parents; shards only under ?parent
  EXPECT_FALSE(store->claim_next());
}

}  // namespace
}  // namespace aeroresp::server
