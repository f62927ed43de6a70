// The HTTP edge against hostile bytes, over real sockets on loopback: invalid UTF-8
// anywhere in a request is a 400 problem and the server keeps serving; a refusal before the
// body is read closes the connection so the body is never parsed as a request; pipelined
// requests are answered in order; bounded metrics; the bearer scheme in any case.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

#include "api/validation/utf8_text.hpp"
#include "tests/server/http/http_fixture.hpp"

namespace aeroresp::server {
namespace {

using HttpEdgeTest = HttpServiceTest;
using namespace std::chrono_literals;

const std::string kHealthRequest = "GET /v1/health HTTP/1.1\r\nHost: x\r\n\r\n";

struct RawReply {
  std::string bytes;
  bool closed = false;  // the server ended the connection (EOF), rather than going quiet

  // The status lines of the responses, in order.
  std::vector<int> statuses() const {
    std::vector<int> out;
    std::size_t at = 0;
    while ((at = bytes.find("HTTP/1.1 ", at)) != std::string::npos) {
      if (at == 0 || bytes.compare(at - 2, 2, "\r\n") == 0 || bytes[at - 1] == '}') {
        out.push_back(std::stoi(bytes.substr(at + 9, 3)));
      }
      at += 9;
    }
    return out;
  }
};

// Sends `bytes` on a fresh connection and reads until the server closes it or stays quiet for
// `quiet`. half_close: shutdown(SHUT_WR) after sending, as `nc -N` does.
RawReply raw_exchange(int port, const std::string& bytes, std::chrono::milliseconds quiet = 1500ms,
                  bool half_close = false) {
  RawReply reply;
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  EXPECT_GE(fd, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;  // the server may close before reading everything: that is the point
    sent += static_cast<std::size_t>(n);
  }
  if (half_close) ::shutdown(fd, SHUT_WR);
  char buffer[8192];
  while (true) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(quiet.count())) <= 0) break;
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) {
      reply.closed = true;
      break;
    }
    reply.bytes.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return reply;
}

std::string post(const std::string& target, const std::string& body, const std::string& extra_headers = "") {
  return "POST " + target + " HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n" + extra_headers +
         "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}

void expect_alive(httplib::Client& client) {
  const httplib::Result health = client.Get("/v1/health");
  ASSERT_TRUE(health) << httplib::to_string(health.error());
  EXPECT_EQ(health->status, 200);
}

// ---- every byte is safe ---------------------------------------------------------------------

// Each of these once aborted the server (type_error.316 in the JSON
// encoder) or answered 500 with the library's text.
TEST_F(HttpEdgeTest, InvalidUtf8InPathsAndQueriesIs400AndTheServerLives) {
  HttpServiceOptions options;
  options.token = "s3cret";
  start(0, options);
  const std::string auth = "Authorization: Bearer s3cret\r\n";
  const char* const targets[] = {
      "/dashboard/%ff",         "/v1/jobs/%ff",           "/v1/schemas/%ff",      "/v1/nope%ff",
      "/v1/jobs/abc/plots/%ff.svg", "/v1/vehicles/%c3%28", "/v1/winds/%ff",       "/v1/surfaces/%ff",
      "/v1/jobs?status=%ff",    "/v1/jobs?kind=%ff",      "/v1/jobs/abc/result.csv?table=%ff",
      "/v1/jobs?%ff=1",         "/v1/vehicles/\xff",      "/v1/jobs/%ed%a0%80",
  };
  for (const char* target : targets) {
    for (const bool with_token : {false, true}) {
      const RawReply r = raw_exchange(
          port_, std::string("GET ") + target + " HTTP/1.1\r\nHost: x\r\n" + (with_token ? auth : "") + "\r\n");
      ASSERT_EQ(r.statuses(), std::vector<int>{400}) << target << "\n" << r.bytes;
      EXPECT_NE(r.bytes.find("application/problem+json"), std::string::npos) << target;
      EXPECT_NE(r.bytes.find("invalid-utf8"), std::string::npos) << target;
      EXPECT_TRUE(api::is_valid_utf8(r.bytes)) << target;
    }
  }
  const RawReply header = raw_exchange(port_, "GET /v1/health HTTP/1.1\r\nHost: x\r\nX-Name: \xff\xfe\r\n\r\n");
  EXPECT_EQ(header.statuses(), std::vector<int>{400}) << header.bytes;
  expect_alive(*client_);
}

TEST_F(HttpEdgeTest, InvalidUtf8BodyIs400NamingTheByte) {
  start(0);
  const httplib::Result res = post_job("{\"kind\":\"\xff\"}");
  expect_problem(res, 400);
  EXPECT_NE(res->body.find("byte 10"), std::string::npos) << res->body;
  EXPECT_EQ(res->body.find("json.exception"), std::string::npos) << res->body;
  expect_alive(*client_);
}

TEST_F(HttpEdgeTest, EchoedNamesAreBounded) {
  start(0);
  const std::string name(4000, 'v');
  const httplib::Result vehicle = client_->Get(("/v1/vehicles/" + name).c_str());
  expect_problem(vehicle, 404);
  EXPECT_LT(vehicle->body.size(), 600u) << vehicle->body.size();
  // A schema violation under a 100 kB key: the pointer comes back cut, not whole.
  const std::string key(100000, 'k');
  const httplib::Result job = post_job(R"({"kind":"growth_functions","vehicle":"saturn-c5-like",")" + key + R"(":1})");
  ASSERT_TRUE(job);
  EXPECT_GE(job->status, 400);
  EXPECT_LT(job->body.size(), 4000u) << job->body.substr(0, 300);
}

TEST_F(HttpEdgeTest, EscapedExceptionTextStaysInTheLog) {
  start(0, {}, [](httplib::Server& server) {
    server.Get("/boom", [](const httplib::Request&, httplib::Response&) {
      throw std::runtime_error("[json.exception.type_error.316] secret library text");
    });
  });
  const httplib::Result res = client_->Get("/boom");
  expect_problem(res, 500);
  EXPECT_EQ(res->body.find("secret library text"), std::string::npos) << res->body;
  EXPECT_NE(res->body.find("internal error"), std::string::npos) << res->body;
}

// ---- framing -----------------------------------------------------------------------------------

// A POST refused before its body is read, whose body is a complete
// request. One response, "Connection: close", and the connection really ends.
TEST_F(HttpEdgeTest, RefusalBeforeTheBodyClosesTheConnection) {
  HttpServiceOptions options;
  options.token = "s3cret";
  options.max_body_bytes = 1000;
  start(0, options);
  const std::string auth = "Authorization: Bearer s3cret\r\n";
  struct Case {
    const char* what;
    std::string bytes;
    int status;
  };
  const std::vector<Case> cases = {
      {"401 without a token", post("/v1/jobs", kHealthRequest), 401},
      {"400 two lengths", "POST /v1/jobs HTTP/1.1\r\nHost: x\r\n" + auth + "Content-Length: 37\r\nContent-Length: 37\r\n\r\n" + kHealthRequest, 400},
      {"411 chunked", "POST /v1/jobs HTTP/1.1\r\nHost: x\r\n" + auth + "Transfer-Encoding: chunked\r\n\r\n" + kHealthRequest, 411},
      {"411 no length", "POST /v1/jobs HTTP/1.1\r\nHost: x\r\n" + auth + "\r\n" + kHealthRequest, 411},
      {"413 from the header", post("/v1/jobs", std::string(1001, ' ') , auth), 413},
      {"415 gzip", post("/v1/jobs", kHealthRequest, auth + "Content-Encoding: gzip\r\n"), 415},
      {"400 invalid UTF-8", post("/v1/jobs?x=%ff", kHealthRequest, auth), 400},
      {"501 TRACE", "TRACE /v1/health HTTP/1.1\r\nHost: x\r\nContent-Length: 37\r\n\r\n" + kHealthRequest, 501},
  };
  for (const Case& c : cases) {
    const RawReply r = raw_exchange(port_, c.bytes);
    EXPECT_EQ(r.statuses(), std::vector<int>{c.status}) << c.what << "\n" << r.bytes;
    EXPECT_TRUE(r.closed) << c.what;
    EXPECT_NE(r.bytes.find("Connection: close"), std::string::npos) << c.what;
    EXPECT_EQ(r.bytes.find("Keep-Alive"), std::string::npos) << c.what;
  }
  EXPECT_EQ(store_->queue_depth(), 0u);
  expect_alive(*client_);
}

TEST_F(HttpEdgeTest, ABodyTheRouteReadKeepsTheConnection) {
  start(0);
  // Malformed JSON: 400 after the body was read to its end; the next request is served.
  const RawReply r = raw_exchange(port_, post("/v1/jobs", "{not json") + kHealthRequest, 1000ms);
  EXPECT_EQ(r.statuses(), (std::vector<int>{400, 200})) << r.bytes;
}

TEST_F(HttpEdgeTest, PipelinedRequestsAreAnsweredInOrder) {
  start(0);
  const RawReply r = raw_exchange(port_,
                              kHealthRequest + "GET /v1/nope HTTP/1.1\r\nHost: x\r\n\r\n" + kHealthRequest +
                                  "GET /v1/vehicles HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
  EXPECT_EQ(r.statuses(), (std::vector<int>{200, 404, 200, 200})) << r.bytes;
  EXPECT_NE(r.bytes.rfind("saturn-c5-like"), std::string::npos);
  EXPECT_TRUE(r.closed);
}

TEST_F(HttpEdgeTest, BodyOnAGetIsNeverParsedAsARequest) {
  start(0);
  const RawReply r = raw_exchange(port_, "GET /v1/health HTTP/1.1\r\nHost: x\r\nContent-Length: 37\r\n\r\n" + kHealthRequest);
  EXPECT_EQ(r.statuses(), std::vector<int>{200}) << r.bytes;
  EXPECT_TRUE(r.closed);
}

TEST_F(HttpEdgeTest, UnparsableRequestsEndTheConnection) {
  start(0);
  const RawReply garbage = raw_exchange(port_, "\x01\xff / HTTP/1.1\r\nHost: x\r\n\r\n" + kHealthRequest);
  EXPECT_EQ(garbage.statuses(), std::vector<int>{400}) << garbage.bytes;
  EXPECT_TRUE(garbage.closed);
  // A header section beyond 64 KiB is cut off: no second request comes out of it.
  std::string head = "GET /v1/health HTTP/1.1\r\nHost: x\r\n";
  while (head.size() < HttpServer::kMaxRequestHeadBytes + 4096) head += "X-Filler: " + std::string(1000, 'f') + "\r\n";
  const RawReply big = raw_exchange(port_, head + "\r\n" + kHealthRequest);
  EXPECT_LE(big.statuses().size(), 1u) << big.bytes.substr(0, 200);
  if (!big.statuses().empty()) EXPECT_EQ(big.statuses().front(), 400);
  EXPECT_TRUE(big.closed);
  expect_alive(*client_);
}

TEST_F(HttpEdgeTest, AHalfClosedClientGetsItsResponse) {
  start(0);
  const RawReply r = raw_exchange(port_, kHealthRequest, 1500ms, true);
  EXPECT_EQ(r.statuses(), std::vector<int>{200}) << r.bytes;
  EXPECT_TRUE(r.closed);
}

// ---- authentication and metrics --------------------------------------------------------------

TEST_F(HttpEdgeTest, BearerSchemeIsCaseInsensitive) {
  HttpServiceOptions options;
  options.token = "s3cret";
  start(0, options);
  for (const char* header : {"bearer s3cret", "BEARER s3cret", "Bearer   s3cret"}) {
    const httplib::Result res = client_->Get("/v1/vehicles", {{"Authorization", header}});
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 200) << header;
  }
  for (const char* header : {"bearers3cret", "Basic s3cret", "bearer s3cre", "bearer "}) {
    expect_problem(client_->Get("/v1/vehicles", {{"Authorization", header}}), 401);
  }
}

TEST_F(HttpEdgeTest, MetricsNeedTheTokenUnlessPublic) {
  HttpServiceOptions options;
  options.token = "s3cret";
  start(0, options);
  expect_problem(client_->Get("/metrics"), 401);
  const httplib::Result ok = client_->Get("/metrics", {{"Authorization", "Bearer s3cret"}});
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200);
}

TEST_F(HttpEdgeTest, MetricsCanBePublic) {
  HttpServiceOptions options;
  options.token = "s3cret";
  options.metrics_public = true;
  start(0, options);
  const httplib::Result ok = client_->Get("/metrics");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200);
  expect_problem(client_->Get("/v1/jobs"), 401);
}

// Each method string once made a new series, written raw: the label set must stay bounded.
TEST_F(HttpEdgeTest, MetricsStayBoundedAndWellFormed) {
  start(0);
  for (int i = 0; i < 50; ++i) {
    raw_exchange(port_, "M" + std::to_string(i) + "\x01\xff /v1/health HTTP/1.1\r\nHost: x\r\n\r\n", 300ms);
    raw_exchange(port_, "GET /v1/random-" + std::to_string(i) + " HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n", 300ms);
  }
  const httplib::Result res = client_->Get("/metrics");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  EXPECT_TRUE(api::is_valid_utf8(res->body));
  EXPECT_EQ(res->body.find('\x01'), std::string::npos);
  std::size_t request_series = 0;
  std::size_t at = 0;
  while ((at = res->body.find("\naeroresp_http_requests_total{", at)) != std::string::npos) {
    ++request_series;
    const std::size_t end = res->body.find('\n', at + 1);
    const std::string line = res->body.substr(at + 1, end - at - 1);
    EXPECT_TRUE(line.find("method=\"GET\"") != std::string::npos || line.find("method=\"other\"") != std::string::npos)
        << line;
    at = end;
  }
  EXPECT_LE(request_series, 4u) << res->body;  // (other, other, 400), (other, GET, 404), (/metrics ...)
}

TEST(MetricsLabels, UnknownMethodsAreOther) {
  EXPECT_EQ(method_label("GET"), "GET");
  EXPECT_EQ(method_label("DELETE"), "DELETE");
  EXPECT_EQ(method_label("get"), "other");
  EXPECT_EQ(method_label("\x01\xff"), "other");
}

}  // namespace
}  // namespace aeroresp::server
