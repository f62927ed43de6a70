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

  HttpServer();

  // Binds host:port (0: any free port) and listens with `backlog` (httplib 0.11 listens with 5
  // and Debian's split build ignores CPPHTTPLIB_LISTEN_BACKLOG). The port, or -1.
  int bind_and_listen(const std::string& host, int port, int backlog = 1024);

  // The connection of the request being handled on this thread ends after its response.
  // Nothing happens outside a request of an HttpServer.
  static void close_connection_after_response();

 private:
  bool process_and_close_socket(socket_t sock) override;
};

}  // namespace aeroresp::server
