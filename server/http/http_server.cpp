#include "server/http/http_server.hpp"

#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <limits>
#include <cctype>
#include <functional>
#include <optional>

namespace aeroresp::server {
namespace {

using Clock = std::chrono::steady_clock;

int timeout_milliseconds(time_t sec, time_t usec) {
  const long long ms = static_cast<long long>(sec) * 1000 + static_cast<long long>(usec) / 1000;
  return static_cast<int>(std::clamp<long long>(ms, 0, std::numeric_limits<int>::max()));
}

// poll() for one event, retried on EINTR; > 0 when the socket is ready (or in error: the
// following recv/send reports it), 0 on timeout.
int wait_for(socket_t sock, short events, int timeout_ms) {
  pollfd p{sock, events, 0};
  int n;
  do {
    n = ::poll(&p, 1, timeout_ms);
  } while (n < 0 && errno == EINTR);
  return n;
}

void address_of(const sockaddr_storage& address, std::string& ip, int& port) {
  char host[NI_MAXHOST] = {};
  const socklen_t length = address.ss_family == AF_INET6 ? sizeof(sockaddr_in6) : sizeof(sockaddr_in);
  if (::getnameinfo(reinterpret_cast<const sockaddr*>(&address), length, host, sizeof host, nullptr, 0,
                    NI_NUMERICHOST) == 0) {
    ip = host;
  }
  if (address.ss_family == AF_INET) {
    port = ntohs(reinterpret_cast<const sockaddr_in&>(address).sin_port);
  } else if (address.ss_family == AF_INET6) {
    port = ntohs(reinterpret_cast<const sockaddr_in6&>(address).sin6_port);
  }
}

// One connection's byte stream, kept across its requests: bytes read ahead (the start of a
// pipelined next request) stay in the buffer for the next request instead of being dropped with
// a per-request stream. Counts what it hands out, so the connection loop can tell whether a
// request's body was read to its end, and limits the bytes of a request head.
class ConnectionStream final : public httplib::Stream {
 public:
  ConnectionStream(socket_t sock, int read_timeout_ms, int write_timeout_ms)
      : sock_(sock), read_timeout_ms_(read_timeout_ms), write_timeout_ms_(write_timeout_ms) {}

  bool is_readable() const override { return buffered() > 0 || wait_for(sock_, POLLIN, read_wait_ms()) > 0; }

  // As httplib's: writable within the timeout and the peer has not closed (content providers
  // ask this to notice a client that went away).
  bool is_writable() const override { return wait_for(sock_, POLLOUT, write_timeout_ms_) > 0 && peer_alive(); }

  ssize_t read(char* ptr, std::size_t size) override {
    if (head_limit_) {
      if (consumed_ >= *head_limit_) return -1;  // request line and headers too long
      size = std::min<std::uint64_t>(size, *head_limit_ - consumed_);
    }
    if (buffered() > 0) {
      const std::size_t n = std::min(size, buffered());
      std::memcpy(ptr, buffer_.data() + begin_, n);
      begin_ += n;
      consumed_ += n;
      return static_cast<ssize_t>(n);
    }
    if (wait_for(sock_, POLLIN, read_wait_ms()) <= 0) return -1;  // timed out, or past the deadline
    if (size >= buffer_.size()) {  // a large body read: straight into the caller's buffer
      const ssize_t n = receive(ptr, size);
      if (n > 0) consumed_ += static_cast<std::uint64_t>(n);
      return n;
    }
    const ssize_t n = receive(buffer_.data(), buffer_.size());
    if (n <= 0) return n;
    begin_ = 0;
    end_ = static_cast<std::size_t>(n);
    return read(ptr, size);
  }

  ssize_t write(const char* ptr, std::size_t size) override {
    // No peer_alive() here (unlike httplib): a client that half-closed after its request still
    // gets the response.
    if (wait_for(sock_, POLLOUT, write_timeout_ms_) <= 0) return -1;
    ssize_t n;
    do {
      n = ::send(sock_, ptr, size, MSG_NOSIGNAL);
    } while (n < 0 && errno == EINTR);
    return n;
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    if (::getpeername(sock_, reinterpret_cast<sockaddr*>(&address), &length) == 0) address_of(address, ip, port);
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    if (::getsockname(sock_, reinterpret_cast<sockaddr*>(&address), &length) == 0) address_of(address, ip, port);
  }
  socket_t socket() const override { return sock_; }

  std::size_t buffered() const { return end_ - begin_; }
  std::uint64_t consumed() const { return consumed_; }
  void begin_head(std::size_t limit) { head_limit_ = consumed_ + limit; }
  void end_head() { head_limit_.reset(); }
  // Reads that would wait past `deadline` fail (bytes already received are still read).
  void set_deadline(std::optional<Clock::time_point> deadline) { deadline_ = deadline; }

 private:
  ssize_t receive(char* into, std::size_t size) {
    ssize_t n;
    do {
      n = ::recv(sock_, into, size, 0);
    } while (n < 0 && errno == EINTR);
    return n;
  }

  // How long a read may wait for bytes: the per-read timeout, cut to what is left of the
  // deadline (0 past it: only bytes already there are read).
  int read_wait_ms() const {
    if (!deadline_) return read_timeout_ms_;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*deadline_ - Clock::now()).count();
    return static_cast<int>(std::clamp<long long>(left, 0, read_timeout_ms_));
  }

  bool peer_alive() const {
    if (wait_for(sock_, POLLIN, 0) == 0) return true;
    char byte;
    const ssize_t n = ::recv(sock_, &byte, 1, MSG_PEEK | MSG_DONTWAIT);
    return n > 0 || (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR));
  }

  socket_t sock_;
  int read_timeout_ms_, write_timeout_ms_;
  std::array<char, 16384> buffer_{};
  std::size_t begin_ = 0, end_ = 0;
  std::uint64_t consumed_ = 0;
  std::optional<std::uint64_t> head_limit_;
  std::optional<Clock::time_point> deadline_;
};

// When the connection being served on this thread was accepted (set by StampedThreadPool).
thread_local std::optional<Clock::time_point> connection_accepted_at;

// httplib's ThreadPool, with each connection stamped with its accept time: the header deadline
// of a connection that waited for a thread counts from then.
class StampedThreadPool final : public httplib::TaskQueue {
 public:
  explicit StampedThreadPool(std::size_t threads) : pool_(threads) {}
  void enqueue(std::function<void()> fn) override {
    const Clock::time_point accepted = Clock::now();
    pool_.enqueue([fn = std::move(fn), accepted] {
      connection_accepted_at = accepted;
      fn();
      connection_accepted_at.reset();
    });
  }
  void shutdown() override { pool_.shutdown(); }

 private:
  httplib::ThreadPool pool_;
};

bool has_close_token(const std::string& connection) {
  // "Connection: close" (any case, possibly among other tokens, RFC 9110 §7.6.1).
  std::string lower(connection);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::size_t at = 0;
  while ((at = lower.find("close", at)) != std::string::npos) {
    const bool starts = at == 0 || lower[at - 1] == ',' || lower[at - 1] == ' ' || lower[at - 1] == '\t';
    const std::size_t end = at + 5;
    const bool ends = end == lower.size() || lower[end] == ',' || lower[end] == ' ' || lower[end] == '\t';
    if (starts && ends) return true;
    at = end;
  }
  return false;
}

// The length of the body as the request frames it: Content-Length exactly once and digits
// only, or neither Content-Length nor Transfer-Encoding (no body). Nothing when the framing is
// anything else: the connection cannot be trusted past this request.
std::optional<std::uint64_t> framed_body_length(const httplib::Request& req) {
  if (req.has_header("Transfer-Encoding")) return std::nullopt;
  const std::size_t count = req.get_header_value_count("Content-Length");
  if (count == 0) return 0;
  if (count > 1) return std::nullopt;
  const std::string value = req.get_header_value("Content-Length");
  if (value.empty() || value.size() > 18) return std::nullopt;
  std::uint64_t length = 0;
  for (const char c : value) {
    if (c < '0' || c > '9') return std::nullopt;
    length = length * 10 + static_cast<std::uint64_t>(c - '0');
  }
  return length;
}

// What the connection loop knows about the request being served on this thread.
struct ConnectionState {
  ConnectionStream* stream = nullptr;
  std::chrono::milliseconds body_deadline{0};
  bool headers_parsed = false;
  bool close_requested = false;
  std::uint64_t body_start = 0;
  std::optional<std::uint64_t> body_length;

  void start_request() {
    headers_parsed = false;
    close_requested = false;
    body_start = 0;
    body_length.reset();
  }

  void on_headers(const httplib::Request& req) {
    headers_parsed = true;
    stream->end_head();
    stream->set_deadline(Clock::now() + body_deadline);
    body_start = stream->consumed();
    body_length = framed_body_length(req);
    if (has_close_token(req.get_header_value("Connection"))) close_requested = true;
  }

  // True unless the request was parsed, framed exactly and its body consumed to the byte.
  bool must_close() const {
    if (close_requested || !headers_parsed || !body_length) return true;
    return stream->consumed() - body_start != *body_length;
  }
};

thread_local ConnectionState* current_connection = nullptr;

void lingering_close(socket_t sock) {
  ::shutdown(sock, SHUT_WR);  // FIN after the response
  const auto deadline = Clock::now() + HttpServer::kLingerTime;
  std::array<char, 16384> sink{};
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0 || wait_for(sock, POLLIN, static_cast<int>(left)) <= 0) break;
    ssize_t n;
    do {
      n = ::recv(sock, sink.data(), sink.size(), 0);
    } while (n < 0 && errno == EINTR);
    if (n <= 0) break;  // the client closed too (or reset): nothing left to protect
  }
  ::close(sock);
}

}  // namespace

HttpServer::HttpServer() {
  set_thread_count(CPPHTTPLIB_THREAD_POOL_COUNT);
  set_socket_options([](socket_t sock) {
    // Restarts can bind while old connections sit in TIME_WAIT; without SO_REUSEPORT a second
    // listener on the port is refused (EADDRINUSE) instead of splitting its connections.
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  set_post_routing_handler([](const httplib::Request&, httplib::Response& res) {
    // Runs just before the status line is written: say so when this response ends the connection.
    if (current_connection != nullptr && current_connection->must_close()) {
      res.headers.erase("Keep-Alive");
      res.headers.erase("Connection");
      res.set_header("Connection", "close");
    }
  });
}

void HttpServer::set_request_deadlines(std::chrono::milliseconds header, std::chrono::milliseconds body) {
  header_deadline_ = header;
  body_deadline_ = body;
}

void HttpServer::set_thread_count(std::size_t threads) {
  new_task_queue = [threads] { return new StampedThreadPool(std::max<std::size_t>(1, threads)); };
}

int HttpServer::bind_and_listen(const std::string& host, int port, int backlog) {
  const int bound = port == 0 ? bind_to_any_port(host) : (bind_to_port(host, port) ? port : -1);
  if (bound < 0) return -1;
  // Linux raises the backlog of a listening socket in place.
  const socket_t sock = svr_sock_;
  if (sock != INVALID_SOCKET) ::listen(sock, backlog);
  return bound;
}

void HttpServer::close_connection_after_response() {
  if (current_connection != nullptr) current_connection->close_requested = true;
}

bool HttpServer::process_and_close_socket(socket_t sock) {
  ConnectionStream stream(sock, timeout_milliseconds(read_timeout_sec_, read_timeout_usec_),
                          timeout_milliseconds(write_timeout_sec_, write_timeout_usec_));
  ConnectionState state;
  state.stream = &stream;
  state.body_deadline = body_deadline_;
  current_connection = &state;
  const std::size_t max_requests = std::max<std::size_t>(1, keep_alive_max_count_);
  // The first request's head is due header_deadline_ after the accept (a wait for a thread
  // included); a later one's after its first byte.
  const Clock::time_point accepted = connection_accepted_at.value_or(Clock::now());

  bool ok = false;
  bool linger = false;
  for (std::size_t served = 0; served < max_requests; ++served) {
    // The next request: already buffered, or wait for it (idle keep-alive) in slices, so a
    // stopping server is noticed within 100 ms. The first one may not wait past its deadline.
    int idle_ms = timeout_milliseconds(keep_alive_timeout_sec_, 0);
    if (served == 0) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(accepted + header_deadline_ - Clock::now()).count();
      idle_ms = static_cast<int>(std::clamp<long long>(left, 0, idle_ms));
    }
    bool ready = stream.buffered() > 0 || wait_for(sock, POLLIN, 0) > 0;
    for (int waited = 0; !ready && waited < idle_ms && svr_sock_ != INVALID_SOCKET; waited += 100) {
      ready = wait_for(sock, POLLIN, std::min(100, idle_ms - waited)) > 0;
    }
    if (!ready || svr_sock_ == INVALID_SOCKET) break;

    state.start_request();
    stream.set_deadline((served == 0 ? accepted : Clock::now()) + header_deadline_);
    stream.begin_head(kMaxRequestHeadBytes);
    const bool last = served + 1 == max_requests;
    bool connection_closed = false;
    ok = process_request(stream, last, connection_closed,
                         [&state](httplib::Request& req) { state.on_headers(req); });
    stream.set_deadline(std::nullopt);
    if (!ok) break;  // the client went away, or a write failed: nothing to protect
    if (connection_closed || last || state.must_close()) {
      linger = true;
      break;
    }
  }
  current_connection = nullptr;
  if (linger) {
    lingering_close(sock);
  } else {
    ::shutdown(sock, SHUT_RDWR);
    ::close(sock);
  }
  return ok;
}

}  // namespace aeroresp::server
