#include "server/http/server_options.hpp"

#include <algorithm>
#include <string_view>
#include <thread>

namespace aeroresp::server {
namespace {

using api::CommandLineOption;
using Result = std::optional<std::string>;

// Stores a non-empty text without line breaks (they would end up in headers or log lines).
Result parse_text(std::string_view value, std::string& out) {
  if (value.empty()) return "must not be empty";
  if (value.find_first_of("\r\n") != std::string_view::npos) return "must not contain line breaks";
  out = std::string(value);
  return std::nullopt;
}

Result parse_optional_text(std::string_view value, std::optional<std::string>& out) {
  std::string text;
  if (Result error = parse_text(value, text)) return error;
  out = std::move(text);
  return std::nullopt;
}

}  // namespace

ServerOptions default_server_options() {
  ServerOptions options;
  options.workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return options;
}

std::vector<CommandLineOption> server_option_table(ServerOptions& o) {
  const ServerOptions d = default_server_options();
  return {
      {"port", "N", "AERORESP_PORT", std::to_string(d.port),
       "TCP port to listen on; 0 picks a free port (the log line 'listening on' names it).",
       [&o](std::string_view v) { return api::parse_int_in(v, 0, 65535, o.port); }},
      {"host", "ADDRESS", "AERORESP_HOST", d.host,
       "Address to bind; 0.0.0.0 listens on every interface (then set --token).",
       [&o](std::string_view v) { return parse_text(v, o.host); }},
      {"db", "PATH", "AERORESP_DB", d.db,
       "SQLite database of jobs, results and the kernel cache; its directory is created.",
       [&o](std::string_view v) { return parse_text(v, o.db); }},
      {"store", "URL", "AERORESP_STORE", "none (the --db file)",
       "Job store shared by several servers: postgresql://user@host:port/dbname (see "
       "docs/scale-out.md), or sqlite:PATH. Overrides --db.",
       [&o](std::string_view v) { return parse_optional_text(v, o.store); }},
      {"node", "NAME", "AERORESP_NODE", "<hostname>-<pid>",
       "This server's name in the claims it records; unique per server on one store.",
       [&o](std::string_view v) -> Result {
         if (v.empty() || v.size() > 100 || v.find_first_of(" \t\r\n\"'") != std::string_view::npos) {
           return "must be 1..100 characters without spaces or quotes";
         }
         o.node = std::string(v);
         return std::nullopt;
       }},
      {"lease-s", "SECONDS", "AERORESP_LEASE_S", "30",
       "How long a claimed job stays this server's without a heartbeat (renewed every third of "
       "it); after that another server may run it.",
       [&o](std::string_view v) { return api::parse_double_in(v, 0.3, 3600.0, o.lease_s); }},
      {"workers", "N", "AERORESP_WORKERS", "the number of cores",
       "Jobs run at the same time; 0 only queues (another process runs them).",
       [&o](std::string_view v) { return api::parse_int_in(v, 0, 1024, o.workers); }},
      {"token", "TOKEN", "AERORESP_TOKEN", "none (no authentication)",
       "Bearer token every route but /v1/health, /v1/openapi.json, /v1/openapi.yaml, / and /dashboard/ then "
       "requires (the scheme in any case).",
       [&o](std::string_view v) { return parse_optional_text(v, o.token); }},
      {"cache-mb", "MIB", "AERORESP_CACHE_MB", std::to_string(d.cache_mb),
       "Size of the kernel and result cache kept in the database; 0 turns the cache off.",
       [&o](std::string_view v) { return api::parse_int_in(v, 0, 1048576, o.cache_mb); }},
      {"grace-s", "SECONDS", "AERORESP_GRACE_S", "30",
       "On SIGINT/SIGTERM, how long running jobs may take to finish before they are given back "
       "to the queue.",
       [&o](std::string_view v) { return api::parse_double_in(v, 0.0, 3600.0, o.grace_s); }},
      {"cors-origin", "ORIGIN", "AERORESP_CORS_ORIGIN", "none (no CORS headers)",
       "Origin allowed to call the API from a browser, such as https://dash.example or *.",
       [&o](std::string_view v) { return parse_optional_text(v, o.cors_origin); }},
      {"max-queue", "N", "AERORESP_MAX_QUEUE", std::to_string(d.max_queue),
       "Queued jobs beyond which submissions are refused (429 with Retry-After).",
       [&o](std::string_view v) { return api::parse_int_in(v, 1, 1000000000, o.max_queue); }},
      {"shard-profiles", "N", "AERORESP_SHARD_PROFILES", std::to_string(d.shard_profiles),
       "Wind profiles per shard of a wind_ensemble job: a larger ensemble is split into shard jobs "
       "that every worker (and node) claims; 0 runs every ensemble whole.",
       [&o](std::string_view v) { return api::parse_int_in(v, 0, 1000000, o.shard_profiles); }},
      {"http-threads", "N", "AERORESP_HTTP_THREADS", std::to_string(d.http_threads),
       "Threads serving HTTP connections (keep-alive clients hold one each).",
       [&o](std::string_view v) { return api::parse_int_in(v, 2, 1024, o.http_threads); }},
      {"max-streams", "N", "AERORESP_MAX_STREAMS", std::to_string(d.max_streams),
       "Progress event streams open at the same time; must stay below --http-threads.",
       [&o](std::string_view v) { return api::parse_int_in(v, 0, 1024, o.max_streams); }},
      {"max-waits", "N", "AERORESP_MAX_WAITS", "a quarter of --http-threads",
       "Long polls (POST /v1/jobs?wait=) waiting at the same time, each holding an HTTP thread; "
       "beyond, a POST answers at once as with wait=0. With --max-streams, must stay below "
       "--http-threads.",
       [&o](std::string_view v) { return api::parse_int_in(v, 0, 1024, o.max_waits); }},
      {"header-deadline-s", "SECONDS", "AERORESP_HEADER_DEADLINE_S", "10",
       "Total time a request's line and headers may take to arrive, counted from the accept for a "
       "connection's first request (waiting for a free thread included); past it the request is "
       "answered 400 and the connection closed, however slowly bytes still trickle in.",
       [&o](std::string_view v) { return api::parse_double_in(v, 0.1, 3600.0, o.header_deadline_s); }},
      {"body-deadline-s", "SECONDS", "AERORESP_BODY_DEADLINE_S", "60",
       "Total time a request's body may take to arrive after its headers; past it the connection "
       "is closed.",
       [&o](std::string_view v) { return api::parse_double_in(v, 0.1, 3600.0, o.body_deadline_s); }},
      {"job-memory-mb", "MIB", "AERORESP_JOB_MEMORY_MB", "4096",
       "Address space a job may add to its worker process (RLIMIT_AS); beyond it the job fails "
       "with job-limit-exceeded, and POST /v1/jobs refuses a job whose estimated peak memory is "
       "larger (422 job-too-large). 0: no limit.",
       [&o](std::string_view v) { return api::parse_double_in(v, 0.0, 1048576.0, o.job_memory_mb); }},
      {"job-cpu-s", "SECONDS", "AERORESP_JOB_CPU_S", "600",
       "CPU time a job may use (RLIMIT_CPU of its worker, in whole seconds). 0: no limit.",
       [&o](std::string_view v) { return api::parse_double_in(v, 0.0, 1e6, o.job_cpu_s); }},
      {"job-wall-s", "SECONDS", "AERORESP_JOB_WALL_S", "1800",
       "Wall-clock time a job may run before its worker is killed and it fails. 0: no limit.",
       [&o](std::string_view v) { return api::parse_double_in(v, 0.0, 1e7, o.job_wall_s); }},
      {"max-attempts", "N", "AERORESP_MAX_ATTEMPTS", std::to_string(d.max_attempts),
       "Starts of a job whose worker (or the whole server) died while it ran, after which it "
       "fails as poison (worker-crashed) and is never run again.",
       [&o](std::string_view v) { return api::parse_int_in(v, 1, 1000, o.max_attempts); }},
      {"worker-silence-s", "SECONDS", "AERORESP_WORKER_SILENCE_S", "30",
       "A worker sends a heartbeat every second while it runs a job; one silent this long (stopped, "
       "or its job thread blocked without CPU time) is killed and its job re-queued as "
       "worker-unresponsive, counting an attempt. /v1/health reports it after 3 s. 0: never.",
       [&o](std::string_view v) -> Result {
         if (Result error = api::parse_double_in(v, 0.0, 1e6, o.worker_silence_s)) return error;
         if (o.worker_silence_s > 0.0 && o.worker_silence_s < 2.0) return "must be 0 or at least 2 (two heartbeats)";
         return std::nullopt;
       }},
      {"test-worker-faults", "JSON", "AERORESP_TEST_WORKER_FAULTS", "none",
       "Tests only (tests/integration): makes workers crash, loop or allocate on matching jobs; "
       "see server/README.md. Never set it in production.",
       [&o](std::string_view v) { return parse_text(v, o.test_worker_faults); }},
      {"metrics-public", "", "AERORESP_METRICS_PUBLIC", "off (/metrics needs the token)",
       "Serve GET /metrics without the token (for a scraper on a trusted network).",
       [&o](std::string_view v) { return api::parse_flag(v, o.metrics_public); }},
      {"max-job-cost", "UNITS", "AERORESP_MAX_JOB_COST", "6e8",
       "Estimated work (units of about a microsecond of one core, api/jobs/job_cost.hpp) beyond which "
       "POST /v1/jobs refuses a job with 422 job-too-large naming the field that makes it large.",
       [&o](std::string_view v) { return api::parse_double_in(v, 1.0, 1e15, o.job_limits.max_work); }},
      {"max-result-mb", "MB", "AERORESP_MAX_RESULT_MB", "64",
       "Estimated result size beyond which POST /v1/jobs refuses a job (422 job-too-large); a "
       "worker refuses a larger result where it builds it (result-too-large), never storing it.",
       [&o](std::string_view v) -> Result {
         double mb = 0.0;
         if (Result error = api::parse_double_in(v, 0.001, 1e6, mb)) return error;
         o.job_limits.max_result_bytes = mb * 1e6;
         return std::nullopt;
       }},
  };
}

ServerCommandLine parse_server_command_line(std::span<const std::string> args,
                                            const api::EnvironmentLookup& environment) {
  ServerCommandLine result{default_server_options(), false};
  const std::vector<CommandLineOption> table = server_option_table(result.options);
  const api::ParsedCommandLine parsed = api::parse_command_line(table, args, environment);
  result.help = parsed.help;
  if (!parsed.positional.empty()) {
    throw api::CommandLineError("unexpected argument '" + parsed.positional.front() + "' (see --help)");
  }
  if (result.options.max_streams >= result.options.http_threads) {
    throw api::CommandLineError(
        "--max-streams must be below --http-threads (open streams would hold every HTTP thread)");
  }
  if (result.options.max_waits < 0) {
    // The default: a quarter of the threads, fewer when the streams take most of them.
    const ServerOptions& o = result.options;
    result.options.max_waits = std::max(0, std::min(o.http_threads / 4, o.http_threads - o.max_streams - 1));
  }
  if (result.options.max_streams + result.options.max_waits >= result.options.http_threads) {
    throw api::CommandLineError(
        "--max-streams plus --max-waits must be below --http-threads (open streams and long polls would "
        "hold every HTTP thread)");
  }
  return result;
}

std::string server_help_text() {
  ServerOptions scratch = default_server_options();
  const std::vector<CommandLineOption> table = server_option_table(scratch);
  const api::CommandLineHelp help{
      "aeroresp-server",
      "HTTP/JSON service for wind and gust loads and flutter",
      "aeroresp-server [OPTION]...",
      "Serves the job API of docs/design.md §3 (POST /v1/jobs, GET /v1/jobs/{id}, results, CSV "
      "and SVG exports, progress events), the OpenAPI document at /v1/openapi.json, the vehicle "
      "catalog, Prometheus metrics at /metrics and the dashboard at /. Jobs are kept in a SQLite "
      "database, or in PostgreSQL shared by several servers (--store), and survive restarts.\n"
      "\n"
      "SIGINT or SIGTERM stops the listener, gives running jobs --grace-s seconds and re-queues "
      "the rest for the next start.",
      "ENVIRONMENT\n"
      "  Every option above has its AERORESP_* variable; an empty variable is ignored.\n"
      "\n"
      "EXIT STATUS\n"
      "  0  stopped by a signal, or --help\n"
      "  1  cannot listen or cannot open the database\n"
      "  2  bad command line or environment value\n"};
  return api::command_line_help(help, table);
}

}  // namespace aeroresp::server
