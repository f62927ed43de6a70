#pragma once
// Counters for GET /metrics in the Prometheus text exposition format (version 0.0.4): HTTP
// requests by route and status, job ends by kind and status with a duration histogram. Gauges
// that live elsewhere (jobs by status and kind, queue depth, cache) are passed in when the page
// is rendered, so they are read where they are kept.

#include <array>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <tuple>

namespace aeroresp::server {

// A bounded set of route labels: ids and names in paths become {id} / {name}; unknown paths are
// "other", so a scan of random URLs cannot grow the series without bound.
std::string route_label(std::string_view method, std::string_view path);

// The methods the server serves as themselves, anything else "other" (each new
// method string made a new series forever).
std::string method_label(std::string_view method);

struct MetricsGauges {
  std::map<std::pair<std::string, std::string>, std::size_t> jobs_by_kind_and_status;
  std::size_t queue_depth = 0;
  int workers = 0;
  int workers_busy = 0;
  bool cache_enabled = false;
  std::int64_t cache_entries = 0, cache_bytes = 0, cache_limit_bytes = 0, cache_memory_bytes = 0;
  std::int64_t cache_hits = 0, cache_misses = 0, cache_evictions = 0;
  int event_streams = 0;
};

class Metrics {
 public:
  // Upper bounds of the job duration histogram, seconds.
  static constexpr std::array<double, 10> kDurationBuckets = {0.005, 0.01, 0.025, 0.05, 0.1,
                                                              0.25, 0.5, 1.0, 2.5, 10.0};

  void record_request(std::string_view method, std::string_view path, int status);
  void record_job_end(std::string_view kind, std::string_view status, double duration_s);

  std::string render(const MetricsGauges& gauges) const;

 private:
  struct Histogram {
    std::array<std::uint64_t, kDurationBuckets.size()> buckets{};
    std::uint64_t count = 0;
    double sum = 0.0;
  };
  mutable std::mutex mutex_;
  std::map<std::tuple<std::string, std::string, int>, std::uint64_t> requests_;  // route, method, status
  std::map<std::pair<std::string, std::string>, std::uint64_t> job_ends_;        // kind, status
  std::map<std::string, Histogram> durations_;                                   // by kind
};

}  // namespace aeroresp::server
