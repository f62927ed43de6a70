#include "server/worker/worker_main.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <ctime>
#include <mutex>
#include <pthread.h>
#include <thread>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <limits>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/process/freed_memory_reuse.hpp"
#include "api/jobs/job_context.hpp"
#include "api/inputs/embedded_json.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"
#include "api/inputs/surface_catalog.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "api/inputs/wind_json.hpp"
#include "server/store/held_cache_entries.hpp"
#include "server/worker/worker_problems.hpp"
#include "server/worker/worker_protocol.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define AERORESP_WORKER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AERORESP_WORKER_ASAN 1
#endif
#endif

namespace aeroresp::server {

namespace wp = worker_protocol;
using json = nlohmann::json;

namespace {

constexpr std::chrono::milliseconds kProgressReportInterval{20};

struct WorkerArgs {
  int fd = -1;
  pid_t parent = 0;
  double job_memory_mb = 0.0;  // 0: no limit
  double job_cpu_s = 0.0;      // 0: no limit
  double max_result_mb = 0.0;  // 0: no limit
  json faults = json::array();
};

bool parse_number(std::string_view text, double& out) {
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(out) && out >= 0.0;
}

std::atomic<bool> g_allocation_failed{false};

// The socket is written by the job's thread and the heartbeat thread: one frame at a time.
std::mutex g_write_mutex;

void send_frame(int fd, const wp::Frame& frame) {
  std::lock_guard lock(g_write_mutex);
  wp::write_frame(fd, frame);
}

// Sends kHeartbeat every kHeartbeatInterval while a job runs, with the CPU time of the job's
// thread: the supervisor tells a stopped worker (no heartbeat) and a blocked one (no CPU) from
// a busy one.
class Heartbeat {
 public:
  Heartbeat(int fd, clockid_t job_thread_clock) : fd_(fd), clock_(job_thread_clock) {
    thread_ = std::thread([this] { run(); });
  }
  ~Heartbeat() {
    {
      std::lock_guard lock(mutex_);
      quit_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  void set_running(bool running) {
    {
      std::lock_guard lock(mutex_);
      running_ = running;
    }
    cv_.notify_all();
  }

 private:
  void run() {
    std::unique_lock lock(mutex_);
    while (!quit_) {
      cv_.wait_for(lock, wp::kHeartbeatInterval);
      if (quit_) break;
      if (!running_) continue;
      timespec cpu{};
      clock_gettime(clock_, &cpu);
      const std::uint64_t ns = static_cast<std::uint64_t>(cpu.tv_sec) * 1000000000u + static_cast<std::uint64_t>(cpu.tv_nsec);
      wp::Frame beat{wp::Type::kHeartbeat, {std::string(sizeof ns, '\0')}};
      std::memcpy(beat.fields[0].data(), &ns, sizeof ns);
      lock.unlock();
      try {
        send_frame(fd_, beat);
      } catch (const wp::ProtocolError&) {
        return;  // the supervisor is gone; the job's thread notices too
      }
      lock.lock();
    }
  }

  int fd_;
  clockid_t clock_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool running_ = false;
  bool quit_ = false;
  std::thread thread_;
};

// operator new found no memory (RLIMIT_AS): remember it, then fail as usual.
void on_out_of_memory() {
  g_allocation_failed = true;
  std::set_new_handler(nullptr);
  throw std::bad_alloc();
}

// The process's address space in bytes (VmSize), 0 when /proc cannot say.
std::uint64_t address_space_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmSize:", 0) == 0) return std::strtoull(line.c_str() + 7, nullptr, 10) * 1024;
  }
  return 0;
}

double cpu_seconds_used() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

void set_soft_limit(int resource, rlim_t soft) {
  rlimit limit{};
  getrlimit(resource, &limit);
  limit.rlim_cur = (limit.rlim_max != RLIM_INFINITY && soft > limit.rlim_max) ? limit.rlim_max : soft;
  setrlimit(resource, &limit);
}

// The supervisor's cache, over the socket, with the entries this worker was sent held in front
// (kept across its jobs, most recently used first, within a bound), so a hit on an entry it holds
// costs a lookup but no transfer of its bytes (a band's prepared kernels are megabytes). The
// supervisor's cache still decides every hit or miss: a lookup names the checksum of the bytes
// held and is answered "the same" or with other bytes, or a miss (an entry evicted or cleared
// there), which drops the held one. An entry is held under its kind and key material (its
// name), with no material of its own: only its bytes count against the bound.
class ProxyCache final : public api::ResultCache {
 public:
  ProxyCache(int fd, HeldCacheEntries& held) : fd_(fd), held_(held) {}
  std::optional<std::string> find(std::string_view kind, std::string_view key_material) override {
    std::string name = std::string(kind) + '\n';
    name += key_material;
    const HeldCacheEntry* held = held_.find(name, {});
    std::vector<std::string> fields{std::string(kind), std::string(key_material)};
    if (held != nullptr) fields.push_back(held->checksum);
    send_frame(fd_, {wp::Type::kCacheFind, std::move(fields)});
    wp::Frame answer = wp::read_frame(fd_);
    if (answer.type == wp::Type::kCacheMiss) {
      held_.remove(name);
      return std::nullopt;
    }
    if (answer.type == wp::Type::kCacheHit && answer.fields.empty() && held != nullptr) return held->bytes;
    if (answer.type == wp::Type::kCacheHit && answer.fields.size() == 2) {
      try {
        held_.hold(name, HeldCacheEntry{{}, answer.fields[0], std::move(answer.fields[1]), 0});
      } catch (const std::bad_alloc&) {
        held_.clear();  // holding is only a saving: the job goes on with the bytes it was sent
      }
      return std::move(answer.fields[0]);
    }
    throw wp::ProtocolError("worker: unexpected answer to a cache lookup");
  }
  void store(std::string_view kind, std::string_view key_material, std::string_view bytes) override {
    send_frame(fd_, {wp::Type::kCacheStore, {std::string(kind), std::string(key_material), std::string(bytes)}});
  }

 private:
  int fd_;
  HeldCacheEntries& held_;
};

// The test fault whose "match" the request satisfies, if any.
std::string fault_for(const json& faults, const json& request) {
  for (const json& fault : faults) {
    const json& match = fault.at("match");
    bool all = request.is_object();
    for (auto it = match.begin(); all && it != match.end(); ++it) {
      all = request.contains(it.key()) && request.at(it.key()) == it.value();
    }
    if (all) return fault.at("action").get<std::string>();
  }
  return "";
}

[[noreturn]] void die_by(int signal) {
  ::signal(signal, SIG_DFL);  // past any sanitizer's handler: the default action, as a real crash
  ::raise(signal);
  std::_Exit(128 + signal);
}

// Runs the fault; returns only for "allocate" when an allocation failed.
void run_fault(const std::string& action) {
  if (action == "segv") die_by(SIGSEGV);
  if (action == "abort") die_by(SIGABRT);
  if (action == "exit") std::_Exit(3);
  if (action == "spin") {
    volatile std::uint64_t n = 0;
    while (true) n = n + 1;
  }
  if (action == "allocate") {
    std::vector<std::vector<char>> blocks;
    while (true) blocks.emplace_back(std::size_t{16} << 20, '\1');
  }
  throw std::runtime_error("unknown test fault action '" + action + "'");
}

// The "non-finite-result" fault: the first floating-point number of the job's real result made
// NaN, so a test can see the check every kind's result passes before it leaves the worker.
bool poison_first_number(json& value) {
  if (value.is_number_float()) {
    value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (value.is_structured()) {
    for (auto& element : value) {
      if (poison_first_number(element)) return true;
    }
  }
  return false;
}

std::string dump(const json& value) {
  return value.dump(-1, ' ', false, json::error_handler_t::replace);
}

// Runs one job and sends its end. True when the worker should exit afterwards.
bool run_one(const WorkerArgs& args, const std::string& request_text, std::uint64_t memory_limit_set,
             Heartbeat& heartbeat, HeldCacheEntries& held) {
  ProxyCache cache(args.fd, held);
  // A report is a round trip to the supervisor (which records it, or looks for a cancel), so
  // reports closer together than kProgressReportInterval are not sent: a job calling progress
  // for every profile of an ensemble shard (some 0.002 s apart) waited on a hundred of them.
  // The first report and the last are always sent; a cancel is seen within the interval.
  api::JobContext context(
      [&args, last = std::chrono::steady_clock::time_point{}, sent = false](double fraction) mutable {
        const auto now = std::chrono::steady_clock::now();
        if (sent && fraction < 1.0 && now - last < kProgressReportInterval) return true;
        sent = true;
        last = now;
        wp::Frame progress{wp::Type::kProgress, {std::string(sizeof fraction, '\0')}};
        std::memcpy(progress.fields[0].data(), &fraction, sizeof fraction);
        send_frame(args.fd, progress);
        const wp::Frame answer = wp::read_frame(args.fd);
        if (answer.type == wp::Type::kGo) return true;
        if (answer.type == wp::Type::kStop) return false;
        throw wp::ProtocolError("worker: unexpected answer to a progress report");
      },
      &cache);
  if (args.job_cpu_s > 0.0) {
    set_soft_limit(RLIMIT_CPU, static_cast<rlim_t>(std::ceil(cpu_seconds_used() + args.job_cpu_s)));
  }
  g_allocation_failed = false;
  std::set_new_handler(on_out_of_memory);
  heartbeat.set_running(true);
  bool retire = false;
  wp::Frame end;
  try {
    // The request is the server's own text (the client's part was read and checked when it
    // was submitted; a parent's shard results are workers' results): the trusted reader, several
    // times nlohmann's speed, builds the same tree (a parent's request carries every shard's
    // result, megabytes of numbers).
    const json request = api::read_embedded_json(request_text);
    const std::string fault = args.faults.empty() ? std::string() : fault_for(args.faults, request);
    if (!fault.empty() && fault != "non-finite-result") run_fault(fault);
    json result = api::run_job(request, context);
    if (fault == "non-finite-result") poison_first_number(result);
    // Checked here, where it is built: a non-finite or oversized result is a problem, never stored.
    end = {wp::Type::kResult, {api::checked_result_text(result, args.max_result_mb * 1e6)}};
  } catch (const api::JobCancelled&) {
    end = {wp::Type::kCancelled, {}};
  } catch (const wp::ProtocolError&) {
    throw;
  } catch (const api::ProblemError& e) {
    // run_handler turns a std::bad_alloc into 500 "internal" with what() as the detail.
    const bool out_of_memory = g_allocation_failed || (e.problem().status == 500 && e.problem().detail == "std::bad_alloc");
    if (out_of_memory && memory_limit_set > 0) {
      end = {wp::Type::kProblem, {dump(job_limit_problem(JobLimit::kMemory, args.job_memory_mb)), "retire"}};
      retire = true;
    } else {
      end = {wp::Type::kProblem, {dump(e.problem().to_json()), out_of_memory ? "retire" : ""}};
      retire = out_of_memory;
    }
  } catch (const std::bad_alloc&) {
    retire = true;
    end = {wp::Type::kProblem,
           {dump(memory_limit_set > 0
                     ? job_limit_problem(JobLimit::kMemory, args.job_memory_mb)
                     : api::Problem{500, api::problem_type("internal"), "Internal error", "out of memory", ""}.to_json()),
            "retire"}};
  } catch (const std::exception& e) {
    end = {wp::Type::kProblem,
           {dump(api::internal_error_problem(e.what()).to_json()), ""}};
  }
  std::set_new_handler(nullptr);
  heartbeat.set_running(false);
  if (args.job_cpu_s > 0.0) set_soft_limit(RLIMIT_CPU, RLIM_INFINITY);
  send_frame(args.fd, end);
  return retire;
}

// worker_main's steps, in its order.

// Reads the supervisor's flags into `args`; false (with the reason on stderr) for a command line
// the server did not write.
bool parse_worker_args(int argc, char** argv, WorkerArgs& args) {
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string_view flag = argv[i], value = argv[i + 1];
    double number = 0.0;
    if (flag == "--fd" && parse_number(value, number)) {
      args.fd = static_cast<int>(number);
    } else if (flag == "--parent" && parse_number(value, number)) {
      args.parent = static_cast<pid_t>(number);
    } else if (flag == "--job-memory-mb" && parse_number(value, number)) {
      args.job_memory_mb = number;
    } else if (flag == "--job-cpu-s" && parse_number(value, number)) {
      args.job_cpu_s = number;
    } else if (flag == "--max-result-mb" && parse_number(value, number)) {
      args.max_result_mb = number;
    } else if (flag == "--test-faults") {
      args.faults = json::parse(value, nullptr, false);
      if (!args.faults.is_array()) args.faults = json::array();
    } else {
      std::cerr << "aeroresp-server --worker: bad argument " << flag << "\n";
      return false;
    }
  }
  // The supervisor may be PID 1 (the server as a container's entrypoint): only 0 and below are
  // not a parent.
  if (args.fd < 3 || args.parent < 1) {
    std::cerr << "aeroresp-server --worker: needs --fd N (N >= 3) and --parent PID; it is started by the server\n";
    return false;
  }
  return true;
}

// Die with the supervisor (a kill -9 of the server must not leave jobs running); false when it
// is already gone, and the worker stops at once.
bool die_with_parent(const WorkerArgs& args) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  return getppid() == args.parent;
}

// Nothing but stdio and the socket (not the listening socket, not the database), no core dumps,
// and the signals that stop a job left to the supervisor.
void isolate_worker_process(const WorkerArgs& args) {
  close_range(static_cast<unsigned>(args.fd) + 1, ~0U, 0);
  if (args.fd > 3) close_range(3, static_cast<unsigned>(args.fd) - 1, 0);
  rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  signal(SIGPIPE, SIG_IGN);
  signal(SIGINT, SIG_IGN);  // the supervisor decides when a job stops, not the terminal
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  api::keep_freed_memory_for_reuse();
}

// RLIMIT_AS = the address space now + --job-memory-mb; the limit set, 0 for none (no flag, or an
// AddressSanitizer build).
std::uint64_t limit_address_space(const WorkerArgs& args) {
  std::uint64_t memory_limit = 0;
#ifndef AERORESP_WORKER_ASAN
  if (args.job_memory_mb > 0.0) {
    memory_limit = address_space_bytes() + static_cast<std::uint64_t>(args.job_memory_mb * 1048576.0);
    set_soft_limit(RLIMIT_AS, static_cast<rlim_t>(memory_limit));
  }
#else
  (void)args;
#endif
  return memory_limit;
}

// Held cache entries take at most 32 MiB, and an eighth of the job's memory limit.
std::int64_t held_entries_bound(const WorkerArgs& args) {
  std::size_t held_limit = std::size_t{32} << 20;
  if (args.job_memory_mb > 0.0) {
    held_limit = std::min(held_limit, static_cast<std::size_t>(args.job_memory_mb * 1048576.0 / 8.0));
  }
  return static_cast<std::int64_t>(held_limit);
}

// Says ready, then runs the jobs it is sent until the socket closes; the process's exit code.
int serve_jobs(const WorkerArgs& args, std::uint64_t memory_limit, Heartbeat& heartbeat) {
  try {
    // The embedded catalogs are parsed once per worker, before it says ready: a job's wall-clock
    // deadline (--job-wall-s) then counts the job's own work, not the parse (about 0.4 s under
    // AddressSanitizer since the vehicle's modes carry bending-moment tables). A vehicle's name
    // alone is a skim of its document, so each vehicle is read whole here; its jobs' bands are
    // then copied from it.
    for (const std::string& name : api::catalog_vehicle_names()) (void)api::catalog_vehicle(name);
    (void)api::catalog_wind_names();
    (void)api::surface_catalog_names();
    HeldCacheEntries held(held_entries_bound(args));
    send_frame(args.fd, {wp::Type::kReady, {std::to_string(getpid())}});
    while (true) {
      const wp::Frame frame = wp::read_frame(args.fd);
      if (frame.type != wp::Type::kJob || frame.fields.size() != 1) {
        std::cerr << "aeroresp-server --worker: unexpected frame from the supervisor\n";
        return 3;
      }
      if (run_one(args, frame.fields[0], memory_limit, heartbeat, held)) return 0;
    }
  } catch (const wp::ProtocolError&) {
    return 0;  // the supervisor closed the socket (or is gone): done
  }
}

}  // namespace

bool is_worker_command_line(int argc, char** argv) {
  return argc > 1 && std::string_view(argv[1]) == "--worker";
}

int worker_main(int argc, char** argv) {
  WorkerArgs args;
  if (!parse_worker_args(argc, argv, args)) return 2;
  if (!die_with_parent(args)) return 0;
  isolate_worker_process(args);
  // Started before the address space is measured, so its stack is part of the baseline.
  clockid_t job_thread_clock{};
  if (pthread_getcpuclockid(pthread_self(), &job_thread_clock) != 0) job_thread_clock = CLOCK_PROCESS_CPUTIME_ID;
  Heartbeat heartbeat(args.fd, job_thread_clock);
  const std::uint64_t memory_limit = limit_address_space(args);
  return serve_jobs(args, memory_limit, heartbeat);
}

}  // namespace aeroresp::server
