// aeroresp-server: the HTTP service of docs/design.md §3 over a job store: a SQLite file (the
// default) or PostgreSQL shared by many nodes (--store, docs/scale-out.md).
//
//   aeroresp-server [OPTION]...   (the options, their AERORESP_* variables and defaults are
//                                  one table in server/http/server_options.cpp; see --help)
//
// SIGINT/SIGTERM: the listener stops taking requests, running jobs get --grace-s seconds to
// finish, the rest are given back to the queue (and run after the next start), the listener
// thread is joined.
//
// Jobs run in worker processes (this binary started as `aeroresp-server --worker ...` by the
// server itself, server/worker/worker_main.hpp) under the per-job limits --job-memory-mb, --job-cpu-s
// and --job-wall-s; see server/worker/worker_pool.hpp and server/README.md.

#include <pthread.h>
#include <signal.h>
#include <sys/socket.h>

#include <algorithm>
#include <memory>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <httplib.h>

#include "api/process/freed_memory_reuse.hpp"
#include "api/validation/utf8_text.hpp"
#include "server/store/sqlite/database_lock.hpp"
#include "server/http/http_server.hpp"
#include "server/http/http_service.hpp"
#include "server/http/metrics.hpp"
#include "server/store/job_store.hpp"
#include "server/store/result_cache.hpp"
#include "server/http/server_options.hpp"
#include "server/worker/worker_main.hpp"
#include "server/worker/worker_pool.hpp"

namespace {

// One line per job state change, like the request lines.
void log_job_event(const aeroresp::server::JobEvent& e) {
  char tail[96];
  if (e.status == "running") {
    std::snprintf(tail, sizeof tail, " (attempt %d)", e.attempt);
  } else {
    std::snprintf(tail, sizeof tail, " after %.3f s", e.duration_s);
  }
  std::cerr << "job " + e.id + " " + e.kind + " " + e.status + tail + (e.detail.empty() ? "" : ": " + e.detail) + "\n";
}

namespace server = aeroresp::server;

// The options from the command line and the environment; an exit code when there is nothing to
// serve (--help: 0; a bad option: 2, with the message).
std::optional<int> read_command_line(int argc, char** argv, server::ServerOptions& options) {
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    const server::ServerCommandLine command_line = server::parse_server_command_line(args);
    if (command_line.help) {
      std::cout << server::server_help_text();
      return 0;
    }
    options = command_line.options;
    return std::nullopt;
  } catch (const aeroresp::api::CommandLineError& e) {
    std::cerr << "aeroresp-server: " << e.what() << "\n";
    return 2;
  }
}

// Signals are taken by one thread with sigwait, so no handler runs in an arbitrary thread.
// Blocked before any thread starts, so every thread inherits the mask.
sigset_t block_shutdown_signals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return signals;
}

std::string sqlite_path(const std::string& location) {
  return location.rfind("sqlite:", 0) == 0 ? location.substr(7) : location;
}

server::StoreOptions store_options_for(const server::ServerOptions& options) {
  server::StoreOptions store_options;
  store_options.node = options.node;
  store_options.lease = std::chrono::milliseconds(static_cast<long long>(options.lease_s * 1000.0));
  store_options.connections = std::clamp(options.workers + 4, 4, 32);
  store_options.max_attempts = options.max_attempts;
  return store_options;
}

void report_recovery(const server::JobStore& store, const server::ServerOptions& options) {
  if (store.requeued_at_open() > 0) {
    std::cerr << "aeroresp-server: re-queued " << store.requeued_at_open()
              << " job(s) interrupted by the previous run\n";
  }
  if (store.failed_at_open() > 0) {
    std::cerr << "aeroresp-server: failed " << store.failed_at_open() << " job(s) as poison: running at "
              << options.max_attempts << " crashes of the server (--max-attempts)\n";
  }
}

server::WorkerPoolOptions pool_options_for(const server::ServerOptions& options,
                                           const server::StoreOptions& store_options, server::CacheStore* cache,
                                           server::Metrics& metrics, bool shared_store) {
  server::WorkerPoolOptions pool_options;
  pool_options.workers = options.workers;
  pool_options.cache = cache;
  pool_options.heartbeat = std::max(std::chrono::milliseconds(100), store_options.lease / 3);
  pool_options.end_retry = store_options.lease;
  // On a shared store NOTIFY wakes idle workers (and the keeper after an expiry): the poll is
  // only a safety net, slow so that many idle nodes do not load the database.
  if (shared_store) pool_options.idle_poll = std::chrono::seconds(5);
  pool_options.on_job_event = [&metrics](const server::JobEvent& e) {
    if (e.status != "running") metrics.record_job_end(e.kind, e.status, e.duration_s);
    log_job_event(e);
  };
  server::WorkerLaunch launch;
  launch.executable = std::filesystem::read_symlink("/proc/self/exe").string();
  launch.job_memory_mb = options.job_memory_mb;
  launch.job_cpu_s = options.job_cpu_s;
  launch.max_result_mb = options.job_limits.max_result_bytes / 1e6;
  launch.test_faults = options.test_worker_faults;
  pool_options.processes = launch;
  pool_options.job_wall_s = options.job_wall_s;
  pool_options.max_attempts = options.max_attempts;
  pool_options.worker_silence = std::chrono::milliseconds(static_cast<long long>(options.worker_silence_s * 1000.0));
  if (pool_options.worker_silence.count() > 0) {
    pool_options.stuck_after = std::min(std::chrono::milliseconds(3000), pool_options.worker_silence / 2);
  }
  pool_options.on_worker_log = [](const std::string& line) { std::cerr << "aeroresp-server: " + line + "\n"; };
  return pool_options;
}

server::HttpServiceOptions service_options_for(const server::ServerOptions& options, server::CacheStore* cache,
                                               server::Metrics& metrics) {
  server::HttpServiceOptions service_options;
  service_options.token = options.token;
  service_options.cache = cache;
  service_options.metrics = &metrics;
  service_options.metrics_public = options.metrics_public;
  service_options.cors_origin = options.cors_origin;
  service_options.max_queued_jobs = static_cast<std::size_t>(options.max_queue);
  service_options.shard_units = static_cast<std::size_t>(options.shard_profiles);
  service_options.job_limits = options.job_limits;
  // Admission refuses an estimate beyond the memory a worker may add (0: no limit).
  service_options.job_limits.max_memory_bytes = options.job_memory_mb * 1048576.0;
  service_options.max_event_streams = options.max_streams;
  service_options.max_waits = options.max_waits;
  service_options.on_request = [](const httplib::Request& req, const httplib::Response& res, double ms) {
    char line[64];
    std::snprintf(line, sizeof line, " %d %.1f ms\n", res.status, ms);
    // The request's bytes made printable and bounded: a path may hold newlines or invalid UTF-8.
    std::cerr << aeroresp::api::echo_text(req.method, 16) + " " + aeroresp::api::echo_text(req.path, 200) + line;
  };
  return service_options;
}

// Listens until a signal, then stops taking requests and gives running jobs the grace period.
int serve(server::HttpServer& http, server::WorkerPool& pool, const server::JobStore& store,
          const server::ServerOptions& options, const sigset_t& signals) {
  // Keep-alive replies must not wait on the client's delayed ACK (33 -> ~4,800 requests/s on one
  // connection here), and a connection may carry many requests.
  http.set_tcp_nodelay(true);
  http.set_keep_alive_max_count(1000);
  // SO_REUSEADDR, never SO_REUSEPORT (a second server on the port is refused), backlog 1024.
  const int port = http.bind_and_listen(options.host, options.port, 1024);
  if (port < 0) {
    std::cerr << "aeroresp-server: cannot listen on " << options.host << ":" << options.port
              << " (the address is in use by another process, or not an address of this host)\n";
    pool.stop();
    return 1;
  }
  std::cerr << "aeroresp-server: listening on http://" << options.host << ":" << port
            << " (store " << store.health().detail << ", node " << store.node()
            << ", " << options.workers << " workers, cache "
            << options.cache_mb << " MiB" << (options.token ? ", token required" : "") << ")\n";

  std::thread signal_thread([&http, &pool, signals] {
    int received = 0;
    sigwait(&signals, &received);
    std::cerr << "aeroresp-server: signal " << received << ", shutting down\n";
    pool.release_waiters();  // long polls and progress streams answer now
    http.stop();
  });
  const bool listened = http.listen_after_bind();
  if (!listened && http.is_running()) http.stop();
  // listen_after_bind returned: either the signal thread stopped the server, or listening
  // failed; in the latter case wake the signal thread ourselves.
  pthread_kill(signal_thread.native_handle(), SIGTERM);
  signal_thread.join();
  const int given_back = pool.shutdown(std::chrono::milliseconds(static_cast<long long>(options.grace_s * 1000.0)));
  std::cerr << "aeroresp-server: stopped";
  if (given_back > 0) std::cerr << " (" << given_back << " running job(s) re-queued after the grace period)";
  std::cerr << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (server::is_worker_command_line(argc, argv)) return server::worker_main(argc, argv);
  aeroresp::api::keep_freed_memory_for_reuse();
  server::ServerOptions options;
  if (const auto exit_code = read_command_line(argc, argv, options)) return *exit_code;
  const sigset_t signals = block_shutdown_signals();

  try {
    const std::string location = options.store ? *options.store : options.db;
    const bool shared_store = server::is_postgresql_location(location);
    // One server per SQLite file, taken before the store opens: opening re-queues the jobs it
    // finds running, which would be the other server's. PostgreSQL stores tell their nodes apart
    // by node identity instead.
    std::optional<server::DatabaseLock> lock;
    if (!shared_store) {
      const std::filesystem::path db_path(sqlite_path(location));
      if (db_path.has_parent_path()) std::filesystem::create_directories(db_path.parent_path());
      try {
        lock.emplace(sqlite_path(location));
      } catch (const server::DatabaseLockError& e) {
        std::cerr << "aeroresp-server: " << e.what() << "\n";
        return 1;
      }
    }
    const server::StoreOptions store_options = store_options_for(options);
    const std::unique_ptr<server::JobStore> store = server::open_job_store(location, store_options);
    report_recovery(*store, options);
    std::unique_ptr<server::CacheStore> cache;
    if (options.cache_mb > 0) cache = store->open_cache(static_cast<std::int64_t>(options.cache_mb) << 20);
    server::Metrics metrics;
    server::WorkerPool pool(*store, pool_options_for(options, store_options, cache.get(), metrics, shared_store));
    server::HttpService service(*store, pool, service_options_for(options, cache.get(), metrics));
    server::HttpServer http;
    http.set_thread_count(static_cast<std::size_t>(options.http_threads));
    http.set_request_deadlines(std::chrono::milliseconds(static_cast<long long>(options.header_deadline_s * 1000.0)),
                               std::chrono::milliseconds(static_cast<long long>(options.body_deadline_s * 1000.0)));
    service.install(http);
    return serve(http, pool, *store, options, signals);
  } catch (const std::exception& e) {
    std::cerr << "aeroresp-server: " << e.what() << "\n";
    return 1;
  }
}
