#include "server/http/metrics.hpp"

#include <sstream>
#include <vector>

#include "api/validation/utf8_text.hpp"

namespace aeroresp::server {
namespace {

std::vector<std::string_view> segments(std::string_view path) {
  std::vector<std::string_view> out;
  std::size_t at = 0;
  while (at < path.size()) {
    if (path[at] == '/') {
      ++at;
      continue;
    }
    const std::size_t end = path.find('/', at);
    out.push_back(path.substr(at, end == std::string_view::npos ? std::string_view::npos : end - at));
    if (end == std::string_view::npos) break;
    at = end;
  }
  return out;
}

// Label values are our own route and method strings, kinds and statuses from the store; made
// valid UTF-8 without control characters and escaped as the format requires anyway.
std::string escape_label(std::string_view raw) {
  const std::string value = api::echo_text(raw, 128);
  std::string out;
  for (const char c : value) {
    if (c == '\\' || c == '"') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

}  // namespace

std::string route_label(std::string_view method, std::string_view path) {
  const auto s = segments(path);
  if (s.empty()) return "/";
  if (s[0] == "metrics" && s.size() == 1) return "/metrics";
  if (s[0] == "dashboard") return "/dashboard/{file}";
  if (s[0] != "v1") return "other";
  if (s.size() == 2) {
    static const char* const fixed[] = {"health", "jobs", "vehicles", "winds", "surfaces", "cache",
                                        "openapi.json", "openapi.yaml"};
    for (const char* f : fixed) {
      if (s[1] == f) return "/v1/" + std::string(f);
    }
    return "other";
  }
  if (s[1] == "jobs") {
    if (s.size() == 3) return "/v1/jobs/{id}";
    if (s.size() == 4 && (s[3] == "result" || s[3] == "events" || s[3] == "plots" || s[3] == "result.csv")) {
      return "/v1/jobs/{id}/" + std::string(s[3]);
    }
    if (s.size() == 5 && s[3] == "plots") return "/v1/jobs/{id}/plots/{name}";
    return "other";
  }
  if ((s[1] == "vehicles" || s[1] == "winds" || s[1] == "surfaces") && s.size() == 3) {
    return "/v1/" + std::string(s[1]) + "/{name}";
  }
  (void)method;
  return "other";
}

std::string method_label(std::string_view method) {
  static const char* const known[] = {"GET", "HEAD", "POST", "PUT", "DELETE", "OPTIONS", "PATCH"};
  for (const char* m : known) {
    if (method == m) return m;
  }
  return "other";
}

void Metrics::record_request(std::string_view method, std::string_view path, int status) {
  const std::string route = route_label(method, path);
  // Bounded like the routes: a status outside 100..599 (none is sent) would count as 0.
  const int code = status >= 100 && status <= 599 ? status : 0;
  std::lock_guard lock(mutex_);
  ++requests_[{route, method_label(method), code}];
}

void Metrics::record_job_end(std::string_view kind, std::string_view status, double duration_s) {
  std::lock_guard lock(mutex_);
  ++job_ends_[{std::string(kind), std::string(status)}];
  Histogram& h = durations_[std::string(kind)];
  for (std::size_t i = 0; i < kDurationBuckets.size(); ++i) {
    if (duration_s <= kDurationBuckets[i]) ++h.buckets[i];
  }
  ++h.count;
  h.sum += duration_s;
}

std::string Metrics::render(const MetricsGauges& g) const {
  std::ostringstream out;
  out.precision(12);
  out << "# HELP aeroresp_jobs Jobs in the store by kind and status.\n# TYPE aeroresp_jobs gauge\n";
  for (const auto& [key, n] : g.jobs_by_kind_and_status) {
    out << "aeroresp_jobs{kind=\"" << escape_label(key.first) << "\",status=\"" << escape_label(key.second)
        << "\"} " << n << "\n";
  }
  out << "# HELP aeroresp_queue_depth Jobs waiting for a worker.\n# TYPE aeroresp_queue_depth gauge\n"
      << "aeroresp_queue_depth " << g.queue_depth << "\n";
  out << "# HELP aeroresp_workers Worker threads.\n# TYPE aeroresp_workers gauge\n"
      << "aeroresp_workers " << g.workers << "\n";
  out << "# HELP aeroresp_workers_busy Workers running a job.\n# TYPE aeroresp_workers_busy gauge\n"
      << "aeroresp_workers_busy " << g.workers_busy << "\n";
  out << "# HELP aeroresp_event_streams Open progress streams.\n# TYPE aeroresp_event_streams gauge\n"
      << "aeroresp_event_streams " << g.event_streams << "\n";
  std::lock_guard lock(mutex_);
  out << "# HELP aeroresp_job_ends_total Jobs ended by this process, by kind and final status.\n"
      << "# TYPE aeroresp_job_ends_total counter\n";
  for (const auto& [key, n] : job_ends_) {
    out << "aeroresp_job_ends_total{kind=\"" << escape_label(key.first) << "\",status=\""
        << escape_label(key.second) << "\"} " << n << "\n";
  }
  out << "# HELP aeroresp_job_duration_seconds Time from claim to end of the jobs this process ran.\n"
      << "# TYPE aeroresp_job_duration_seconds histogram\n";
  for (const auto& [kind, h] : durations_) {
    const std::string k = escape_label(kind);
    for (std::size_t i = 0; i < kDurationBuckets.size(); ++i) {
      out << "aeroresp_job_duration_seconds_bucket{kind=\"" << k << "\",le=\"" << kDurationBuckets[i] << "\"} "
          << h.buckets[i] << "\n";
    }
    out << "aeroresp_job_duration_seconds_bucket{kind=\"" << k << "\",le=\"+Inf\"} " << h.count << "\n"
        << "aeroresp_job_duration_seconds_sum{kind=\"" << k << "\"} " << h.sum << "\n"
        << "aeroresp_job_duration_seconds_count{kind=\"" << k << "\"} " << h.count << "\n";
  }
  out << "# HELP aeroresp_http_requests_total HTTP requests by route, method and status.\n"
      << "# TYPE aeroresp_http_requests_total counter\n";
  for (const auto& [key, n] : requests_) {
    out << "aeroresp_http_requests_total{route=\"" << escape_label(std::get<0>(key)) << "\",method=\""
        << escape_label(std::get<1>(key)) << "\",code=\"" << std::get<2>(key) << "\"} " << n << "\n";
  }
  if (g.cache_enabled) {
    out << "# HELP aeroresp_cache_hits_total Cache lookups that found an entry (since start).\n"
        << "# TYPE aeroresp_cache_hits_total counter\naeroresp_cache_hits_total " << g.cache_hits << "\n"
        << "# HELP aeroresp_cache_misses_total Cache lookups that found none (since start).\n"
        << "# TYPE aeroresp_cache_misses_total counter\naeroresp_cache_misses_total " << g.cache_misses << "\n"
        << "# HELP aeroresp_cache_evictions_total Entries evicted by the size limit (since start).\n"
        << "# TYPE aeroresp_cache_evictions_total counter\naeroresp_cache_evictions_total " << g.cache_evictions
        << "\n"
        << "# HELP aeroresp_cache_entries Entries in the cache.\n# TYPE aeroresp_cache_entries gauge\n"
        << "aeroresp_cache_entries " << g.cache_entries << "\n"
        << "# HELP aeroresp_cache_bytes Bytes in the cache.\n# TYPE aeroresp_cache_bytes gauge\n"
        << "aeroresp_cache_bytes " << g.cache_bytes << "\n"
        << "# HELP aeroresp_cache_memory_bytes Bytes of cache entries held in the server's memory in front of the table (bounded).\n"
        << "# TYPE aeroresp_cache_memory_bytes gauge\naeroresp_cache_memory_bytes " << g.cache_memory_bytes << "\n"
        << "# HELP aeroresp_cache_limit_bytes The cache's size limit.\n# TYPE aeroresp_cache_limit_bytes gauge\n"
        << "aeroresp_cache_limit_bytes " << g.cache_limit_bytes << "\n";
  }
  return out.str();
}

}  // namespace aeroresp::server
