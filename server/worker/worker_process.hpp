#pragma once
// The supervisor's handle on one worker process: posix_spawn of the server binary
// with --worker on one end of an AF_UNIX socketpair (server/worker/worker_main.hpp is the other side),
// framed messages (server/worker/worker_protocol.hpp), and its end: SIGKILL, and the wait status.

#include <sys/types.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "server/worker/worker_protocol.hpp"

namespace aeroresp::server {

// How to start a worker.
struct WorkerLaunch {
  std::string executable;      // the aeroresp-server binary (the server's own /proc/self/exe)
  double job_memory_mb = 0.0;  // address space a job may add (RLIMIT_AS); 0: none
  double job_cpu_s = 0.0;      // CPU seconds per job (RLIMIT_CPU); 0: none
  double max_result_mb = 0.0;  // a result's text beyond this is refused in the worker; 0: none
  std::string test_faults;     // hidden test hook, see worker_main.hpp; empty: none
  std::chrono::milliseconds ready_timeout{30000};  // exec and start (slow under ASan)
};

// How a worker process ended (from waitpid).
struct WorkerExit {
  bool signaled = false;
  int signal = 0;     // when signaled
  int exit_code = 0;  // otherwise
  // "signal 11 (SIGSEGV)" or "exit status 3".
  std::string describe() const;
};

class WorkerProcess {
 public:
  // Starts a worker and waits for its ready message. Throws std::runtime_error naming the cause.
  static std::unique_ptr<WorkerProcess> spawn(const WorkerLaunch& launch);
  // Closes the socket (the worker exits on end of stream), waits up to 2 s, then SIGKILL.
  ~WorkerProcess();
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;

  pid_t pid() const noexcept { return pid_; }
  // False once the worker has closed its end or died (seen without reading).
  bool alive() const;
  // Throw worker_protocol::ProtocolError when the worker is gone.
  void send(const worker_protocol::Frame& frame);
  std::optional<worker_protocol::Frame> receive(std::chrono::milliseconds timeout);
  // SIGKILL, then wait for it. The exit as waitpid saw it.
  WorkerExit kill();
  // Waits for the worker to end by itself (after it closed its end); SIGKILL after `patience`.
  WorkerExit reap(std::chrono::milliseconds patience = std::chrono::milliseconds(2000));

 private:
  WorkerProcess(pid_t pid, int fd) : pid_(pid), fd_(fd) {}
  pid_t pid_;
  int fd_;
  std::optional<WorkerExit> exit_;
};

}  // namespace aeroresp::server
