// What both store backends share: the job object, timestamps, statuses, node names.

#include <sys/random.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "server/store/job_store.hpp"

namespace aeroresp::server {

std::string utc_now_rfc3339() {
  using namespace std::chrono;
  const auto now = floor<milliseconds>(system_clock::now());
  const std::time_t seconds = system_clock::to_time_t(floor<std::chrono::seconds>(now));
  const auto millis = static_cast<int>((now.time_since_epoch() % std::chrono::seconds(1)).count());
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  const std::size_t n = std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  std::snprintf(text + n, sizeof text - n, ".%03dZ", millis);
  return text;
}

const std::vector<std::string>& job_statuses() {
  static const std::vector<std::string> statuses = {"queued", "running", "succeeded", "failed", "cancelled"};
  return statuses;
}

bool is_job_status(const std::string& status) {
  const auto& statuses = job_statuses();
  return std::find(statuses.begin(), statuses.end(), status) != statuses.end();
}

void check_list_arguments(int limit, const std::optional<std::string>& status) {
  if (limit < 1 || limit > 1000) {
    throw std::invalid_argument("limit must be between 1 and 1000, got " + std::to_string(limit));
  }
  if (status && !is_job_status(*status)) {
    throw std::invalid_argument("unknown job status '" + *status + "'");
  }
}

std::string random_job_id() {
  // 128 bits from the kernel's CSPRNG (getrandom, which blocks only until the pool is first
  // seeded at boot): an id cannot be guessed from others a client has seen.
  unsigned char bytes[16];
  std::size_t got = 0;
  while (got < sizeof bytes) {
    const ssize_t n = ::getrandom(bytes + got, sizeof bytes - got, 0);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("getrandom failed: cannot draw a job id");
    }
    got += static_cast<std::size_t>(n);
  }
  static constexpr char kHex[] = "0123456789abcdef";
  std::string id(32, '0');
  for (std::size_t i = 0; i < sizeof bytes; ++i) {
    id[2 * i] = kHex[bytes[i] >> 4];
    id[2 * i + 1] = kHex[bytes[i] & 15];
  }
  return id;
}

std::string default_node_name() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0 || host[0] == '\0') std::snprintf(host, sizeof host, "node");
  return std::string(host) + "-" + std::to_string(::getpid());
}

std::string JobRecord::shown_status() const {
  // Its shards are its work: a parent waiting for the rest of them is running.
  if (shards_total > 0 && status == "queued" && !shards_started_at.empty()) return "running";
  return status;
}

double JobRecord::shown_progress() const {
  if (shards_total <= 0) return progress;
  if (status == "succeeded") return 1.0;
  // The shards' work and then the parent's own run (the aggregate) as one more share: the
  // progress goes on from where the shards left it when the parent starts, never back to 0.
  const double own = status == "queued" ? 0.0 : progress;
  const double share = (shards_progress + own) / static_cast<double>(shards_total + 1);
  return std::clamp(share, 0.0, 1.0);
}

nlohmann::json JobRecord::to_json() const {
  auto timestamp = [](const std::string& t) {
    return t.empty() ? nlohmann::json() : nlohmann::json(t);
  };
  nlohmann::json j = {
      {"id", id},
      {"kind", kind},
      {"status", shown_status()},
      {"progress", shown_progress()},
      {"submitted_at", submitted_at},
      {"started_at", timestamp(started_at)},
      {"finished_at", timestamp(finished_at)},
      {"error", error ? *error : nlohmann::json()},
  };
  if (shards_total > 0) {
    j["shards"] = {{"done", shards_done}, {"total", shards_total}};
    // Started when its first shard started (its own claim comes after the last one's end).
    if (!shards_started_at.empty() && (started_at.empty() || shards_started_at < started_at)) {
      j["started_at"] = shards_started_at;
    }
  }
  if (requeued) {
    j["requeued"] = *requeued;
    // Queued for want of disk space: it says so while it waits.
    if (status == "queued" && requeued->value("reason", "") == "storage-full") {
      j["waiting"] = {{"reason", "storage-full"}, {"detail", requeued->value("detail", "")}};
    }
  }
  if (!parent.empty()) {
    j["parent"] = parent;
    j["shard"] = shard;
  }
  return j;
}

}  // namespace aeroresp::server

namespace aeroresp::server {

bool JobStore::complete_from(const std::string& id, ResultReader& source, int attempt) {
  std::string text(source.size(), '\0');
  if (!text.empty() && !source.read(0, text.data(), text.size())) {
    throw std::runtime_error("the result of job '" + id + "' could not be read back from its spool file");
  }
  return complete_text(id, text, attempt);
}

}  // namespace aeroresp::server
