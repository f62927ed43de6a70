#pragma once
// httplib::Server with connection handling that keeps HTTP framing in step.
//
// cpp-httplib 0.11 decides keep-alive only from the request's "Connection: close" and from a
// failed write: a response that says "Connection: close" leaves the connection open, and bytes
// of a body that was refused unread are parsed as the next request (a POST refused with 401
// whose body is "GET /v1/health ..." got two answers). Its per-request read buffer also drops
// the bytes of a pipelined second request. This class replaces httplib's connection loop
// (process_and_close_socket) and keeps the library's request parsing and routing:
//
//  - one buffered stream per connection, so pipelined requests are answered in order;
//  - after each response the connection is kept only when the request's framing is exact and
//    fully consumed: a Content-Length body read to its last byte (or none at all), no
//    Transfer-Encoding, no Connection: close. Anything else -- a refusal before the body was
//    read, a request httplib could not parse, a body cut short -- ends the connection, with
//    "Connection: close" on the response;
//  - the close is a lingering one: FIN after the response, then unread input is drained for up
//    to kLingerTime, so the kernel does not answer the unread bytes with a reset that would
//    destroy the response before the client read it;
//  - the request line and headers together are limited to kMaxRequestHeadBytes;
//  - the request head and the body each have a total deadline (set_request_deadlines), not only
//    a per-read timeout that a client sending one byte at a time resets: the head of a
//    connection's first request must have arrived header_deadline after the connection was
//    accepted (time spent waiting for a free thread counts, so a backlog of stalled clients
//    drains at once when threads free up), a later request's head header_deadline after its
//    first byte, and a body body_deadline after its head. Bytes already received are read
//    whatever the deadline; a read that would have to wait past it fails, the request is
//    answered 400 (or dropped when not even its request line came) and the connection closed;
//  - the listening socket gets SO_REUSEADDR and never SO_REUSEPORT, so a second server on the
//    same port fails to bind instead of sharing the port's connections (httplib's default
//    socket options set SO_REUSEPORT).
//
// Handlers run on the connection's thread, so close_connection_after_response() can be called
// from any of them (the pre-routing handler included).

#include <chrono>
#include <cstddef>
#include <string>

#include <httplib.h>

namespace aeroresp::server {

class HttpServer : public httplib::Server {
 public:
  static constexpr std::size_t kMaxRequestHeadBytes = 64u << 10;
  static constexpr std::chrono::milliseconds kLingerTime{1000};

  static constexpr std::chrono::milliseconds kDefaultHeaderDeadline{10000};
  static constexpr std::chrono::milliseconds kDefaultBodyDeadline{60000};

  HttpServer();

  // The total time a request's head (request line and headers) and its body may take to arrive
  // (see above). Call before listening.
  void set_request_deadlines(std::chrono::milliseconds header, std::chrono::milliseconds body);
  // Connections are served by this many threads (httplib's ThreadPool, which also stamps each
  // connection with the time it was accepted for the header deadline). Call before listening.
  void set_thread_count(std::size_t threads);

  // Binds host:port (0: any free port) and listens with `backlog` (httplib 0.11 listens with 5
  // and Debian's split build ignores CPPHTTPLIB_LISTEN_BACKLOG). The port, or -1.
  int bind_and_listen(const std::string& host, int port, int backlog = 1024);

  // The connection of the request being handled on this thread ends after its response.
  // Nothing happens outside a request of an HttpServer.
  static void close_connection_after_response();

 private:
  bool process_and_close_socket(socket_t sock) override;

  std::chrono::milliseconds header_deadline_ = kDefaultHeaderDeadline;
  std::chrono::milliseconds body_deadline_ = kDefaultBodyDeadline;
};

}  // namespace aeroresp::server
