#include "server/worker/worker_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

#include "server/worker/worker_problems.hpp"

extern char** environ;

namespace aeroresp::server {

namespace wp = worker_protocol;

namespace {

constexpr int kChildFd = 3;

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

WorkerExit from_status(int status) {
  WorkerExit exit;
  if (WIFSIGNALED(status)) {
    exit.signaled = true;
    exit.signal = WTERMSIG(status);
  } else if (WIFEXITED(status)) {
    exit.exit_code = WEXITSTATUS(status);
  }
  return exit;
}

}  // namespace

std::string WorkerExit::describe() const {
  if (signaled) return "signal " + std::to_string(signal) + " (" + signal_name(signal) + ")";
  return "exit status " + std::to_string(exit_code);
}

std::unique_ptr<WorkerProcess> WorkerProcess::spawn(const WorkerLaunch& launch) {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
    throw std::runtime_error(std::string("worker: socketpair: ") + std::strerror(errno));
  }
  std::vector<std::string> args = {launch.executable, "--worker", "--fd", std::to_string(kChildFd),
                                   "--parent", std::to_string(::getpid())};
  if (launch.job_memory_mb > 0) args.insert(args.end(), {"--job-memory-mb", number(launch.job_memory_mb)});
  if (launch.job_cpu_s > 0) args.insert(args.end(), {"--job-cpu-s", number(launch.job_cpu_s)});
  if (launch.max_result_mb > 0) args.insert(args.end(), {"--max-result-mb", number(launch.max_result_mb)});
  if (!launch.test_faults.empty()) args.insert(args.end(), {"--test-faults", launch.test_faults});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], kChildFd);  // dup2 clears FD_CLOEXEC
  posix_spawn_file_actions_addclosefrom_np(&actions, kChildFd + 1);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none, all;
  sigemptyset(&none);
  sigfillset(&all);
  posix_spawnattr_setsigmask(&attributes, &none);     // the server blocks SIGINT/SIGTERM
  posix_spawnattr_setsigdefault(&attributes, &all);
  posix_spawnattr_setpgroup(&attributes, 0);          // a terminal's ^C goes to the server only
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF |
                                            POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_USEVFORK);
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, launch.executable.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ::close(fds[1]);
  if (rc != 0) {
    ::close(fds[0]);
    throw std::runtime_error("worker: cannot start " + launch.executable + ": " + std::strerror(rc));
  }
  std::unique_ptr<WorkerProcess> worker(new WorkerProcess(pid, fds[0]));
  std::optional<wp::Frame> ready;
  try {
    ready = worker->receive(launch.ready_timeout);
  } catch (const wp::ProtocolError&) {
    const WorkerExit exit = worker->reap();
    throw std::runtime_error("worker " + launch.executable + " ended at start with " + exit.describe());
  }
  if (!ready || ready->type != wp::Type::kReady) {
    worker->kill();
    throw std::runtime_error("worker " + launch.executable + " did not report ready");
  }
  return worker;
}

WorkerProcess::~WorkerProcess() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!exit_) reap();
}

bool WorkerProcess::alive() const {
  if (exit_ || fd_ < 0) return false;
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, 0) <= 0) return true;
  // Readable while idle means end of stream (or an error): the worker is gone.
  char byte;
  return ::recv(fd_, &byte, 1, MSG_PEEK | MSG_DONTWAIT) > 0;
}

void WorkerProcess::send(const wp::Frame& frame) {
  if (fd_ < 0) throw wp::ProtocolError("worker socket closed");
  wp::write_frame(fd_, frame);
}

std::optional<wp::Frame> WorkerProcess::receive(std::chrono::milliseconds timeout) {
  if (fd_ < 0) throw wp::ProtocolError("worker socket closed");
  return wp::read_frame(fd_, timeout);
}

WorkerExit WorkerProcess::kill() {
  if (exit_) return *exit_;
  ::kill(pid_, SIGKILL);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  exit_ = from_status(status);
  return *exit_;
}

WorkerExit WorkerProcess::reap(std::chrono::milliseconds patience) {
  if (exit_) return *exit_;
  if (fd_ >= 0) {
    ::close(fd_);  // an idle worker ends on end of stream
    fd_ = -1;
  }
  const auto until = std::chrono::steady_clock::now() + patience;
  int status = 0;
  while (true) {
    const pid_t done = ::waitpid(pid_, &status, WNOHANG);
    if (done == pid_) {
      exit_ = from_status(status);
      return *exit_;
    }
    if (done < 0 && errno != EINTR) {
      exit_ = WorkerExit{};  // not our child any more (cannot happen); nothing to wait for
      return *exit_;
    }
    if (std::chrono::steady_clock::now() >= until) return kill();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace aeroresp::server
