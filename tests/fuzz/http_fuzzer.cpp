// libFuzzer target: raw request bytes -> a real aeroresp HTTP server in this process,
// on a loopback socket (HttpServer's connection loop, httplib's parser, HttpService's checks and
// routes over a SQLite store in a temporary directory, no workers).
//
// Each input is sent on a new connection, which the client then half-closes; the server must
// answer and close the connection on its own (no hang), and
//  - everything it sends is valid UTF-8 (every body is text: JSON, problems, the dashboard,
//    CSV, YAML; headers are ASCII), so no client byte came back unchecked;
//  - no response is an "internal" problem: no input may look like a server fault;
//  - GET /v1/health still answers 200 (checked every 64 inputs).
// A crash, a sanitizer report or a hang in the server is libFuzzer's to report.

#include <arpa/inet.h>
#include <errno.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <thread>

#include "api/validation/utf8_text.hpp"
#include "server/http/http_server.hpp"
#include "server/http/http_service.hpp"
#include "server/store/job_store.hpp"
#include "server/store/sqlite/sqlite_job_store.hpp"
#include "server/worker/worker_pool.hpp"

namespace {

using namespace aeroresp::server;

constexpr int kAnswerTimeoutMs = 5000;

[[noreturn]] void report(const std::string& what, std::string_view input, std::string_view reply) {
  std::fprintf(stderr, "http_fuzzer: %s\ninput (%zu bytes): %.*s\nreply (%zu bytes): %.*s\n", what.c_str(),
               input.size(), static_cast<int>(std::min<std::size_t>(input.size(), 2000)), input.data(), reply.size(),
               static_cast<int>(std::min<std::size_t>(reply.size(), 2000)), reply.data());
  std::abort();
}

// The server lives for the whole run (never destroyed: the fuzzer exits from its own loop).
struct InProcessServer {
  std::filesystem::path dir;
  JobStore* store = nullptr;
  WorkerPool* pool = nullptr;
  HttpService* service = nullptr;
  HttpServer* server = nullptr;
  int port = -1;

  InProcessServer() {
    dir = std::filesystem::temp_directory_path() / ("aeroresp-http-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    store = new SqliteJobStore((dir / "jobs.db").string());
    WorkerPoolOptions pool_options;
    pool_options.workers = 0;  // jobs stay queued: the fuzzer tests the edge, not the physics
    pool = new WorkerPool(*store, pool_options);
    HttpServiceOptions options;
    options.token = "fuzz-token";
    options.max_body_bytes = 64u << 10;
    options.max_wait_s = 0.01;         // ?wait= cannot hold the connection
    options.max_event_streams = 0;     // nor can an event stream (503)
    options.max_queued_jobs = 200;     // the database stays small (429 beyond)
    service = new HttpService(*store, *pool, options);
    server = new HttpServer();
    server->new_task_queue = [] { return new httplib::ThreadPool(4); };
    service->install(*server);
    port = server->bind_and_listen("127.0.0.1", 0);
    if (port <= 0) {
      std::fprintf(stderr, "http_fuzzer: cannot listen\n");
      std::abort();
    }
    std::thread([this] { server->listen_after_bind(); }).detach();
  }
};

InProcessServer& instance() {
  static InProcessServer* s = new InProcessServer();
  return *s;
}

// Sends the bytes, half-closes, reads until the server closes. Empty optional: no close in time.
bool exchange(int port, std::string_view bytes, std::string& reply) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return true;  // out of descriptors is not the server's fault
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    ::close(fd);
    return true;
  }
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the server closed early (a refusal): what it sent is still checked
    sent += static_cast<std::size_t>(n);
  }
  ::shutdown(fd, SHUT_WR);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(kAnswerTimeoutMs);
  char buffer[16384];
  bool closed = false;
  while (!closed) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    pollfd p{fd, POLLIN, 0};
    // libFuzzer's SIGALRM (its -timeout watchdog, every few seconds) interrupts poll and recv:
    // EINTR is not a timeout. Treating it as one made every mutating run report a "stall" after
    // 4,000-15,000 inputs (strace, 2026-12-16: poll returned EINTR 0.6 ms into its 5 s).
    const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) break;
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      closed = true;
    } else {
      reply.append(buffer, static_cast<std::size_t>(n));
    }
  }
  ::close(fd);
  return closed;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static std::uint64_t runs = 0;
  InProcessServer& s = instance();
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string reply;
  if (!exchange(s.port, input, reply)) report("the server neither answered nor closed within 5 s", input, reply);
  if (!aeroresp::api::is_valid_utf8(reply)) report("the reply is not valid UTF-8", input, reply);
  // Quotes unescaped: text echoed from the request inside a JSON string cannot produce this.
  if (reply.find("\"type\":\"https://aeroresp.dev/problems/internal\"") != std::string::npos) {
    report("an internal-error problem for client input", input, reply);
  }
  if (++runs % 64 == 0) {
    std::string health;
    exchange(s.port, "GET /v1/health HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n", health);
    if (health.rfind("HTTP/1.1 200 ", 0) != 0) report("GET /v1/health failed after this input", input, health);
  }
  return 0;
}
