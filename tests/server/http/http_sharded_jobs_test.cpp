// A sharded ensemble looks like one job over HTTP (SQLite, and PostgreSQL as the "postgresql."
// entries): GET /v1/jobs lists the top-level jobs only, ?parent=ID that parent's shards; the
// parent is running from its first shard's start, its progress never goes back (not when its own
// aggregation starts after the last shard), and its cache counts are the sum of its shards'.

#include <string>
#include <vector>

#include "tests/server/http/http_fixture.hpp"

namespace aeroresp::server {
namespace {

// Nine generated profiles, three per shard with shard_units = 3.
json small_ensemble() {
  return {{"kind", "wind_ensemble"}, {"vehicle", "saturn-c5-like"}, {"flight_times_s", {70}},
          {"aero", {"PWLG"}}, {"reference", "PWLG"}, {"coordinates", {"eta1"}},
          {"winds", {{"generator", {{"model", "profile-1-like"}, {"count", 9}, {"seed", 1}}}}}};
}

json get_json(httplib::Client& client, const std::string& path) {
  const httplib::Result res = client.Get(path.c_str());
  if (!res) {
    ADD_FAILURE() << path << ": " << httplib::to_string(res.error());
    return json();
  }
  EXPECT_EQ(res->status, 200) << path << ": " << res->body;
  return json::parse(res->body);
}

std::vector<std::string> ids_of(const json& listing) {
  std::vector<std::string> ids;
  for (const json& job : listing.at("jobs")) ids.push_back(job.at("id"));
  return ids;
}

// The store plays the worker (no worker pool), so each step of the parent's life is seen as
// the HTTP reader sees it.
TEST_F(HttpServiceTest, ShardedParentIsOneRunningJobWhoseProgressNeverGoesBack) {
  HttpServiceOptions options;
  options.shard_units = 3;
  start(0, options);
  const httplib::Result submitted = post_job(small_ensemble().dump());
  ASSERT_TRUE(submitted);
  ASSERT_EQ(submitted->status, 202) << submitted->body;
  const std::string parent = json::parse(submitted->body).at("id");
  const httplib::Result other = post_job(kGrowthJob);
  ASSERT_TRUE(other);
  const std::string single = json::parse(other->body).at("id");

  // Top-level jobs only; the shards under ?parent=.
  EXPECT_EQ(ids_of(get_json(*client_, "/v1/jobs")), (std::vector<std::string>{single, parent}));
  const json shards = get_json(*client_, "/v1/jobs?parent=" + parent);
  ASSERT_EQ(shards.at("jobs").size(), 3u);
  for (const json& shard : shards.at("jobs")) EXPECT_EQ(shard.at("parent"), parent);
  EXPECT_TRUE(get_json(*client_, "/v1/jobs?parent=" + single).at("jobs").empty());
  expect_problem(client_->Get("/v1/jobs?parent=nope"), 404);
  // Pages: the job after `before`.
  EXPECT_EQ(ids_of(get_json(*client_, "/v1/jobs?limit=1")), (std::vector<std::string>{single}));
  EXPECT_EQ(ids_of(get_json(*client_, "/v1/jobs?limit=1&before=" + single)), (std::vector<std::string>{parent}));
  EXPECT_TRUE(get_json(*client_, "/v1/jobs?limit=1&before=" + parent).at("jobs").empty());

  json seen = get_json(*client_, "/v1/jobs/" + parent);
  EXPECT_EQ(seen.at("status"), "queued");
  EXPECT_TRUE(seen.at("started_at").is_null());
  double last_progress = seen.at("progress");
  const auto step = [&](const std::string& what) {
    const json now = get_json(*client_, "/v1/jobs/" + parent);
    EXPECT_GE(now.at("progress").get<double>(), last_progress) << what << ": " << now.dump();
    last_progress = now.at("progress");
    return now;
  };

  // The shards are claimed in order (queued before the growth job), then the parent.
  for (int i = 0; i < 3; ++i) {
    const std::optional<JobRecord> shard = store_->claim_next();
    ASSERT_TRUE(shard);
    ASSERT_EQ(shard->parent, parent);
    if (i == 0) {
      const json running = step("first shard claimed");
      EXPECT_EQ(running.at("status"), "running") << "a parent is running from its first shard's start";
      EXPECT_EQ(running.at("started_at"), get_json(*client_, "/v1/jobs/" + shard->id).at("started_at"));
      // Listed as running, not as queued.
      EXPECT_EQ(ids_of(get_json(*client_, "/v1/jobs?status=running")), (std::vector<std::string>{parent}));
      EXPECT_EQ(ids_of(get_json(*client_, "/v1/jobs?status=queued")), (std::vector<std::string>{single}));
    }
    ASSERT_TRUE(store_->set_progress(shard->id, 0.5));
    EXPECT_GT(step("shard half done").at("progress").get<double>(), 0.0);
    ASSERT_TRUE(store_->complete(shard->id, json{{"part", i}}));
    const json after = step("shard done");
    EXPECT_EQ(after.at("status"), "running");
    EXPECT_EQ(after.at("shards").at("done"), i + 1);
  }
  // The parent's own run (the aggregate) continues from where its shards left the progress.
  const std::optional<JobRecord> own = store_->claim_next();
  ASSERT_TRUE(own);
  ASSERT_EQ(own->id, parent);
  EXPECT_EQ(step("parent claimed").at("status"), "running");
  ASSERT_TRUE(store_->set_progress(parent, 0.5));
  step("parent half done");
  ASSERT_TRUE(store_->complete(parent, json{{"kind", "wind_ensemble"}}));
  const json done = step("parent done");
  EXPECT_EQ(done.at("status"), "succeeded");
  EXPECT_EQ(done.at("progress"), 1.0);
}

// A real run on a worker with the cache: the parent's cache counts are its shards' sum.
TEST_F(HttpServiceTest, ShardedParentCountsItsShardsCacheUse) {
  HttpServiceOptions options;
  options.shard_units = 3;
  start(1, options, {}, 64 << 20);
  const httplib::Result res = post_job(small_ensemble().dump(), "?wait=60");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  const json job = json::parse(res->body);
  ASSERT_EQ(job.at("status"), "succeeded") << res->body;
  EXPECT_EQ(job.at("progress"), 1.0);
  const std::string parent = job.at("id");
  std::int64_t hits = 0, misses = 0;
  const json shards = get_json(*client_, "/v1/jobs?parent=" + parent);
  ASSERT_EQ(shards.at("jobs").size(), 3u);
  for (const json& shard : shards.at("jobs")) {
    const json result = get_json(*client_, "/v1/jobs/" + shard.at("id").get<std::string>() + "/result");
    hits += result.at("cache").at("hits").get<std::int64_t>();
    misses += result.at("cache").at("misses").get<std::int64_t>();
  }
  EXPECT_GT(misses, 0) << "the first shard computes the band's kernels";
  const json result = get_json(*client_, "/v1/jobs/" + parent + "/result");
  EXPECT_EQ(result.at("cache"), json({{"hits", hits}, {"misses", misses}}));
  EXPECT_EQ(ids_of(get_json(*client_, "/v1/jobs")), (std::vector<std::string>{parent}));
}

}  // namespace
}  // namespace aeroresp::server
