// The service's second layer over real HTTP on loopback: the impulse-response cache, progress
// and cancellation of running jobs, the queue limit, server-sent events, metrics, the OpenAPI
// document, CORS and request framing.

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <chrono>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "tests/server/http/http_fixture.hpp"

namespace aeroresp::server {
namespace {

// 70 s band, one representation, one second: a few milliseconds of work with one kernel.
const char* const kImpulseJob =
    R"({"kind":"impulse_response","vehicle":"saturn-c5-like","flight_time_s":70,"input":"impulse",)"
    R"("duration_s":1,"aero":["PP"],"include_events":false})";

// Every band of the catalog, no histories: long enough (hundreds of ms) to be caught running.
const char* const kLongWindJob =
    R"({"kind":"wind_response","vehicle":"saturn-c5-like","flight_times_s":[50,60,70,80,90],)"
    R"("wind":"profile-1-like","include_responses":false})";

using HttpFeaturesTest = HttpServiceTest;

json result_of(httplib::Client& client, const std::string& id) {
  const auto res = client.Get(("/v1/jobs/" + id + "/result").c_str());
  EXPECT_TRUE(res);
  EXPECT_EQ(res->status, 200) << res->body;
  return json::parse(res->body);
}

std::string run_and_wait(HttpServiceTest& t, const std::string& body, httplib::Client& client) {
  const auto res = client.Post("/v1/jobs?wait=30", body, "application/json");
  EXPECT_TRUE(res);
  EXPECT_EQ(res->status, 200) << res->body;
  const json job = json::parse(res->body);
  EXPECT_EQ(job.at("status"), "succeeded") << res->body;
  (void)t;
  return job.at("id");
}

TEST_F(HttpFeaturesTest, SecondIdenticalJobHitsTheCacheAndAChangedBandMisses) {
  start(1, {}, {}, 64 << 20);
  const json first = result_of(*client_, run_and_wait(*this, kImpulseJob, *client_));
  EXPECT_EQ(first.at("cache"), (json{{"hits", 0}, {"misses", 1}}));
  const json second = result_of(*client_, run_and_wait(*this, kImpulseJob, *client_));
  EXPECT_EQ(second.at("cache"), (json{{"hits", 1}, {"misses", 0}}));
  EXPECT_EQ(first.at("responses"), second.at("responses"));

  // The same vehicle inline with one band parameter changed: a miss, not the stale kernel.
  json vehicle = json::parse(client_->Get("/v1/vehicles/saturn-c5-like")->body);
  for (auto& band : vehicle.at("bands")) {
    if (band.at("flight_time_s") == 70) band.at("slosh_modes")[0]["damping_ratio"] = 0.05;
  }
  json job = json::parse(kImpulseJob);
  job["vehicle"] = vehicle;
  const json changed = result_of(*client_, run_and_wait(*this, job.dump(), *client_));
  EXPECT_EQ(changed.at("cache"), (json{{"hits", 0}, {"misses", 1}}));
  EXPECT_NE(changed.at("responses"), first.at("responses"));

  const auto cache = client_->Get("/v1/cache");
  ASSERT_TRUE(cache);
  ASSERT_EQ(cache->status, 200);
  const json stats = json::parse(cache->body);
  EXPECT_EQ(stats.at("entries"), 2);
  EXPECT_EQ(stats.at("hits"), 1);
  EXPECT_EQ(stats.at("misses"), 2);
  EXPECT_GT(stats.at("bytes").get<int>(), 1000);
  EXPECT_EQ(stats.at("recent").size(), 2u);

  const auto cleared = client_->Delete("/v1/cache");
  ASSERT_TRUE(cleared);
  EXPECT_EQ(json::parse(cleared->body).at("removed"), 2);
  const json after = result_of(*client_, run_and_wait(*this, kImpulseJob, *client_));
  EXPECT_EQ(after.at("cache"), (json{{"hits", 0}, {"misses", 1}}));
}

TEST_F(HttpFeaturesTest, CacheRoutesAnswer404WithoutACache) {
  start(0);
  expect_problem(client_->Get("/v1/cache"), 404);
  expect_problem(client_->Delete("/v1/cache"), 404);
}

// Polls until the job is running (or ended), then returns its status object.
json wait_until_running(httplib::Client& client, const std::string& id) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  json job;
  while (std::chrono::steady_clock::now() < until) {
    job = json::parse(client.Get(("/v1/jobs/" + id).c_str())->body);
    if (job.at("status") != "queued") return job;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return job;
}

TEST_F(HttpFeaturesTest, RunningJobReportsProgressAndCancelsAtItsNextStep) {
  start(1);
  const auto posted = post_job(kLongWindJob);
  ASSERT_EQ(posted->status, 202) << posted->body;
  const std::string id = json::parse(posted->body).at("id");
  ASSERT_EQ(wait_until_running(*client_, id).at("status"), "running");
  const auto cancel = client_->Delete(("/v1/jobs/" + id).c_str());
  ASSERT_EQ(cancel->status, 200);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  json job;
  do {
    job = json::parse(client_->Get(("/v1/jobs/" + id).c_str())->body);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  } while (job.at("status") == "running" && std::chrono::steady_clock::now() < until);
  EXPECT_EQ(job.at("status"), "cancelled");
  EXPECT_LT(job.at("progress").get<double>(), 1.0);
  expect_problem(client_->Get(("/v1/jobs/" + id + "/result").c_str()), 409);
}

TEST_F(HttpFeaturesTest, ProgressRisesThroughTheBands) {
  start(1);
  const std::string id = json::parse(post_job(kLongWindJob)->body).at("id");
  std::set<double> seen;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  json job;
  do {
    job = json::parse(client_->Get(("/v1/jobs/" + id).c_str())->body);
    seen.insert(job.at("progress").get<double>());
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  } while (job.at("status") != "succeeded" && std::chrono::steady_clock::now() < until);
  ASSERT_EQ(job.at("status"), "succeeded");
  EXPECT_EQ(job.at("progress"), 1.0);
  int between = 0;
  for (double p : seen) between += p > 0.0 && p < 1.0;
  EXPECT_GE(between, 2) << "progress should be seen between 0 and 1 more than once";
}

TEST_F(HttpFeaturesTest, GracefulShutdownGivesRunningJobsBackToTheQueue) {
  start(1);
  const std::string id = json::parse(post_job(kLongWindJob)->body).at("id");
  ASSERT_EQ(wait_until_running(*client_, id).at("status"), "running");
  EXPECT_EQ(pool_->shutdown(std::chrono::milliseconds(0)), 1);
  const auto job = store_->get(id, false);
  EXPECT_EQ(job->status, "queued");
  EXPECT_EQ(job->attempts, 1);
  EXPECT_EQ(job->progress, 0.0);
}

TEST_F(HttpFeaturesTest, GracefulShutdownLetsAJobFinishWithinTheGrace) {
  start(1);
  const std::string id = json::parse(post_job(kImpulseJob)->body).at("id");
  ASSERT_NE(wait_until_running(*client_, id).at("status"), "queued");
  EXPECT_EQ(pool_->shutdown(std::chrono::seconds(30)), 0);
  EXPECT_EQ(store_->get(id, false)->status, "succeeded");
}

TEST_F(HttpFeaturesTest, FullQueueAnswers429WithRetryAfter) {
  HttpServiceOptions options;
  options.max_queued_jobs = 2;
  start(0, options);
  ASSERT_EQ(post_job(kImpulseJob)->status, 202);
  ASSERT_EQ(post_job(kImpulseJob)->status, 202);
  const auto refused = post_job(kImpulseJob);
  expect_problem(refused, 429);
  EXPECT_EQ(refused->get_header_value("Retry-After"), "5");
  EXPECT_EQ(store_->queue_depth(), 2u);
  EXPECT_EQ(client_->Get("/v1/health")->status, 200);  // still serving
}

// Reads a job's event stream until it closes (or `limit` events), on a client of its own.
std::vector<std::pair<std::string, json>> read_events(int port, const std::string& id, std::size_t limit = 100) {
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(30, 0);
  std::string buffer;
  std::vector<std::pair<std::string, json>> events;
  client.Get(("/v1/jobs/" + id + "/events").c_str(), [&](const char* data, std::size_t n) {
    buffer.append(data, n);
    std::size_t end;
    while ((end = buffer.find("\n\n")) != std::string::npos) {
      const std::string block = buffer.substr(0, end);
      buffer.erase(0, end + 2);
      if (block.rfind("event: ", 0) != 0) continue;  // a keep-alive comment
      const std::size_t nl = block.find('\n');
      events.emplace_back(block.substr(7, nl - 7), json::parse(block.substr(nl + 7)));
    }
    return events.size() < limit;
  });
  return events;
}

TEST_F(HttpFeaturesTest, EventStreamFollowsAJobToItsEnd) {
  start(0);
  const std::string id = json::parse(post_job(kImpulseJob)->body).at("id");
  std::vector<std::pair<std::string, json>> events;
  std::thread reader([&] { events = read_events(port_, id); });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  client_->Delete(("/v1/jobs/" + id).c_str());
  reader.join();
  ASSERT_GE(events.size(), 2u);
  EXPECT_EQ(events.front().first, "status");
  EXPECT_EQ(events.front().second.at("status"), "queued");
  EXPECT_EQ(events.back().first, "end");
  EXPECT_EQ(events.back().second.at("status"), "cancelled");
  EXPECT_EQ(events.back().second.at("id"), id);
}

TEST_F(HttpFeaturesTest, EventStreamOfARunJobEndsSucceeded) {
  start(1);
  const std::string id = json::parse(post_job(kLongWindJob)->body).at("id");
  const auto events = read_events(port_, id);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back().first, "end");
  EXPECT_EQ(events.back().second.at("status"), "succeeded");
  for (std::size_t i = 1; i < events.size(); ++i) {
    EXPECT_GE(events[i].second.at("progress").get<double>(), events[i - 1].second.at("progress").get<double>());
  }
}

TEST_F(HttpFeaturesTest, EventStreamsAreBoundedSoTheyCannotStarveTheServer) {
  HttpServiceOptions options;
  options.max_event_streams = 1;
  start(0, options);
  const std::string id = json::parse(post_job(kImpulseJob)->body).at("id");
  std::thread holder([&] { read_events(port_, id); });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto refused = client_->Get(("/v1/jobs/" + id + "/events").c_str());
  expect_problem(refused, 503);
  EXPECT_FALSE(refused->get_header_value("Retry-After").empty());
  EXPECT_EQ(client_->Get("/v1/health")->status, 200);
  client_->Delete(("/v1/jobs/" + id).c_str());  // ends the held stream
  holder.join();
  expect_problem(client_->Get("/v1/jobs/nope/events"), 404);
}

TEST_F(HttpFeaturesTest, MetricsCountJobsRequestsAndDurations) {
  start(1, {}, {}, 64 << 20);
  run_and_wait(*this, kImpulseJob, *client_);
  client_->Get("/v1/jobs/missing");
  // A request is counted by the server's logger, which httplib calls after the response is
  // written: the client can see its 404 before the counter moves. A job's end is counted by its
  // worker thread just after the store records it: the client can see the job succeeded first.
  // Scrape until all three have moved (each request, the POST too, is counted on its own thread).
  std::string text, content_type;
  int status = 0;
  for (int attempt = 0; attempt < 500; ++attempt) {  // 10 s at most; a millisecond or two when idle
    const auto res = client_->Get("/metrics");
    ASSERT_TRUE(res);
    status = res->status;
    content_type = res->get_header_value("Content-Type");
    text = res->body;
    if (text.find("method=\"GET\",code=\"404\"} 1") != std::string::npos &&
        text.find("method=\"POST\",code=\"200\"} 1") != std::string::npos &&
        text.find("aeroresp_job_duration_seconds_count{") != std::string::npos) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(status, 200);
  EXPECT_NE(content_type.find("text/plain"), std::string::npos);
  // Every sample names this server's node (several share a store); the lines below are matched without it.
  const std::string label = "node=\"" + store_->node() + "\"";
  std::istringstream samples(text);
  for (std::string sample; std::getline(samples, sample);) {
    if (!sample.empty() && sample[0] != '#') EXPECT_NE(sample.find("{" + label), std::string::npos) << sample;
  }
  for (const std::string& with : {"{" + label + ",", "{" + label + "}"}) {
    for (std::size_t at; (at = text.find(with)) != std::string::npos;) text.replace(at, with.size(), with.back() == ',' ? "{" : "");
  }
  for (const char* line : {"aeroresp_jobs{kind=\"impulse_response\",status=\"succeeded\"} 1",
                           "aeroresp_queue_depth 0",
                           "aeroresp_job_ends_total{kind=\"impulse_response\",status=\"succeeded\"} 1",
                           "aeroresp_job_duration_seconds_count{kind=\"impulse_response\"} 1",
                           "aeroresp_job_duration_seconds_bucket{kind=\"impulse_response\",le=\"+Inf\"} 1",
                           "aeroresp_http_requests_total{route=\"/v1/jobs\",method=\"POST\",code=\"200\"} 1",
                           "aeroresp_http_requests_total{route=\"/v1/jobs/{id}\",method=\"GET\",code=\"404\"} 1",
                           "aeroresp_cache_misses_total 1"}) {
    EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
  }
}

// The value of an unlabelled gauge of /metrics (every sample carries only the node label).
std::int64_t metrics_gauge(httplib::Client& client, const std::string& name) {
  const auto res = client.Get("/metrics");
  EXPECT_TRUE(res);
  if (!res || res->status != 200) return -1;
  std::istringstream samples(res->body);
  for (std::string sample; std::getline(samples, sample);) {
    if (sample.rfind(name + "{", 0) == 0) return std::stoll(sample.substr(sample.rfind(' ') + 1));
  }
  ADD_FAILURE() << "no sample " << name << " in\n" << res->body;
  return -1;
}

// aeroresp_cache_memory_bytes: the bytes of the cache's entries held in memory in front of its
// table, each counted as its stored size (bytes and material), within the memory's bound.
TEST_F(HttpFeaturesTest, MetricsCacheMemoryBytesIsWhatTheMemoryHolds) {
  const std::int64_t cache_limit = 64 << 20;
  start(1, {}, {}, cache_limit);
  const std::int64_t memory_bound = std::min<std::int64_t>(cache_limit, 64 << 20);  // the default bound
  EXPECT_EQ(metrics_gauge(*client_, "aeroresp_cache_memory_bytes"), 0);  // nothing read back yet

  const json first = result_of(*client_, run_and_wait(*this, kImpulseJob, *client_));
  ASSERT_EQ(first.at("cache"), (json{{"hits", 0}, {"misses", 1}}));
  const auto listed = client_->Get("/v1/cache");
  ASSERT_TRUE(listed);
  const json recent = json::parse(listed->body).at("recent");
  ASSERT_EQ(recent.size(), 1u);
  const std::int64_t stored_size = recent[0].at("bytes").get<std::int64_t>();
  ASSERT_GT(stored_size, 1000);
  // SQLite holds an entry once a hit read it back (and checked it); PostgreSQL holds what this
  // node stored, too.
  const bool holds_what_it_stores = store_->health().backend == "postgresql";
  EXPECT_EQ(metrics_gauge(*client_, "aeroresp_cache_memory_bytes"), holds_what_it_stores ? stored_size : 0);

  const json second = result_of(*client_, run_and_wait(*this, kImpulseJob, *client_));
  ASSERT_EQ(second.at("cache"), (json{{"hits", 1}, {"misses", 0}}));
  const std::int64_t held = metrics_gauge(*client_, "aeroresp_cache_memory_bytes");
  EXPECT_EQ(held, stored_size);
  EXPECT_LE(held, memory_bound);
  EXPECT_EQ(metrics_gauge(*client_, "aeroresp_cache_bytes"), stored_size);  // the table: the same entry
  ASSERT_TRUE(client_->Delete("/v1/cache"));
  EXPECT_EQ(metrics_gauge(*client_, "aeroresp_cache_memory_bytes"), 0);  // a clear empties the memory
}

TEST(RouteLabel, KeepsTheSeriesBounded) {
  EXPECT_EQ(route_label("GET", "/v1/jobs/abc123"), "/v1/jobs/{id}");
  EXPECT_EQ(route_label("GET", "/v1/jobs/abc123/result"), "/v1/jobs/{id}/result");
  EXPECT_EQ(route_label("GET", "/v1/jobs/abc/plots/x.svg"), "/v1/jobs/{id}/plots/{name}");
  EXPECT_EQ(route_label("GET", "/v1/vehicles/saturn"), "/v1/vehicles/{name}");
  EXPECT_EQ(route_label("GET", "/v1/whatever"), "other");
  EXPECT_EQ(route_label("GET", "/etc/passwd"), "other");
  EXPECT_EQ(route_label("GET", "/"), "/");
}

// Every route the server registers, with a concrete path for it.
struct Route {
  const char* method;
  const char* documented;  // the OpenAPI path
  const char* probe;       // a request path that reaches it
};
const Route kRoutes[] = {
    {"post", "/v1/jobs", "/v1/jobs"},
    {"get", "/v1/jobs", "/v1/jobs"},
    {"get", "/v1/jobs/{id}", "/v1/jobs/x"},
    {"delete", "/v1/jobs/{id}", "/v1/jobs/x"},
    {"get", "/v1/jobs/{id}/result", "/v1/jobs/x/result"},
    {"get", "/v1/jobs/{id}/events", "/v1/jobs/x/events"},
    {"get", "/v1/vehicles", "/v1/vehicles"},
    {"get", "/v1/vehicles/{name}", "/v1/vehicles/x"},
    {"get", "/v1/winds", "/v1/winds"},
    {"get", "/v1/winds/{name}", "/v1/winds/x"},
    {"get", "/v1/surfaces", "/v1/surfaces"},
    {"get", "/v1/surfaces/{name}", "/v1/surfaces/x"},
    {"get", "/v1/jobs/{id}/plots", "/v1/jobs/x/plots"},
    {"get", "/v1/jobs/{id}/plots/{name}.svg", "/v1/jobs/x/plots/y.svg"},
    {"get", "/v1/jobs/{id}/result.csv", "/v1/jobs/x/result.csv"},
    {"get", "/", "/"},
    {"get", "/dashboard/{file}", "/dashboard/app.js"},
    {"get", "/dashboard/vendor/uplot/{file}", "/dashboard/vendor/uplot/uPlot.iife.min.js"},
    {"get", "/v1/schemas/{name}", "/v1/schemas/x.json"},
    {"get", "/v1/cache", "/v1/cache"},
    {"delete", "/v1/cache", "/v1/cache"},
    {"get", "/v1/health", "/v1/health"},
    {"get", "/metrics", "/metrics"},
    {"get", "/v1/openapi.json", "/v1/openapi.json"},
    {"get", "/v1/openapi.yaml", "/v1/openapi.yaml"},
};

TEST_F(HttpFeaturesTest, OpenApiJsonDocumentsEveryRoute) {
  start(0);
  const auto res = client_->Get("/v1/openapi.json");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  const json doc = json::parse(res->body);
  EXPECT_EQ(doc.at("openapi").get<std::string>().substr(0, 3), "3.1");
  const json& paths = doc.at("paths");
  for (const Route& r : kRoutes) {
    ASSERT_TRUE(paths.contains(r.documented)) << r.documented;
    EXPECT_TRUE(paths.at(r.documented).contains(r.method)) << r.method << " " << r.documented;
    // ... and the route exists: whatever it answers, it is not httplib's "no route".
    httplib::Result probe = std::string(r.method) == "get"      ? client_->Get(r.probe)
                            : std::string(r.method) == "delete" ? client_->Delete(r.probe)
                                                                : client_->Post(r.probe, "{}", "application/json");
    ASSERT_TRUE(probe) << r.probe;
    if (probe->status == 404) {
      EXPECT_EQ(json::parse(probe->body).at("detail").get<std::string>().rfind("no route", 0), std::string::npos)
          << r.method << " " << r.probe;
    }
  }
  // Typed scalars survive the YAML -> JSON conversion.
  EXPECT_TRUE(doc.at("paths").at("/v1/jobs").at("get").at("parameters")[2].at("schema").at("maximum").is_number());
  // The job schemas it points at are served.
  EXPECT_EQ(client_->Get("/v1/schemas/wind_response.job.schema.json")->status, 200);
  EXPECT_EQ(client_->Get("/v1/schemas/wind_response.result.schema.json")->status, 200);
  expect_problem(client_->Get("/v1/schemas/nothing.json"), 404);
}

TEST_F(HttpFeaturesTest, CorsAnswersPreflightAndTagsReplyForTheConfiguredOriginOnly) {
  HttpServiceOptions options;
  options.cors_origin = "https://dash.example";
  options.token = "secret";
  start(0, options);
  const auto preflight = client_->Options("/v1/jobs", {{"Origin", "https://dash.example"},
                                                       {"Access-Control-Request-Method", "POST"}});
  ASSERT_TRUE(preflight);
  EXPECT_EQ(preflight->status, 204);  // before authentication
  EXPECT_EQ(preflight->get_header_value("Access-Control-Allow-Origin"), "https://dash.example");
  EXPECT_NE(preflight->get_header_value("Access-Control-Allow-Headers").find("Authorization"), std::string::npos);
  const auto tagged = client_->Get("/v1/health", {{"Origin", "https://dash.example"}});
  EXPECT_EQ(tagged->get_header_value("Access-Control-Allow-Origin"), "https://dash.example");
  const auto other = client_->Get("/v1/health", {{"Origin", "https://evil.example"}});
  EXPECT_FALSE(other->has_header("Access-Control-Allow-Origin"));
  // The request's own origin is never echoed.
  EXPECT_EQ(other->body.find("evil"), std::string::npos);
}

TEST_F(HttpFeaturesTest, NoCorsHeadersUnlessConfigured) {
  start(0);
  const auto res = client_->Get("/v1/health", {{"Origin", "https://dash.example"}});
  EXPECT_FALSE(res->has_header("Access-Control-Allow-Origin"));
}

TEST_F(HttpFeaturesTest, AmbiguousContentLengthIsRefused) {
  start(0);
  const std::string body = kImpulseJob;
  const std::string twice = raw_request("POST /v1/jobs HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                                        "Content-Length: " + std::to_string(body.size()) + "\r\nContent-Length: 5\r\n\r\n");
  EXPECT_EQ(twice.rfind("HTTP/1.1 400", 0), 0u) << twice;
  EXPECT_NE(twice.find("application/problem+json"), std::string::npos);
  const std::string signed_length = raw_request("POST /v1/jobs HTTP/1.1\r\nHost: x\r\nContent-Length: +12\r\n\r\n");
  EXPECT_EQ(signed_length.rfind("HTTP/1.1 400", 0), 0u) << signed_length;
  const std::string listed = raw_request("POST /v1/jobs HTTP/1.1\r\nHost: x\r\nContent-Length: 12, 12\r\n\r\n");
  EXPECT_EQ(listed.rfind("HTTP/1.1 400", 0), 0u) << listed;
  EXPECT_EQ(store_->queue_depth(), 0u);
  EXPECT_EQ(client_->Get("/v1/health")->status, 200);
}

TEST_F(HttpFeaturesTest, HeaderValuesAreNeverEchoed) {
  start(0);
  // A percent-encoded CRLF in a header value must not come back as a header of ours.
  const auto res = post_job(kImpulseJob, "", {{"Idempotency-Key", "a%0d%0aSet-Cookie:%20x=1"}});
  ASSERT_TRUE(res);
  EXPECT_FALSE(res->has_header("Set-Cookie"));
  for (const auto& [name, value] : res->headers) {
    EXPECT_EQ(value.find("Set-Cookie"), std::string::npos) << name;
    EXPECT_EQ(value.find('\r'), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace aeroresp::server

namespace aeroresp::server {
namespace {

TEST_F(HttpFeaturesTest, LargeResultsAreStreamedFromTheDatabaseUnchanged) {
  HttpServiceOptions options;
  options.stream_results_above_bytes = 0;  // stream everything
  start(1, options);
  const auto posted = post_job(kImpulseJob, "?wait=30");
  const std::string id = json::parse(posted->body).at("id");
  const auto streamed = client_->Get(("/v1/jobs/" + id + "/result").c_str());
  ASSERT_TRUE(streamed);
  EXPECT_EQ(streamed->status, 200);
  EXPECT_EQ(streamed->body, *store_->result_text(id));
  EXPECT_EQ(json::parse(streamed->body).at("kind"), "impulse_response");
}

}  // namespace
}  // namespace aeroresp::server

namespace aeroresp::server {
namespace {

TEST_F(HttpFeaturesTest, DashboardLoadsWithoutTheTokenButDataNeedsIt) {
  HttpServiceOptions options;
  options.token = "secret";
  start(0, options);
  EXPECT_EQ(client_->Get("/")->status, 200);
  EXPECT_EQ(client_->Get("/dashboard/app.js")->status, 200);
  expect_problem(client_->Get("/v1/jobs"), 401);
  expect_problem(client_->Get("/v1/jobs/x/plots"), 401);
  expect_problem(client_->Get("/metrics"), 401);
  expect_problem(client_->Get("/v1/cache"), 401);
  // The contract is public: a client generator fetches it without credentials.
  EXPECT_EQ(client_->Get("/v1/openapi.json")->status, 200);
  EXPECT_EQ(client_->Get("/v1/openapi.yaml")->status, 200);
}

TEST_F(HttpFeaturesTest, AJobSentAsAnythingButJsonIsRefusedWith415) {
  start(0);
  for (const char* type : {"text/plain", "application/x-www-form-urlencoded", "application/jsonx"}) {
    const auto refused = client_->Post("/v1/jobs", kImpulseJob, type);
    expect_problem(refused, 415);
    const std::string problem_type = json::parse(refused->body).at("type");
    EXPECT_TRUE(problem_type.ends_with("/unsupported-media-type")) << type << ": " << problem_type;
  }
  for (const char* type : {"application/json", "application/json; charset=utf-8", "Application/JSON;charset=UTF-8"}) {
    EXPECT_EQ(client_->Post("/v1/jobs", kImpulseJob, type)->status, 202) << type;
  }
  EXPECT_EQ(store_->list(std::nullopt, std::nullopt, 100).size(), 3u);  // the refused ones were never queued
}

TEST_F(HttpFeaturesTest, AFlightTimeOutsideEveryBandIsAnInvalidValue422) {
  start(0);
  const auto refused = post_job(R"({"kind":"wind_response","vehicle":"saturn-c5-like","flight_times_s":[5000],)"
                                R"("wind":"profile-1-like"})");
  expect_problem(refused, 422);
  const json problem = json::parse(refused->body);
  EXPECT_NE(problem.at("type").get<std::string>().find("unknown-band"), std::string::npos);
  EXPECT_EQ(problem.at("pointer"), "/flight_times_s/0");
  // A negative time is out of the field's range: also 422 at the field, never a 404.
  const auto negative = post_job(R"({"kind":"wind_response","vehicle":"saturn-c5-like","flight_times_s":[-5],)"
                                 R"("wind":"profile-1-like"})");
  expect_problem(negative, 422);
  EXPECT_EQ(json::parse(negative->body).at("pointer"), "/flight_times_s/0");
}

TEST_F(HttpFeaturesTest, ResultAsCsvWhenAskedFor) {
  start(1);
  const std::string id = json::parse(post_job(kImpulseJob, "?wait=30")->body).at("id");
  const auto csv = client_->Get(("/v1/jobs/" + id + "/result").c_str(), {{"Accept", "text/csv"}});
  ASSERT_TRUE(csv);
  EXPECT_EQ(csv->status, 200) << csv->body;
  EXPECT_NE(csv->get_header_value("Content-Type").find("text/csv"), std::string::npos);
  EXPECT_NE(csv->body.find(','), std::string::npos);
  const auto plain = client_->Get(("/v1/jobs/" + id + "/result").c_str());
  EXPECT_EQ(json::parse(plain->body).at("kind"), "impulse_response");
}

}  // namespace
}  // namespace aeroresp::server
