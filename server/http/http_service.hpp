#pragma once
// The HTTP routes of docs/design.md §3 over a JobStore and a WorkerPool, installed on a
// cpp-httplib server. Every error is an RFC 9457 problem (application/problem+json): from the
// routes, from httplib itself (404 no route, 413 body too large) and from an exception that
// escapes a handler (500; its text goes in the body's detail, never in a header).
//
// Request safety (docs/security.md): requests with invalid UTF-8 in the path, query or headers
// are refused (400), bodies above max_body_bytes (413, from the Content-Length, unread), a POST
// must say how long its body is (411 for chunked or missing Content-Length), compressed bodies
// are refused (415), and when a token is set every route but GET /v1/health, the dashboard (and
// /metrics with metrics_public) requires "Authorization: Bearer <token>" (401, the scheme in
// any case). Each of these refusals closes the connection (HttpServer).

#include <chrono>
#include <cstddef>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include "server/http/http_server.hpp"
#include "api/jobs/job_cost.hpp"
#include "server/store/job_store.hpp"
#include "server/http/metrics.hpp"
#include "server/store/result_cache.hpp"
#include "server/worker/worker_pool.hpp"

namespace aeroresp::server {

struct HttpServiceOptions {
  std::size_t max_body_bytes = 8u << 20;  // 8 MiB
  std::optional<std::string> token;       // bearer token; none = no authentication
  double max_wait_s = 60.0;               // upper bound of POST /v1/jobs?wait=S
  // POST /v1/jobs answers 429 (Retry-After) while this many jobs are queued.
  std::size_t max_queued_jobs = 100000;
  // A job whose estimate splits (api::JobEstimate::shard_units) into more than this many units is
  // queued as shard jobs and a parent that aggregates them; 0: never split.
  std::size_t shard_units = 100;
  // POST /v1/jobs refuses (422 "job-too-large") a job whose estimated work or result size is
  // beyond these (--max-job-cost, --max-result-mb; api/jobs/job_cost.hpp).
  api::JobLimits job_limits;
  // Open GET /v1/jobs/{id}/events streams at most (each holds an HTTP thread); more get 503
  // with Retry-After. Keep it well below the server's thread count.
  int max_event_streams = 4;
  // POST /v1/jobs?wait= long polls waiting at once (each holds an HTTP thread); beyond, the POST
  // answers at once with the job as it is, as wait=0 would.
  int max_waits = 16;
  std::chrono::milliseconds event_keepalive{15000};  // a comment line when nothing changed
  std::chrono::seconds max_event_stream_duration{600};
  // Access-Control-Allow-Origin for this origin (or "*"); none = no CORS headers.
  std::optional<std::string> cors_origin;
  // GET /v1/jobs/{id}/result streams results larger than this from the database in pieces.
  std::size_t stream_results_above_bytes = 1u << 20;
  CacheStore* cache = nullptr;  // GET/DELETE /v1/cache; 404 when null
  Metrics* metrics = nullptr;          // GET /metrics and request counting; 404 when null
  bool metrics_public = false;         // GET /metrics without the token (--metrics-public)
  // Called once per request after the reply is written, with the time from the start of routing
  // to the end of the write (-1 when the request never reached routing, e.g. a bad request line).
  std::function<void(const httplib::Request&, const httplib::Response&, double elapsed_ms)>
      on_request;
};

class HttpService {
 public:
  // The store and the pool must outlive the service and every server it is installed on.
  HttpService(JobStore& store, WorkerPool& pool, HttpServiceOptions options = {});

  // Registers the routes, the pre-routing checks, the error and exception handlers, the payload
  // limit and (when on_request is set) the logger on `server`. An HttpServer, whose connection
  // handling the refusals rely on to close connections whose body was not read.
  void install(HttpServer& server);

 private:
  // install's parts: httplib's errors and exceptions as problems, the request log and metrics,
  // the /v1/jobs, /v1/health, /v1/cache and /metrics routes.
  void install_error_handling(HttpServer& server);
  void install_request_log(HttpServer& server);
  void install_job_routes(HttpServer& server);
  void submit_job(const httplib::Request& req, httplib::Response& res);
  // submit_job's steps: the job queued (as shard jobs when it splits; 422, 429 and 409 refusals),
  // and the ?wait= long poll until it ends, within the bound on waits open at once.
  JobStore::SubmitOutcome queue_job(const nlohmann::json& job, const api::JobEstimate& estimate,
                                    const std::optional<std::string>& key, httplib::Response& res);
  void long_poll(JobRecord& record, double wait_s);
  void get_job(const httplib::Request& req, httplib::Response& res);
  void get_result(const httplib::Request& req, httplib::Response& res);
  void cancel_job(const httplib::Request& req, httplib::Response& res);
  void list_jobs(const httplib::Request& req, httplib::Response& res);
  void health(const httplib::Request& req, httplib::Response& res);
  void job_events(const httplib::Request& req, httplib::Response& res);
  void get_cache(const httplib::Request& req, httplib::Response& res);
  void clear_cache(const httplib::Request& req, httplib::Response& res);
  void metrics(const httplib::Request& req, httplib::Response& res);
  void add_cors_headers(const httplib::Request& req, httplib::Response& res) const;
  // The job object, with "waiting" when this node holds its result until the disk has space.
  nlohmann::json job_json(const JobRecord& job) const;
  httplib::Server::HandlerResponse pre_route(const httplib::Request& req,
                                             httplib::Response& res) const;

  JobStore& store_;
  WorkerPool& pool_;
  HttpServiceOptions options_;
  std::shared_ptr<std::atomic<int>> open_streams_ = std::make_shared<std::atomic<int>>(0);
  std::atomic<int> open_waits_{0};
};

// Checks a job before it is queued (api::validate_job): the envelope schema, a known kind, the
// kind's schema, every range check of the kind, and its cost against `limits`. Throws
// api::ProblemError (422 "invalid-value", "job-too-large", ...; 404 for unknown catalog names).
api::JobEstimate validate_job(const nlohmann::json& job, const api::JobLimits& limits = {});

}  // namespace aeroresp::server
