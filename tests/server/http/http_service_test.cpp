// The HTTP service over real HTTP on loopback: a SQLite file in a temporary directory, a worker
// pool, an httplib::Server on a free port and httplib::Client requests.

#include "server/http/http_service.hpp"

#include "tests/server/http/http_fixture.hpp"

namespace aeroresp::server {
namespace {

TEST_F(HttpServiceTest, HealthReportsQueueDepth) {
  start(2);
  const httplib::Result res = client_->Get("/v1/health");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  const json body = json::parse(res->body);
  EXPECT_EQ(body.at("status"), "ok");
  EXPECT_EQ(body.at("queue_depth"), 0);
}

TEST_F(HttpServiceTest, GrowthFunctionsJobRunsAndServesItsResult) {
  start(2);
  const httplib::Result res = post_job(kGrowthJob, "?wait=30");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  const json job = json::parse(res->body);
  EXPECT_EQ(job.at("status"), "succeeded") << res->body;
  EXPECT_EQ(job.at("kind"), "growth_functions");
  EXPECT_EQ(job.at("progress"), 1.0);
  EXPECT_TRUE(job.at("error").is_null());
  const std::string id = job.at("id");
  EXPECT_EQ(res->get_header_value("Location"), "/v1/jobs/" + id);

  const httplib::Result got = client_->Get(("/v1/jobs/" + id).c_str());
  ASSERT_TRUE(got);
  EXPECT_EQ(got->status, 200);
  EXPECT_EQ(json::parse(got->body).at("id"), id);

  const httplib::Result result = client_->Get(("/v1/jobs/" + id + "/result").c_str());
  ASSERT_TRUE(result);
  EXPECT_EQ(result->status, 200);
  EXPECT_EQ(result->get_header_value("Content-Type"), "application/json");
  EXPECT_TRUE(json::parse(result->body).contains("series"));
}

TEST_F(HttpServiceTest, UnknownJobIs404) {
  start(0);
  expect_problem(client_->Get("/v1/jobs/nope"), 404);
  expect_problem(client_->Get("/v1/jobs/nope/result"), 404);
  expect_problem(client_->Delete("/v1/jobs/nope"), 404);
  expect_problem(client_->Get("/v1/no-such-route"), 404);
}

TEST_F(HttpServiceTest, QueuedJobIsAcceptedAndItsResultIs409UntilCancelled) {
  start(0);
  const httplib::Result res = post_job(kGrowthJob);
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 202) << res->body;
  const json job = json::parse(res->body);
  EXPECT_EQ(job.at("status"), "queued");
  const std::string id = job.at("id");
  expect_problem(client_->Get(("/v1/jobs/" + id + "/result").c_str()), 409);

  const httplib::Result cancelled = client_->Delete(("/v1/jobs/" + id).c_str());
  ASSERT_TRUE(cancelled);
  EXPECT_EQ(cancelled->status, 200);
  EXPECT_EQ(json::parse(cancelled->body).at("status"), "cancelled");
  expect_problem(client_->Get(("/v1/jobs/" + id + "/result").c_str()), 409);
}

TEST_F(HttpServiceTest, MalformedJsonIs400) {
  start(0);
  expect_problem(post_job("{\"kind\": "), 400);
}

TEST_F(HttpServiceTest, SchemaViolationIs422WithPointer) {
  start(0);
  const httplib::Result res = post_job(
      R"({"kind":"growth_functions","vehicle":"saturn-c5-like","flight_time_s":70,)"
      R"("input":"step","t_end_s":0.1,"dt_s":-1})");
  expect_problem(res, 422);
  EXPECT_EQ(json::parse(res->body).at("pointer"), "/dt_s");
  EXPECT_EQ(store_->queue_depth(), 0u);
}

TEST_F(HttpServiceTest, UnknownKindIs422) {
  start(0);
  const httplib::Result res = post_job(R"({"kind":"teleport"})");
  expect_problem(res, 422);
  EXPECT_EQ(json::parse(res->body).at("pointer"), "/kind");
}

// The kind's checks run at submission (a bad job is refused, never queued to fail), so an unknown catalog vehicle is the
// POST's 404 (with the pointer), never a queued job that fails.
TEST_F(HttpServiceTest, UnknownVehicleIs404AtSubmissionWithPointer) {
  start(2);
  const httplib::Result res = post_job(
      R"({"kind":"growth_functions","vehicle":"no-such-vehicle","flight_time_s":70,)"
      R"("input":"step","t_end_s":0.1,"dt_s":0.001})",
      "?wait=30");
  expect_problem(res, 404);
  EXPECT_EQ(json::parse(res->body).at("pointer"), "/vehicle");
  EXPECT_EQ(store_->queue_depth(), 0u);
}

TEST_F(HttpServiceTest, IdempotencyKeyReplaysOrConflicts) {
  start(0);
  const httplib::Headers headers = {{"Idempotency-Key", "key-1"}};
  const httplib::Result first = post_job(kGrowthJob, "", headers);
  ASSERT_TRUE(first);
  ASSERT_EQ(first->status, 202);
  const httplib::Result again = post_job(kGrowthJob, "", headers);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 200);
  EXPECT_EQ(json::parse(again->body).at("id"), json::parse(first->body).at("id"));
  EXPECT_EQ(store_->queue_depth(), 1u);

  const httplib::Result other = post_job(
      R"({"kind":"growth_functions","vehicle":"saturn-c5-like","flight_time_s":70,)"
      R"("input":"step","t_end_s":0.2,"dt_s":0.001})",
      "", headers);
  expect_problem(other, 409);
}

TEST_F(HttpServiceTest, ListFiltersByStatusAndRejectsBadValues) {
  start(0);
  const std::string a = json::parse(post_job(kGrowthJob)->body).at("id");
  const std::string b = json::parse(post_job(kGrowthJob)->body).at("id");
  ASSERT_TRUE(client_->Delete(("/v1/jobs/" + a).c_str()));

  const httplib::Result queued = client_->Get("/v1/jobs?status=queued");
  ASSERT_TRUE(queued);
  ASSERT_EQ(queued->status, 200);
  const json jobs = json::parse(queued->body).at("jobs");
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_EQ(jobs[0].at("id"), b);

  const httplib::Result all = client_->Get("/v1/jobs?kind=growth_functions&limit=10");
  ASSERT_TRUE(all);
  EXPECT_EQ(json::parse(all->body).at("jobs").size(), 2u);

  expect_problem(client_->Get("/v1/jobs?status=sleeping"), 400);
  expect_problem(client_->Get("/v1/jobs?kind=teleport"), 400);
  expect_problem(client_->Get("/v1/jobs?limit=0"), 400);
  expect_problem(client_->Get("/v1/jobs?limit=ten"), 400);
  expect_problem(post_job(kGrowthJob, "?wait=61"), 400);
}

TEST_F(HttpServiceTest, CatalogRoutes) {
  start(0);
  const httplib::Result vehicles = client_->Get("/v1/vehicles");
  ASSERT_TRUE(vehicles);
  ASSERT_EQ(vehicles->status, 200);
  const json names = json::parse(vehicles->body).at("vehicles");
  EXPECT_NE(std::find(names.begin(), names.end(), "saturn-c5-like"), names.end());
  const httplib::Result vehicle = client_->Get("/v1/vehicles/saturn-c5-like");
  ASSERT_TRUE(vehicle);
  EXPECT_EQ(vehicle->status, 200);
  EXPECT_TRUE(json::parse(vehicle->body).is_object());
  expect_problem(client_->Get("/v1/vehicles/no-such-vehicle"), 404);

  const httplib::Result winds = client_->Get("/v1/winds");
  ASSERT_TRUE(winds);
  ASSERT_EQ(winds->status, 200);
  const json wind_names = json::parse(winds->body).at("winds");
  ASSERT_FALSE(wind_names.empty());
  const httplib::Result wind =
      client_->Get(("/v1/winds/" + wind_names[0].get<std::string>()).c_str());
  ASSERT_TRUE(wind);
  EXPECT_EQ(wind->status, 200);
  expect_problem(client_->Get("/v1/winds/no-such-wind"), 404);

  const httplib::Result openapi = client_->Get("/v1/openapi.yaml");
  ASSERT_TRUE(openapi);
  EXPECT_EQ(openapi->status, 200);
  EXPECT_NE(openapi->body.find("openapi"), std::string::npos);
}

TEST_F(HttpServiceTest, BodyTooLargeIs413) {
  HttpServiceOptions options;
  options.max_body_bytes = 1024;
  start(0, options);
  expect_problem(post_job(std::string(4096, ' ')), 413);
}

TEST_F(HttpServiceTest, ChunkedOrUnsizedPostIsRejected) {
  start(0);
  const std::string chunked = raw_request(
      "POST /v1/jobs HTTP/1.1\r\nHost: localhost\r\nContent-Type: application/json\r\n"
      "Transfer-Encoding: chunked\r\nConnection: close\r\n\r\n");
  EXPECT_EQ(chunked.rfind("HTTP/1.1 411", 0), 0u) << chunked;
  EXPECT_NE(chunked.find("application/problem+json"), std::string::npos);

  const std::string unsized = raw_request(
      "POST /v1/jobs HTTP/1.1\r\nHost: localhost\r\nContent-Type: application/json\r\n"
      "Connection: close\r\n\r\n");
  EXPECT_EQ(unsized.rfind("HTTP/1.1 411", 0), 0u) << unsized;
  EXPECT_EQ(store_->queue_depth(), 0u);
}

TEST_F(HttpServiceTest, TokenIsRequiredExceptForHealth) {
  HttpServiceOptions options;
  options.token = "s3cret";
  start(0, options);
  ASSERT_TRUE(client_->Get("/v1/health"));
  EXPECT_EQ(client_->Get("/v1/health")->status, 200);
  expect_problem(client_->Get("/v1/vehicles"), 401);
  expect_problem(post_job(kGrowthJob), 401);
  const httplib::Headers wrong = {{"Authorization", "Bearer s3cre"}};
  expect_problem(client_->Get("/v1/vehicles", wrong), 401);

  const httplib::Headers right = {{"Authorization", "Bearer s3cret"}};
  const httplib::Result vehicles = client_->Get("/v1/vehicles", right);
  ASSERT_TRUE(vehicles);
  EXPECT_EQ(vehicles->status, 200);
  const httplib::Result submitted = post_job(kGrowthJob, "", right);
  ASSERT_TRUE(submitted);
  EXPECT_EQ(submitted->status, 202);
}

TEST_F(HttpServiceTest, WaitReturnsTheQueuedJobAtTheDeadline) {
  start(0);
  const auto before = std::chrono::steady_clock::now();
  const httplib::Result res = post_job(kGrowthJob, "?wait=0.2");
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 202);
  EXPECT_EQ(json::parse(res->body).at("status"), "queued");
  EXPECT_GE(elapsed_s, 0.19);
  EXPECT_LT(elapsed_s, 2.0);
}

TEST_F(HttpServiceTest, EscapedExceptionIs500ProblemWithoutHeaders) {
  start(0, {}, [](httplib::Server& server) {
    server.Get("/boom", [](const httplib::Request&, httplib::Response& res) {
      res.set_header("X-Partial", "1");
      throw std::runtime_error("disk on fire\r\nX-Injected: yes");
    });
  });
  const httplib::Result res = client_->Get("/boom");
  expect_problem(res, 500);
  EXPECT_FALSE(res->has_header("X-Injected"));
  EXPECT_FALSE(res->has_header("X-Partial"));
  EXPECT_FALSE(res->has_header("EXCEPTION_WHAT"));
}

}  // namespace
}  // namespace aeroresp::server
