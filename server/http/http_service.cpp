#include "server/http/http_service.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "api/outputs/catalog_listing.hpp"
#include "api/jobs/job_cost.hpp"
#include "api/jobs/job_kinds.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/outputs/json_writer.hpp"
#include "api/validation/problem.hpp"
#include "api/validation/problem_types.hpp"
#include "api/resources.hpp"
#include "api/validation/schema_validation.hpp"
#include "api/inputs/surface_catalog.hpp"
#include "api/validation/utf8_text.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "api/inputs/wind_json.hpp"
#include "server/http/http_exports.hpp"
#include "server/http/http_problem.hpp"
#include "server/http/http_server.hpp"
#include "server/http/openapi_document.hpp"

namespace aeroresp::server {
namespace {

// Every sample gets node="<this server's node>": several nodes behind one load
// balancer, scraped separately or summed, stay apart.
std::string with_node_label(const std::string& text, const std::string& node) {
  std::string label = "node=\"";
  for (const char c : node) {
    if (c == '\\' || c == '"') label += '\\';
    label += c;
  }
  label += '"';
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + at, end - at);
    if (line.empty() || line.front() == '#') {
      out.append(line);
    } else if (const std::size_t brace = line.find('{'); brace != std::string_view::npos && brace < line.find(' ')) {
      out.append(line.substr(0, brace + 1)).append(label);
      if (line[brace + 1] != '}') out += ',';
      out.append(line.substr(brace + 1));
    } else {
      const std::size_t space = line.find(' ');
      out.append(line.substr(0, space)).append("{").append(label).append("}").append(line.substr(space));
    }
    if (end < text.size()) out += '\n';
    at = end + 1;
  }
  return out;
}

using httplib::Request;
using httplib::Response;
using json = nlohmann::json;

constexpr const char* kJsonContentType = "application/json";
constexpr std::size_t kMaxIdempotencyKeyLength = 255;

// Stamped by the pre-routing handler; the logger runs on the same thread after the write.
thread_local std::chrono::steady_clock::time_point request_start{};

void send_json(Response& res, int status, const json& body) {
  res.status = status;
  res.set_content(api::dump_json(body), kJsonContentType);
}

[[noreturn]] void throw_unknown_job(const std::string& id) {
  api::throw_problem("unknown-job", "no job has the id '" + api::echo_text(id) + "'");
}

// Constant time in the length of `expected`, so the token cannot be guessed byte by byte.
bool same_secret(std::string_view given, std::string_view expected) {
  unsigned char diff = given.size() == expected.size() ? 0 : 1;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const unsigned char g = i < given.size() ? static_cast<unsigned char>(given[i]) : 0;
    diff |= static_cast<unsigned char>(g ^ static_cast<unsigned char>(expected[i]));
  }
  return diff == 0;
}

std::optional<double> parse_number(const std::string& text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<int> parse_int(const std::string& text) {
  int value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

bool is_known_kind(std::string_view kind) { return api::find_job_kind(kind) != nullptr; }

std::string known_kinds_text() { return api::job_kind_names_text(); }

const char* reason_slug(int status) {
  switch (status) {
    case 400: return "bad-request";
    case 401: return "unauthorized";
    case 404: return "not-found";
    case 405: return "method-not-allowed";
    case 411: return "length-required";
    case 413: return "payload-too-large";
    case 414: return "uri-too-long";
    case 416: return "range-not-satisfiable";
    case 429: return "too-many-requests";
    case 503: return "service-unavailable";
    default: return status >= 500 ? "internal" : "http-error";
  }
}

// Static pages carry no data: the dashboard must load before the user has typed a token.
// The contract (/v1/openapi.json, /v1/openapi.yaml) is public too: a client generator must be able
// to fetch it, and it holds nothing a token protects.
bool is_public_path(const std::string& path) {
  return path == "/v1/health" || path == "/" || path.rfind("/dashboard/", 0) == 0 || path == "/v1/openapi.json" ||
         path == "/v1/openapi.yaml";
}

// "application/json", in any case, with or without parameters ("; charset=utf-8").
bool is_json_media_type(const std::string& value) {
  std::string type = value.substr(0, value.find(';'));
  const auto first = type.find_first_not_of(" \t");
  const auto last = type.find_last_not_of(" \t");
  type = first == std::string::npos ? std::string() : type.substr(first, last - first + 1);
  std::transform(type.begin(), type.end(), type.begin(), [](unsigned char c) { return std::tolower(c); });
  return type == "application/json";
}

// Content-Length as the RFC 9110 grammar has it: digits only. httplib would read "12, 12" or
// "-1" or a second header its own way; a proxy in front may read them another (smuggling).
bool valid_content_length(const Request& req) {
  if (req.get_header_value_count("Content-Length") > 1) return false;
  const std::string value = req.get_header_value("Content-Length");
  if (value.empty() || value.size() > 18) return false;
  return std::all_of(value.begin(), value.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool is_served_method(const std::string& method) {
  return method == "GET" || method == "HEAD" || method == "POST" || method == "DELETE" || method == "OPTIONS" ||
         method == "PUT" || method == "PATCH";
}

bool is_identity_encoding(const Request& req) {
  for (std::size_t i = 0; i < req.get_header_value_count("Content-Encoding"); ++i) {
    std::string value = req.get_header_value("Content-Encoding", i);
    for (char& c : value) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    value.erase(0, value.find_first_not_of(" \t"));
    value.erase(value.find_last_not_of(" \t") + 1);
    if (!value.empty() && value != "identity") return false;
  }
  return true;
}

// "Authorization: Bearer <token>", the scheme in any case (RFC 7235 §2.1), one or more spaces.
bool bearer_token_matches(std::string_view header, std::string_view token) {
  constexpr std::string_view kScheme = "bearer";
  if (header.size() <= kScheme.size()) return false;
  for (std::size_t i = 0; i < kScheme.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(header[i])) != kScheme[i]) return false;
  }
  std::size_t at = kScheme.size();
  if (header[at] != ' ') return false;
  while (at < header.size() && header[at] == ' ') ++at;
  return at < header.size() && same_secret(header.substr(at), token);
}

// The first part of the request that is not valid UTF-8 ("" when all are). Checked before
// anything else reads the request, so no message is ever built from such bytes.
std::string invalid_utf8_part(const Request& req) {
  if (!api::is_valid_utf8(req.target) || !api::is_valid_utf8(req.path)) return "path";
  for (const auto& [name, value] : req.params) {
    if (!api::is_valid_utf8(name) || !api::is_valid_utf8(value)) return "query";
  }
  for (const auto& [name, value] : req.headers) {
    if (!api::is_valid_utf8(name)) return "header names";
    if (!api::is_valid_utf8(value)) return "header '" + api::echo_text(name) + "'";
  }
  return "";
}

}  // namespace

// The envelope, the kind's schema, every range check of the kind and its cost, as `aeroresp run`
// makes them: a bad value is a 4xx here and never a failed job.
api::JobEstimate validate_job(const json& job, const api::JobLimits& limits) { return api::validate_job(job, limits); }

json HttpService::job_json(const JobRecord& job) const {
  json object = job.to_json();
  if (job.status == "running") {
    if (std::optional<std::string> why = pool_.waiting_for_storage(job.id)) {
      object["waiting"] = {{"reason", "storage-full"}, {"detail", std::move(*why)}};
    }
  }
  return object;
}

HttpService::HttpService(JobStore& store, WorkerPool& pool, HttpServiceOptions options)
    : store_(store), pool_(pool), options_(std::move(options)) {}


void HttpService::add_cors_headers(const Request& req, Response& res) const {
  if (!options_.cors_origin) return;
  const std::string origin = req.get_header_value("Origin");
  if (*options_.cors_origin == "*") {
    res.set_header("Access-Control-Allow-Origin", "*");
  } else if (origin == *options_.cors_origin) {
    res.set_header("Access-Control-Allow-Origin", *options_.cors_origin);  // ours, never the request's
    res.set_header("Vary", "Origin");
  } else {
    return;
  }
  res.set_header("Access-Control-Expose-Headers", "Location, Retry-After");
}

httplib::Server::HandlerResponse HttpService::pre_route(const Request& req, Response& res) const {
  request_start = std::chrono::steady_clock::now();
  add_cors_headers(req, res);
  // Every refusal here comes before the body is read: the connection ends after it, so unread
  // body bytes are never parsed as a next request.
  const auto refuse = [&res](const api::Problem& problem) {
    HttpServer::close_connection_after_response();
    send_problem(res, problem);
    return httplib::Server::HandlerResponse::Handled;
  };
  if (!is_served_method(req.method)) {
    // httplib also parses CONNECT, TRACE and PRI (whose body it would read to the end of input).
    return refuse(api::make_problem("not-implemented",
                                    "the method is not one this server implements (GET, HEAD, POST, DELETE, OPTIONS)"));
  }
  if (const std::string part = invalid_utf8_part(req); !part.empty()) {
    return refuse(api::make_problem("invalid-utf8",
                                    "the request's " + part + " is not valid UTF-8"));
  }
  if (req.has_header("Content-Length") && !valid_content_length(req)) {
    return refuse(api::make_problem("bad-request",
                                    "the request has several or malformed Content-Length headers"));
  }
  if (req.has_header("Transfer-Encoding")) {
    return refuse(api::make_problem("length-required",
                                    "chunked request bodies are not accepted; send Content-Length"));
  }
  if (req.has_header("Content-Length") &&
      std::stoull(req.get_header_value("Content-Length")) > options_.max_body_bytes) {
    // Refused from the header: httplib would first read (skip) the whole announced body.
    return refuse(api::make_problem("payload-too-large",
                                    "the request body is larger than " + std::to_string(options_.max_body_bytes) +
                                        " bytes"));
  }
  if (!is_identity_encoding(req)) {
    // httplib would inflate gzip/deflate/br bodies with no bound on the inflated size.
    return refuse(api::make_problem("unsupported-content-encoding",
                                    "request bodies must not be compressed (Content-Encoding: identity or none)"));
  }
  if (req.method == "OPTIONS") {
    // CORS preflight: answered before authentication (browsers send no credentials on it).
    if (options_.cors_origin) {
      res.set_header("Access-Control-Allow-Methods", "GET, POST, DELETE, OPTIONS");
      res.set_header("Access-Control-Allow-Headers", "Authorization, Content-Type, Idempotency-Key, Accept");
      res.set_header("Access-Control-Max-Age", "600");
    }
    res.status = 204;
    return httplib::Server::HandlerResponse::Handled;
  }
  if (options_.token && !is_public_path(req.path) && !(options_.metrics_public && req.path == "/metrics")) {
    if (!bearer_token_matches(req.get_header_value("Authorization"), *options_.token)) {
      res.set_header("WWW-Authenticate", "Bearer");
      return refuse(api::make_problem("unauthorized",
                                      "this route needs the header 'Authorization: Bearer <token>'"));
    }
  }
  if ((req.method == "POST" || req.method == "PUT" || req.method == "PATCH") && !req.has_header("Content-Length")) {
    return refuse(api::make_problem("length-required",
                                    "a request body needs a Content-Length header"));
  }
  return httplib::Server::HandlerResponse::Unhandled;
}

namespace {

// GET <path>: {"<plural>": names}; GET <path>/{name}: the catalog's document, or a 404 problem
// "unknown-<noun>".
// GET <path>: {"<plural>": [names], "entries": [{name, description, key_figures}]} (the names
// alone as before, and each entry's one line and figures); GET <path>/{name}: the document.
void install_catalog_routes(HttpServer& server, const std::string& path, const std::string& plural,
                            const std::string& noun, std::vector<std::string> (*names)(),
                            const json* (*document_of)(std::string_view), json (*entry_of)(const json&)) {
  server.Get(path, guarded([plural, names, document_of, entry_of](const Request&, Response& res) {
               const std::vector<std::string> listed = names();
               json entries = json::array();
               for (const std::string& name : listed) {
                 const json* document = document_of(name);
                 if (document != nullptr) entries.push_back(entry_of(*document));
               }
               send_json(res, 200, json{{plural, listed}, {"entries", std::move(entries)}});
             }));
  server.Get(path + "/([^/]+)", guarded([noun, document_of](const Request& req, Response& res) {
               const std::string name = req.matches[1];
               const json* document = document_of(name);
               if (document == nullptr) {
                 api::throw_problem("unknown-" + noun,
                                    "no catalog " + noun + " is named '" + api::echo_text(name) + "'");
               }
               send_json(res, 200, *document);
             }));
}

// The schemas and the OpenAPI document, as embedded in the binary.
void install_document_routes(HttpServer& server) {
  server.Get(R"(/v1/schemas/([A-Za-z0-9_.-]+\.json))", guarded([](const Request& req, Response& res) {
               const std::string name = req.matches[1];
               const std::optional<std::string_view> text = api::resource("schemas/" + name);
               if (!text) {
                 api::throw_problem("unknown-schema", "no schema is named '" + name + "'");
               }
               res.status = 200;
               res.set_content(std::string(*text), "application/schema+json");
             }));
  server.Get("/v1/openapi.json", guarded([](const Request&, Response& res) {
               try {
                 send_json(res, 200, openapi_document());
               } catch (const std::runtime_error& e) {
                 api::throw_internal_error(e.what());
               }
             }));
  server.Get("/v1/openapi.yaml", guarded([](const Request&, Response& res) {
               const std::optional<std::string_view> text = api::resource("api/openapi.yaml");
               if (!text) {
                 api::throw_problem("internal",
                                    "the OpenAPI document is not embedded in this build");
               }
               res.status = 200;
               res.set_content(std::string(*text), "application/yaml");
             }));
}

}  // namespace

void HttpService::install(HttpServer& server) {
  server.set_payload_max_length(options_.max_body_bytes);
  server.set_pre_routing_handler(
      [this](const Request& req, Response& res) { return pre_route(req, res); });
  install_error_handling(server);
  install_request_log(server);
  install_job_routes(server);
  install_document_routes(server);
  install_catalog_routes(server, "/v1/vehicles", "vehicles", "vehicle", api::catalog_vehicle_names,
                         api::catalog_vehicle_document, api::vehicle_catalog_entry);
  install_catalog_routes(server, "/v1/surfaces", "surfaces", "surface", api::surface_catalog_names,
                         api::surface_catalog_document, api::surface_catalog_entry);
  install_catalog_routes(server, "/v1/winds", "winds", "wind", api::catalog_wind_names,
                         api::catalog_wind_document, api::wind_catalog_entry);
  install_export_routes(server, store_);
}

void HttpService::install_error_handling(HttpServer& server) {
  // httplib's own errors (no route, body too large, bad request) and routes that set a status
  // without a body become problems; a route's own problem is left as it is.
  const std::size_t max_body = options_.max_body_bytes;
  server.set_error_handler(httplib::Server::HandlerWithResponse(
      [max_body](const Request& req, Response& res) {
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
    std::string detail;
    if (res.status == 404) {
      detail = "no route for " + api::echo_text(req.method, 16) + " " + api::echo_text(req.path, 200);
    } else if (res.status == 413) {
      detail = "the request body is larger than " + std::to_string(max_body) + " bytes";
    } else {
      detail = "the request could not be served (HTTP " + std::to_string(res.status) + ")";
    }
    send_problem(res, api::make_problem(reason_slug(res.status), detail));
    return httplib::Server::HandlerResponse::Handled;
  }));

  // An exception no route turned into a problem is our fault: the client learns that much, the
  // log learns what it was (a library's text never reaches a client).
  server.set_exception_handler([](const Request& req, Response& res, std::exception_ptr ep) {
    std::string what = "unknown exception";
    try {
      if (ep) std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    res.headers.clear();
    send_internal_error(req, res, what);
  });
}

void HttpService::install_request_log(HttpServer& server) {
  if (options_.on_request || options_.metrics != nullptr) {
    auto on_request = options_.on_request;
    Metrics* metrics = options_.metrics;
    server.set_logger([on_request, metrics](const Request& req, const Response& res) {
      if (metrics != nullptr) metrics->record_request(req.method, req.path, res.status);
      if (!on_request) return;
      double ms = -1.0;
      if (request_start != std::chrono::steady_clock::time_point{}) {
        ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() -
                                                       request_start)
                 .count();
      }
      request_start = {};
      on_request(req, res, ms);
    });
  }
}

void HttpService::install_job_routes(HttpServer& server) {
  server.Get("/v1/health", guarded([this](const Request& req, Response& res) {
               health(req, res);
             }));
  server.Post("/v1/jobs", guarded([this](const Request& req, Response& res) {
                submit_job(req, res);
              }));
  server.Get("/v1/jobs", guarded([this](const Request& req, Response& res) {
               list_jobs(req, res);
             }));
  server.Get(R"(/v1/jobs/([A-Za-z0-9_.-]+))",
             guarded([this](const Request& req, Response& res) { get_job(req, res); }));
  server.Get(R"(/v1/jobs/([A-Za-z0-9_.-]+)/result)",
             guarded([this](const Request& req, Response& res) { get_result(req, res); }));
  server.Get(R"(/v1/jobs/([A-Za-z0-9_.-]+)/events)",
             guarded([this](const Request& req, Response& res) { job_events(req, res); }));
  server.Delete(R"(/v1/jobs/([A-Za-z0-9_.-]+))",
                guarded([this](const Request& req, Response& res) { cancel_job(req, res); }));
  server.Get("/v1/cache", guarded([this](const Request& req, Response& res) { get_cache(req, res); }));
  server.Delete("/v1/cache", guarded([this](const Request& req, Response& res) { clear_cache(req, res); }));
  server.Get("/metrics", guarded([this](const Request& req, Response& res) { metrics(req, res); }));
}

void HttpService::health(const Request&, Response& res) {
  // Answers even when the store does not: the store's state is part of the answer.
  const StoreHealth store = store_.health();
  json body{{"status", store.reachable ? "ok" : "degraded"},
            {"workers", pool_.size()},
            {"node", store_.node()},
            {"store", {{"backend", store.backend}, {"reachable", store.reachable}, {"detail", store.detail}}}};
  body["queue_depth"] = nullptr;
  if (store.reachable) {
    try {
      body["queue_depth"] = store_.queue_depth();
    } catch (const std::exception&) {
      body["status"] = "degraded";
      body["store"]["reachable"] = false;
    }
  }
  // What keeps the service from doing its work although it answers, each with its reason.
  json reasons = json::array();
  if (!store.reachable) reasons.push_back({{"reason", "store-unavailable"}, {"detail", "the job store does not answer"}});
  if (!store.degraded_reason.empty()) {
    reasons.push_back({{"reason", store.degraded_reason}, {"detail", store.degraded_detail}});
  }
  if (const std::string full = pool_.storage_full(); !full.empty()) {
    reasons.push_back({{"reason", "storage-full"}, {"detail", full}});
  }
  json stuck = json::array();
  for (const StuckWorker& w : pool_.stuck_workers()) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.1f", w.silent_s);
    stuck.push_back({{"job", w.job_id}, {"attempt", w.attempt}, {"silent_s", w.silent_s}, {"why", w.why}});
    reasons.push_back({{"reason", "worker-unresponsive"},
                       {"detail", "the worker running job " + w.job_id + " has shown " + w.why + " for " + seconds +
                                      " s; it is killed and the job re-queued at --worker-silence-s"}});
  }
  body["stuck_workers"] = std::move(stuck);
  if (!reasons.empty()) body["status"] = "degraded";
  body["reasons"] = std::move(reasons);
  // 200 either way: the process is alive and serves what needs no store; a probe that restarted
  // nodes while their database restarts would turn a queue outage into a service outage.
  send_json(res, 200, body);
}

// submit_job's steps, in its order: the request's framing (media type, ?wait=, Idempotency-Key),
// the job read and checked, queued (as shard jobs when it splits), the long poll, the reply.
namespace {

// A job is JSON: a body sent as something else (text/plain, a form) is refused, not guessed at.
// No Content-Type at all is read as JSON (RFC 9110 lets the recipient decide).
void check_job_media_type(const Request& req) {
  if (req.has_header("Content-Type") && !is_json_media_type(req.get_header_value("Content-Type"))) {
    api::throw_problem("unsupported-media-type",
                       "a job is sent as 'Content-Type: application/json'; got '" +
                           api::echo_text(req.get_header_value("Content-Type"), 100) + "'");
  }
}

// ?wait=S in seconds, 0..max_wait_s; 0 when absent.
double wait_seconds(const Request& req, double max_wait_s) {
  if (!req.has_param("wait")) return 0.0;
  const std::optional<double> wait = parse_number(req.get_param_value("wait"));
  if (!wait || *wait < 0.0 || *wait > max_wait_s) {
    api::throw_problem("bad-request",
                       "query parameter 'wait' must be a number of seconds in 0.." +
                           std::to_string(static_cast<int>(max_wait_s)));
  }
  return *wait;
}

std::optional<std::string> idempotency_key_of(const Request& req) {
  if (!req.has_header("Idempotency-Key")) return std::nullopt;
  std::string key = req.get_header_value("Idempotency-Key");
  if (key.empty() || key.size() > kMaxIdempotencyKeyLength) {
    api::throw_problem("bad-request",
                       "the Idempotency-Key header must have 1 to " +
                           std::to_string(kMaxIdempotencyKeyLength) + " characters");
  }
  return key;
}

}  // namespace

JobStore::SubmitOutcome HttpService::queue_job(const json& job, const api::JobEstimate& estimate,
                                               const std::optional<std::string>& key, Response& res) {
  const std::string kind = job.at("kind").get<std::string>();
  // The queue limit is checked in the insert's transaction: 16 clients racing for the last
  // places cannot take the queue past it (a burst once got 52 admitted under --max-queue 50).
  const std::vector<json> shards = api::shard_jobs(job, estimate.shard_units, options_.shard_units);
  // Every shard is a queued job: an ensemble of more shards than the queue holds could never be
  // queued, so a 429 would send its client back for ever.
  if (!shards.empty() && shards.size() >= options_.max_queued_jobs) {
    api::throw_problem("job-too-large",
                       "this job splits into " + std::to_string(shards.size()) + " shard jobs of " +
                           std::to_string(options_.shard_units) + " units (--shard-profiles), and the queue holds " +
                           std::to_string(options_.max_queued_jobs) +
                           " jobs at most (--max-queue): it could never be queued; submit fewer profiles",
                       "/winds");
  }
  JobStore::SubmitOutcome outcome =
      shards.empty() ? store_.submit(kind, job, 0, key, options_.max_queued_jobs)
                     : store_.submit_sharded(kind, job, shards, 0, key, options_.max_queued_jobs);
  if (outcome.queue_full) {
    res.set_header("Retry-After", "5");
    api::throw_problem("queue-full",
                       "the queue holds " + std::to_string(options_.max_queued_jobs) +
                           " jobs, its limit; retry later");
  }
  if (outcome.conflict) {
    api::throw_problem("idempotency-conflict",
                       "the Idempotency-Key was already used for a different job (" +
                           outcome.job.id + ")");
  }
  if (outcome.created) pool_.notify(shards.empty() ? 1 : shards.size());
  return outcome;
}

void HttpService::long_poll(JobRecord& record, double wait_s) {
  // A long poll holds this thread: a bounded number wait, the rest answer now (as wait=0).
  if (wait_s <= 0.0 || is_finished_status(record.status)) return;
  if (open_waits_.fetch_add(1) >= options_.max_waits) {
    open_waits_.fetch_sub(1);
    return;
  }
  struct WaitSlot {
    std::atomic<int>& count;
    ~WaitSlot() { count.fetch_sub(1); }
  } slot{open_waits_};
  const auto deadline =
      std::chrono::steady_clock::now() +
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(wait_s));
  std::optional<JobRecord> latest = pool_.wait_for_end(record.id, deadline);
  if (latest) record = std::move(*latest);
}

void HttpService::submit_job(const Request& req, Response& res) {
  check_job_media_type(req);
  const double wait_s = wait_seconds(req, options_.max_wait_s);
  const std::optional<std::string> key = idempotency_key_of(req);

  const json job = api::parse_job_text(req.body);
  // The job is read once here: the estimate's reading also says into how many units it splits.
  const api::JobEstimate estimate = server::validate_job(job, options_.job_limits);
  JobStore::SubmitOutcome outcome = queue_job(job, estimate, key, res);

  JobRecord record = std::move(outcome.job);
  long_poll(record, wait_s);
  // Acknowledged only once on disk; a job that ended meanwhile was flushed with its end, so the
  // submit of a ?wait= round trip usually costs no flush of its own (group commit).
  store_.make_durable(outcome.commit_position);
  res.set_header("Location", "/v1/jobs/" + record.id);
  const bool finished = is_finished_status(record.status);
  send_json(res, finished || !outcome.created ? 200 : 202, job_json(record));
}

void HttpService::job_events(const Request& req, Response& res) {
  const std::string id = req.matches[1];
  std::optional<JobRecord> first = store_.get(id, false);
  if (!first) throw_unknown_job(id);
  // Each open stream holds one of the server's threads for its life: admit a bounded number.
  if (open_streams_->fetch_add(1) >= options_.max_event_streams) {
    open_streams_->fetch_sub(1);
    res.set_header("Retry-After", "2");
    api::throw_problem("too-many-streams",
                       "at most " + std::to_string(options_.max_event_streams) +
                           " progress streams may be open at once; poll GET /v1/jobs/{id} or retry");
  }
  res.set_header("Cache-Control", "no-store");
  res.set_header("X-Accel-Buffering", "no");  // nginx: pass events through unbuffered
  const auto opened = std::chrono::steady_clock::now();
  auto streams = open_streams_;
  // The provider runs on this request's thread after the handler returns; it owns what it uses.
  struct StreamState {
    std::string last;
    std::uint64_t seen = 0;
    bool done = false;
  };
  auto state = std::make_shared<StreamState>();
  res.set_chunked_content_provider(
      "text/event-stream",
      [this, id, state, opened](std::size_t, httplib::DataSink& sink) {
        if (state->done) {
          sink.done();
          return true;
        }
        const auto keepalive_at = std::chrono::steady_clock::now() + options_.event_keepalive;
        while (true) {
          const std::uint64_t seen = pool_.changes();
          std::optional<JobRecord> job = store_.get(id, false);
          if (!job) {
            sink.done();
            return true;
          }
          const json object = job_json(*job);
          const std::string text = api::dump_json(object);
          if (text != state->last) {
            state->last = text;
            const bool finished = is_finished_status(job->status);
            const std::string event = std::string("event: ") + (finished ? "end" : "status") + "\ndata: " + text + "\n\n";
            if (!sink.write(event.data(), event.size())) return false;
            if (finished) state->done = true;
            return true;
          }
          const auto now = std::chrono::steady_clock::now();
          if (now - opened > options_.max_event_stream_duration) {
            sink.done();  // the client reconnects if it still cares
            return true;
          }
          if (pool_.waiters_released()) {
            sink.done();  // shutting down
            return true;
          }
          if (now >= keepalive_at) {
            static const std::string comment = ": keep-alive\n\n";
            return sink.write(comment.data(), comment.size());
          }
          if (sink.is_writable && !sink.is_writable()) return false;  // client went away
          pool_.wait_for_change(seen, std::min(keepalive_at, now + std::chrono::milliseconds(500)));
        }
      },
      [streams](bool) { streams->fetch_sub(1); });
}

void HttpService::get_cache(const Request& req, Response& res) {
  if (options_.cache == nullptr) {
    api::throw_problem("no-cache", "this server runs without a cache (--cache-mb 0)");
  }
  int limit = 100;
  if (req.has_param("limit")) {
    const std::optional<int> value = parse_int(req.get_param_value("limit"));
    if (!value || *value < 0 || *value > 1000) {
      api::throw_problem("bad-request", "query parameter 'limit' must be an integer in 0..1000");
    }
    limit = *value;
  }
  const ResultCacheStats stats = options_.cache->stats();
  json entries = json::array();
  for (const ResultCacheEntry& e : options_.cache->entries(limit)) {
    entries.push_back({{"key", e.key}, {"kind", e.kind}, {"bytes", e.size}, {"hits", e.hits},
                       {"created_at", e.created_at}, {"last_used_ms", e.last_used_ms}});
  }
  send_json(res, 200,
            json{{"entries", stats.entries}, {"bytes", stats.bytes}, {"limit_bytes", stats.limit_bytes},
                 {"hits", stats.hits}, {"misses", stats.misses}, {"stores", stats.stores},
                 {"evictions", stats.evictions}, {"recent", std::move(entries)}});
}

void HttpService::clear_cache(const Request&, Response& res) {
  if (options_.cache == nullptr) {
    api::throw_problem("no-cache", "this server runs without a cache (--cache-mb 0)");
  }
  const std::int64_t removed = options_.cache->clear();
  send_json(res, 200, json{{"removed", removed}});
}

void HttpService::metrics(const Request&, Response& res) {
  if (options_.metrics == nullptr) {
    api::throw_problem("not-found", "metrics are not enabled on this server");
  }
  MetricsGauges g;
  g.jobs_by_kind_and_status = store_.count_by_kind_and_status();
  g.queue_depth = store_.queue_depth();
  g.workers = pool_.size();
  g.workers_busy = pool_.busy();
  g.event_streams = open_streams_->load();
  if (options_.cache != nullptr) {
    const ResultCacheStats c = options_.cache->stats();
    g.cache_enabled = true;
    g.cache_entries = c.entries;
    g.cache_bytes = c.bytes;
    g.cache_limit_bytes = c.limit_bytes;
    g.cache_memory_bytes = c.memory_bytes;
    g.cache_hits = c.hits;
    g.cache_misses = c.misses;
    g.cache_evictions = c.evictions;
  }
  std::string text = options_.metrics->render(g);
  const StoreHealth store = store_.health();
  text += "# HELP aeroresp_store_reachable Whether the job store answered (1) or not (0).\n"
          "# TYPE aeroresp_store_reachable gauge\n"
          "aeroresp_store_reachable{backend=\"" + store.backend + "\"} " + (store.reachable ? "1" : "0") + "\n";
  res.status = 200;
  res.set_content(with_node_label(text, store_.node()), "text/plain; version=0.0.4; charset=utf-8");
}

void HttpService::get_job(const Request& req, Response& res) {
  const std::string id = req.matches[1];
  const std::optional<JobRecord> job = store_.get(id, false);
  if (!job) throw_unknown_job(id);
  send_json(res, 200, job_json(*job));
}

void HttpService::get_result(const Request& req, Response& res) {
  const std::string id = req.matches[1];
  const std::optional<JobRecord> job = store_.get(id, false);
  if (!job) throw_unknown_job(id);
  if (job->status == "succeeded" && req.get_header_value("Accept").find("text/csv") != std::string::npos) {
    if (send_csv_for_accept(req, res, store_, id)) return;
  }
  if (job->status == "succeeded") {
    // Large results go out in pieces read from the database as the client takes them.
    const std::optional<std::size_t> size = store_.result_size(id);
    if (size && *size > options_.stream_results_above_bytes) {
      std::shared_ptr<ResultReader> reader = store_.open_result(id);
      if (reader) {
        res.status = 200;
        res.set_content_provider(
            reader->size(), kJsonContentType,
            [reader](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
              std::string chunk(std::min<std::size_t>(length, 256u << 10), '\0');
              if (!reader->read(offset, chunk.data(), chunk.size())) return false;
              return sink.write(chunk.data(), chunk.size());
            });
        return;
      }
    }
    std::optional<std::string> text = store_.result_text(id);
    if (!text) {
      api::throw_problem("internal",
                         "job '" + id + "' succeeded but has no stored result");
    }
    res.status = 200;
    res.set_content(std::move(*text), kJsonContentType);
    return;
  }
  if (job->status == "failed" && job->error && job->error->is_object()) {
    const json& problem = *job->error;
    const int status = problem.value("status", 500);
    res.status = status >= 400 && status <= 599 ? status : 500;
    res.set_content(api::dump_json(problem), kProblemContentType);
    return;
  }
  if (job->status == "cancelled") {
    api::throw_problem("job-cancelled",
                       "job '" + id + "' was cancelled and has no result");
  }
  api::throw_problem("job-not-finished",
                     "job '" + id + "' is " + job->status + "; its result is not ready");
}

void HttpService::cancel_job(const Request& req, Response& res) {
  const std::string id = req.matches[1];
  const std::optional<JobRecord> job = store_.cancel(id);
  if (!job) throw_unknown_job(id);
  send_json(res, 200, job_json(*job));
}

void HttpService::list_jobs(const Request& req, Response& res) {
  std::optional<std::string> status, kind;
  int limit = 100;
  if (req.has_param("status")) {
    status = req.get_param_value("status");
    static const std::vector<std::string> kStatuses = {"queued", "running", "succeeded",
                                                       "failed", "cancelled"};
    if (std::find(kStatuses.begin(), kStatuses.end(), *status) == kStatuses.end()) {
      api::throw_problem("bad-request",
                         "query parameter 'status' must be one of queued, running, succeeded, "
                         "failed, cancelled; got '" + api::echo_text(*status) + "'");
    }
  }
  if (req.has_param("kind")) {
    kind = req.get_param_value("kind");
    if (!is_known_kind(*kind)) {
      api::throw_problem("bad-request",
                         "query parameter 'kind' must be one of " + known_kinds_text() +
                             "; got '" + api::echo_text(*kind) + "'");
    }
  }
  if (req.has_param("limit")) {
    const std::optional<int> value = parse_int(req.get_param_value("limit"));
    if (!value || *value < 1 || *value > 1000) {
      api::throw_problem("bad-request",
                         "query parameter 'limit' must be an integer in 1..1000");
    }
    limit = *value;
  }
  // The top-level jobs, or one parent's shards; `before` pages on from the last job of a page.
  std::optional<std::string> parent, before;
  for (const auto& [name, value] : {std::pair<const char*, std::optional<std::string>*>{"parent", &parent},
                                    {"before", &before}}) {
    if (!req.has_param(name)) continue;
    *value = req.get_param_value(name);
    if (!store_.get(**value, false)) {
      api::throw_problem("unknown-job",
                         std::string("query parameter '") + name + "': no job has the id '" + api::echo_text(**value) + "'");
    }
  }
  json jobs = json::array();
  for (const JobRecord& job : store_.list(status, kind, limit, parent, before)) jobs.push_back(job_json(job));
  send_json(res, 200, json{{"jobs", std::move(jobs)}});
}

}  // namespace aeroresp::server
