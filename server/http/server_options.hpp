// aeroresp-server's command line: every option in one table (name, AERORESP_* variable, default,
// help, parser), so `--port=8080`, `--port 8080` and AERORESP_PORT=8080 all work and --help lists
// them with their defaults. A new option is one field in ServerOptions and one row in the table
// (server_options.cpp).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "api/process/command_line.hpp"
#include "api/jobs/job_cost.hpp"

namespace aeroresp::server {

struct ServerOptions {
  int port = 8080;
  std::string host = "127.0.0.1";
  std::string db = "var/aeroresp.db";
  // The job store when not the --db file: postgresql://user@host:port/dbname (shared by many
  // nodes) or sqlite:PATH.
  std::optional<std::string> store;
  std::string node;      // this server's name in claims; empty: <hostname>-<pid>
  double lease_s = 30.0;  // a claim's lease; renewed every third of it
  int workers = 0;  // set to the number of cores by default_server_options()
  std::optional<std::string> token;
  int cache_mb = 256;
  double grace_s = 30.0;
  std::optional<std::string> cors_origin;
  int max_queue = 100000;
  int shard_profiles = 100;  // --shard-profiles: wind profiles per shard of an ensemble (0: never split)
  // Enough that keep-alive clients (a dashboard, wrk with 32 connections) never wait for a thread.
  int http_threads = 64;
  int max_streams = 4;
  // Long polls (POST /v1/jobs?wait=) holding an HTTP thread at once; beyond, a POST answers at
  // once as with wait=0. -1 (the default): a quarter of http_threads (fewer when
  // max_streams leaves less than that), set by parse_server_command_line.
  int max_waits = -1;
  // Total time a request's head (line and headers) and its body may take to arrive (a client
  // that trickles bytes cannot hold a thread longer).
  double header_deadline_s = 10.0;
  double body_deadline_s = 60.0;
  // Per-job limits of the worker processes, generous enough for every example and
  // benchmark job; 0 turns one off.
  double job_memory_mb = 4096.0;
  double job_cpu_s = 600.0;
  double job_wall_s = 1800.0;
  int max_attempts = 2;
  // A worker process that sends no heartbeat (or whose job thread gets no CPU) this long is
  // killed and its job re-queued (worker-unresponsive); 0: never.
  double worker_silence_s = 30.0;
  std::string test_worker_faults;  // tests only: see server/worker/worker_main.hpp
  bool metrics_public = false;  // GET /metrics without the token
  // Submission-time limits on a job's estimated work and result size (api/jobs/job_cost.hpp).
  api::JobLimits job_limits;
};

ServerOptions default_server_options();

// The table, bound to `options` (its apply() functions write into it).
std::vector<api::CommandLineOption> server_option_table(ServerOptions& options);

struct ServerCommandLine {
  ServerOptions options;
  bool help = false;
};

// Environment first, then the arguments (argv without the program name), then the checks that
// involve several options. Throws api::CommandLineError.
ServerCommandLine parse_server_command_line(std::span<const std::string> args,
                                            const api::EnvironmentLookup& environment = api::process_environment);

// The man-page style text of --help.
std::string server_help_text();

}  // namespace aeroresp::server
