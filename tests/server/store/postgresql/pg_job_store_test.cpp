// The PostgreSQL store as several nodes see it (docs/scale-out.md), on a real PostgreSQL: the cluster at
// AERORESP_TEST_PG_URL (scripts/pg-test-cluster; scripts/test starts one), a fresh schema per
// test. Skipped when no cluster is given. Each "node" is a PgJobStore of its own, with its own
// connections, listener and node name, as separate server processes would have.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "server/store/postgresql/pg_job_store.hpp"
#include "server/store/postgresql/pg_result_cache.hpp"
#include "tests/server/store/store_test_support.hpp"

namespace aeroresp::server {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

json request(int n) { return {{"kind", "extremes"}, {"n", n}}; }

class PgJobStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::optional<std::string> url = test_pg_url();
    if (!url) GTEST_SKIP() << "no AERORESP_TEST_PG_URL (scripts/pg-test-cluster start DIR)";
    schema_ = std::make_unique<TestPgSchema>(*url);
  }
  void TearDown() override { schema_.reset(); }

  std::unique_ptr<PgJobStore> open(const std::string& node, std::chrono::milliseconds lease = 30s,
                                   const std::string& application_name = "") {
    StoreOptions options;
    options.node = node;
    options.lease = lease;
    options.connections = 6;
    // The URL's application_name overrides the store's own, so a test can single out its
    // connections in pg_stat_activity.
    const std::string url =
        application_name.empty() ? schema_->url() : schema_->url() + "&application_name=" + application_name;
    return std::make_unique<PgJobStore>(url, options);
  }

  std::unique_ptr<TestPgSchema> schema_;
};

// Records the events a store delivers, and waits for one.
class EventLog {
 public:
  explicit EventLog(JobStore& store) : store_(store) {
    id_ = store_.subscribe([this](const StoreEvent& e) {
      std::lock_guard lock(mutex_);
      events_.push_back(e);
      cv_.notify_all();
    });
  }
  ~EventLog() { store_.unsubscribe(id_); }
  bool wait_for(StoreEvent::Type type, const std::string& job_id = "", std::chrono::milliseconds timeout = 5s) {
    std::unique_lock lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] {
      for (const StoreEvent& e : events_) {
        if (e.type == type && (job_id.empty() || e.job_id == job_id)) return true;
      }
      return false;
    });
  }

 private:
  JobStore& store_;
  std::size_t id_ = 0;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<StoreEvent> events_;
};

// Three nodes, four claimers each, 300 jobs: SKIP LOCKED hands every job to exactly one claim,
// every node gets some, and each completion succeeds once.
TEST_F(PgJobStoreTest, ThreeNodesClaimDistinctJobsAndCompleteEachOnce) {
  std::vector<std::unique_ptr<PgJobStore>> nodes;
  for (const char* name : {"node-a", "node-b", "node-c"}) nodes.push_back(open(name));
  constexpr int kJobs = 300;
  std::set<std::string> submitted;
  for (int i = 0; i < kJobs; ++i) submitted.insert(nodes[static_cast<std::size_t>(i % 3)]->submit("extremes", request(i)).job.id);
  ASSERT_EQ(submitted.size(), static_cast<std::size_t>(kJobs));

  std::mutex mutex;
  std::map<std::string, int> completions;        // job -> successful completions
  std::map<std::string, int> completed_by_node;  // node -> jobs
  std::vector<std::thread> claimers;
  for (auto& node : nodes) {
    for (int t = 0; t < 4; ++t) {
      claimers.emplace_back([&, store = node.get()] {
        while (auto job = store->claim_next()) {
          EXPECT_EQ(job->node, store->node());
          const bool done = store->complete(job->id, {{"by", store->node()}}, job->attempts);
          EXPECT_FALSE(store->complete(job->id, {{"by", "again"}}, job->attempts));
          std::lock_guard lock(mutex);
          if (done) {
            ++completions[job->id];
            ++completed_by_node[store->node()];
          }
        }
      });
    }
  }
  for (auto& t : claimers) t.join();
  EXPECT_EQ(completions.size(), static_cast<std::size_t>(kJobs));
  for (const auto& [id, n] : completions) EXPECT_EQ(n, 1) << id;
  for (const char* name : {"node-a", "node-b", "node-c"}) EXPECT_GT(completed_by_node[name], 0) << name;
  EXPECT_EQ(nodes[0]->count_by_status().at("succeeded"), static_cast<std::size_t>(kJobs));
  // The stored result is the completing node's own.
  for (const std::string& id : submitted) {
    const auto job = nodes[1]->get(id);
    EXPECT_EQ(job->result->at("by"), job->node);
    EXPECT_EQ(job->attempts, 1);
  }
}

// A node that stalls past its lease loses the job to another node; its late writes are refused
// and the other node's result is the one kept.
TEST_F(PgJobStoreTest, AStalledNodesLateCompletionIsRefused) {
  auto a = open("node-a", 300ms);
  auto b = open("node-b", 300ms);
  const std::string id = a->submit("extremes", request(1)).job.id;
  const auto first = a->claim_next();
  ASSERT_TRUE(first);
  EXPECT_FALSE(b->claim_next());  // held by a
  std::this_thread::sleep_for(450ms);  // a is "paused": no heartbeat
  EXPECT_EQ(b->renew_leases({}), 0u);
  EXPECT_EQ(b->requeue_expired(), 1u);
  const auto second = b->claim_next();
  ASSERT_TRUE(second);
  EXPECT_EQ(second->attempts, 2);
  EXPECT_EQ(second->node, "node-b");
  // a wakes up: its heartbeat no longer holds the job, its writes change nothing.
  EXPECT_EQ(a->renew_leases({{id, first->attempts}}), 0u);
  EXPECT_FALSE(a->set_progress(id, 0.9, first->attempts));
  EXPECT_FALSE(a->complete(id, {{"by", "node-a"}}, first->attempts));
  EXPECT_TRUE(b->complete(id, {{"by", "node-b"}}, second->attempts));
  EXPECT_FALSE(a->complete(id, {{"by", "node-a"}}, first->attempts));
  const auto job = a->get(id);
  EXPECT_EQ(job->status, "succeeded");
  EXPECT_EQ(job->result, (json{{"by", "node-b"}}));
  EXPECT_EQ(job->node, "node-b");
}

TEST_F(PgJobStoreTest, ASecondProcessWithTheSameNodeNameIsRefused) {
  auto a = open("node-a");
  try {
    open("node-a");
    FAIL() << "two stores with one node name";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("node 'node-a' is already running"), std::string::npos) << e.what();
  }
  a.reset();
  EXPECT_NO_THROW(open("node-a"));  // the lock went with the connection
}

TEST_F(PgJobStoreTest, ARestartedNodeRequeuesItsOwnRunningJobsAtOnce) {
  std::string mine, theirs;
  auto b = open("node-b");
  {
    auto a = open("node-a");
    mine = a->submit("extremes", request(1)).job.id;
    theirs = a->submit("extremes", request(2)).job.id;
    ASSERT_EQ(a->claim_next()->id, mine);
    ASSERT_EQ(b->claim_next()->id, theirs);
  }  // node-a "crashed"
  auto a = open("node-a");
  EXPECT_EQ(a->requeued_at_open(), 1u);
  EXPECT_EQ(a->get(mine)->status, "queued");
  EXPECT_EQ(a->get(theirs)->status, "running");  // node-b is alive: its job is left alone
}

// LISTEN/NOTIFY: what one node writes wakes the others, with no polling.
TEST_F(PgJobStoreTest, NotificationsReachTheOtherNodes) {
  auto a = open("node-a");
  auto b = open("node-b");
  EventLog heard(*b);
  const std::string id = a->submit("extremes", request(1)).job.id;
  EXPECT_TRUE(heard.wait_for(StoreEvent::Type::job_queued));
  ASSERT_TRUE(a->claim_next());
  ASSERT_TRUE(a->set_progress(id, 0.5));
  EXPECT_TRUE(heard.wait_for(StoreEvent::Type::job_changed, id));
  EXPECT_EQ(b->get(id)->progress, 0.5);
  ASSERT_TRUE(a->complete(id, {{"ok", true}}));
  EXPECT_TRUE(heard.wait_for(StoreEvent::Type::job_ended, id));
}

// A DELETE on one node reaches the worker on another through NOTIFY, without a query per check.
TEST_F(PgJobStoreTest, ACancelOnOneNodeIsSeenByTheRunningNode) {
  auto a = open("node-a");
  auto b = open("node-b");
  const std::string id = a->submit("extremes", request(1)).job.id;
  ASSERT_TRUE(a->claim_next());
  EXPECT_FALSE(a->cancel_requested(id));
  EventLog heard(*a);
  b->cancel(id);
  ASSERT_TRUE(heard.wait_for(StoreEvent::Type::job_changed, id));
  EXPECT_TRUE(a->cancel_requested(id));
  EXPECT_FALSE(a->set_progress(id, 0.5));
  EXPECT_EQ(b->get(id)->status, "cancelled");
}

TEST_F(PgJobStoreTest, ResultsAreStreamedInSlices) {
  auto a = open("node-a");
  const std::string id = a->submit("extremes", request(1)).job.id;
  ASSERT_TRUE(a->claim_next());
  json big = json::array();
  for (int i = 0; i < 200000; ++i) big.push_back(i * 0.5);
  const json result = {{"samples", big}, {"unit", "µs"}};
  ASSERT_TRUE(a->complete(id, result));
  const std::string text = *a->result_text(id);
  EXPECT_EQ(text, result.dump());
  EXPECT_EQ(a->result_size(id), text.size());
  auto reader = a->open_result(id);
  ASSERT_TRUE(reader);
  ASSERT_EQ(reader->size(), text.size());
  std::string streamed;
  for (std::size_t offset = 0; offset < text.size(); offset += 100000) {
    const std::size_t n = std::min<std::size_t>(100000, text.size() - offset);
    std::string chunk(n, '\0');
    ASSERT_TRUE(reader->read(offset, chunk.data(), n));
    streamed += chunk;
  }
  EXPECT_EQ(streamed, text);
  char past[1];
  EXPECT_FALSE(reader->read(text.size(), past, 1));
  EXPECT_EQ(a->get(id)->result, result);
  EXPECT_FALSE(a->open_result("no-such-job"));
}

// Every server connection of the store killed (what a database restart does): the next call
// reconnects by itself and the listener comes back and says so.
TEST_F(PgJobStoreTest, ReconnectsAfterItsConnectionsAreKilled) {
  // Only this test's connections: ctest runs other tests on the same cluster at the same time.
  const std::string application = "aeroresp-reconnect-" + std::to_string(::getpid());
  auto a = open("node-a", 30s, application);
  EventLog heard(*a);
  const std::string id = a->submit("extremes", request(1)).job.id;
  schema_->admin().exec(
      "SELECT pg_terminate_backend(pid) FROM pg_stat_activity "
      "WHERE application_name = '" + application + "' AND pid <> pg_backend_pid()");
  EXPECT_EQ(a->get(id)->status, "queued");  // one call: the pool's retry on a fresh connection
  EXPECT_TRUE(heard.wait_for(StoreEvent::Type::reconnected, "", 15s));
  EXPECT_TRUE(a->health().reachable);
  auto b = open("node-b");
  EventLog heard_again(*a);
  b->submit("extremes", request(2));
  EXPECT_TRUE(heard_again.wait_for(StoreEvent::Type::job_queued));  // listening again
}

TEST_F(PgJobStoreTest, AnUnreachableServerOrAWrongUrlFailsAtOnceWithAClearError) {
  const auto started = std::chrono::steady_clock::now();
  try {
    PgJobStore store("postgresql://postgres@127.0.0.1:1/aeroresp");
    FAIL() << "connected to port 1";
  } catch (const StoreUnavailable& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot connect to postgresql postgres@127.0.0.1:1/aeroresp"), std::string::npos) << what;
    EXPECT_NE(what.find("Connection refused"), std::string::npos) << what;
  }
  EXPECT_LT(std::chrono::steady_clock::now() - started, 6s);
  EXPECT_THROW(PgJobStore("postgresql://postgres@127.0.0.1:5432/db?nonsense=1"), std::invalid_argument);
  // A database that does not exist on a server that does.
  const std::string base = *test_pg_url();
  const std::string missing = base.substr(0, base.rfind('/')) + "/no_such_database_here";
  try {
    PgJobStore store(missing);
    FAIL() << "opened a missing database";
  } catch (const StoreUnavailable& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_database_here"), std::string::npos) << e.what();
  }
  // The password never appears in a message.
  try {
    PgJobStore store("postgresql://postgres:secret-pw@127.0.0.1:1/aeroresp");
    FAIL();
  } catch (const StoreUnavailable& e) {
    EXPECT_EQ(std::string(e.what()).find("secret-pw"), std::string::npos) << e.what();
  }
}

TEST_F(PgJobStoreTest, NodesStartingTogetherMigrateOnce) {
  std::vector<std::thread> starters;
  std::atomic<int> opened{0};
  for (int i = 0; i < 4; ++i) {
    starters.emplace_back([&, i] {
      auto store = open("node-" + std::to_string(i));
      EXPECT_EQ(store->schema_version(), 6);
      ++opened;
    });
  }
  for (auto& t : starters) t.join();
  EXPECT_EQ(opened.load(), 4);
  EXPECT_EQ(schema_->admin().exec("SELECT COUNT(*) FROM schema_version").int64(0, 0), 6);
}

TEST_F(PgJobStoreTest, RefusesASchemaNewerThanThisBuild) {
  open("node-a").reset();
  schema_->admin().exec("INSERT INTO schema_version (version) VALUES (99)");
  try {
    open("node-b");
    FAIL() << "opened a schema of version 99";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("schema version 99, newer than this build's 6"), std::string::npos) << e.what();
  }
}

// The cache shared by the nodes, with each node's memory in front.
TEST_F(PgJobStoreTest, CacheIsSharedAcrossNodesAndClearedOnAll) {
  auto a = open("node-a");
  auto b = open("node-b");
  PgResultCache cache_a(*a, 1 << 20), cache_b(*b, 1 << 20);
  cache_a.store("kernel", R"({"band":70})", std::string("\x01\x00\x02", 3));
  const auto found = cache_b.find("kernel", R"({"band":70})");
  ASSERT_TRUE(found);
  EXPECT_EQ(*found, std::string("\x01\x00\x02", 3));  // binary-safe, from the table
  EXPECT_EQ(cache_b.memory_entries(), 1);
  EXPECT_EQ(cache_b.memory_hits(), 0);
  EXPECT_TRUE(cache_b.find("kernel", R"({"band":70})"));
  EXPECT_EQ(cache_b.memory_hits(), 1);  // the second lookup costs no round trip
  EXPECT_FALSE(cache_b.find("kernel", R"({"band":80})"));
  EXPECT_FALSE(cache_b.find("series", R"({"band":70})"));
  EXPECT_EQ(cache_b.stats().entries, 1);

  // A planted collision: the key of A holding material B is a miss.
  schema_->admin().exec(
      "INSERT INTO cache_entries (key, kind, material, bytes, size, created_at, last_used) "
      "VALUES ($1, 'kernel', 'B', '\\x07', 2, 'now', 1)",
      {cache_key("kernel", "A")});
  EXPECT_FALSE(cache_a.find("kernel", "A"));

  EventLog heard(*b);
  EXPECT_EQ(cache_a.clear(), 2);
  ASSERT_TRUE(heard.wait_for(StoreEvent::Type::cache_cleared));
  EXPECT_EQ(cache_b.memory_entries(), 0);
  EXPECT_FALSE(cache_b.find("kernel", R"({"band":70})"));
}

TEST_F(PgJobStoreTest, CacheEvictionBoundsTheSharedTableAcrossNodes) {
  auto a = open("node-a");
  auto b = open("node-b");
  // 350 bytes in all; every entry is 100 bytes of payload plus its 10-byte material.
  PgResultCache cache_a(*a, 350), cache_b(*b, 350);
  const std::string payload(100, 'x');
  cache_a.store("kernel", "material-1", payload);
  std::this_thread::sleep_for(5ms);
  cache_b.store("kernel", "material-2", payload);
  std::this_thread::sleep_for(5ms);
  cache_a.store("kernel", "material-3", payload);
  std::this_thread::sleep_for(5ms);
  EXPECT_EQ(cache_a.stats().entries, 3);
  cache_b.store("kernel", "material-4", payload);  // 440 > 350: the oldest (node a's) goes
  const ResultCacheStats s = cache_b.stats();
  EXPECT_EQ(s.entries, 3);
  EXPECT_LE(s.bytes, 350);
  EXPECT_EQ(s.evictions, 1);
  const auto remaining = cache_a.entries(10);
  ASSERT_EQ(remaining.size(), 3u);
  for (const auto& e : remaining) EXPECT_NE(e.key, cache_key("kernel", "material-1"));
  // Node b, which never held material-1 in memory, misses it; an entry over the limit is refused.
  EXPECT_FALSE(cache_b.find("kernel", "material-1"));
  cache_b.store("kernel", "too-big", std::string(400, 'y'));
  EXPECT_FALSE(cache_a.find("kernel", "too-big"));
}

TEST_F(PgJobStoreTest, TheMemoryInFrontIsBounded) {
  auto a = open("node-a");
  PgResultCache cache(*a, 1 << 20, /*memory_bytes=*/250);
  for (int i = 0; i < 5; ++i) cache.store("kernel", "m" + std::to_string(i), std::string(100, 'z'));
  EXPECT_LE(cache.memory_bytes(), 250);
  EXPECT_EQ(cache.memory_entries(), 2);  // the two most recent
  EXPECT_EQ(cache.stats().entries, 5);   // the table keeps them all
  EXPECT_TRUE(cache.find("kernel", "m0"));  // from the table, then remembered
  EXPECT_EQ(cache.memory_hits(), 0);
}

}  // namespace
}  // namespace aeroresp::server
