#pragma once
// The fixture of the HTTP service tests: a store (a SQLite file in a temporary directory, or for
// the "postgresql." ctest entries a fresh PostgreSQL schema: store_test_support.hpp), a worker pool
// (optionally with the result cache), the routes on an httplib::Server bound to a free loopback
// port, and an httplib::Client; raw_request for bytes no client library would send.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>


#include "server/http/http_service.hpp"
#include "server/store/job_store.hpp"
#include "server/http/metrics.hpp"
#include "server/store/result_cache.hpp"
#include "tests/server/store/store_test_support.hpp"
#include "server/worker/worker_pool.hpp"

namespace aeroresp::server {

using json = nlohmann::json;

inline const char* const kGrowthJob =
    R"({"kind":"growth_functions","vehicle":"saturn-c5-like","flight_time_s":70,)"
    R"("input":"step","t_end_s":0.1,"dt_s":0.001})";

class HttpServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    location_ = std::make_unique<TestStore>();
    if (!location_->skip_reason().empty()) GTEST_SKIP() << location_->skip_reason();
  }

  // cache_bytes > 0 attaches an SQLite result cache of that size to the pool and the service.
  void start(int workers, HttpServiceOptions options = {},
             const std::function<void(httplib::Server&)>& extra_routes = {}, std::int64_t cache_bytes = 0) {
    store_ = location_->open();
    WorkerPoolOptions pool_options;
    pool_options.workers = workers;
    if (cache_bytes > 0) {
      cache_ = store_->open_cache(cache_bytes);
      pool_options.cache = cache_.get();
      options.cache = cache_.get();
    }
    pool_options.on_job_event = [this](const JobEvent& e) {
      if (e.status != "running") metrics_.record_job_end(e.kind, e.status, e.duration_s);
    };
    if (options.metrics == nullptr) options.metrics = &metrics_;
    pool_ = std::make_unique<WorkerPool>(*store_, pool_options);
    service_ = std::make_unique<HttpService>(*store_, *pool_, std::move(options));
    server_ = std::make_unique<HttpServer>();
    service_->install(*server_);
    if (extra_routes) extra_routes(*server_);
    port_ = server_->bind_to_any_port("127.0.0.1");
    ASSERT_GT(port_, 0);
    thread_ = std::thread([this] { server_->listen_after_bind(); });
    client_ = std::make_unique<httplib::Client>("127.0.0.1", port_);
    client_->set_read_timeout(40, 0);
  }

  void TearDown() override {
    if (server_) server_->stop();
    if (thread_.joinable()) thread_.join();
    if (pool_) pool_->stop();
    client_.reset();
    server_.reset();
    service_.reset();
    pool_.reset();
    cache_.reset();
    store_.reset();
    location_.reset();
  }

  httplib::Result post_job(const std::string& body, const std::string& query = "",
                           httplib::Headers headers = {}) {
    return client_->Post(("/v1/jobs" + query).c_str(), headers, body, "application/json");
  }

  // Sends raw bytes and returns everything the server answers until it closes. Only headers are
  // sent for a refused body: bytes the server never reads would make its close a reset, which
  // drops the reply before it is read.
  std::string raw_request(const std::string& bytes) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    EXPECT_GE(fd, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port_));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    EXPECT_EQ(::send(fd, bytes.data(), bytes.size(), 0), static_cast<ssize_t>(bytes.size()));
    timeval timeout{3, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    std::string reply;
    char buffer[4096];
    ssize_t n;
    while ((n = ::recv(fd, buffer, sizeof buffer, 0)) > 0) reply.append(buffer, buffer + n);
    ::close(fd);
    return reply;
  }

  static void expect_problem(const httplib::Result& res, int status) {
    ASSERT_TRUE(res) << httplib::to_string(res.error());
    EXPECT_EQ(res->status, status) << res->body;
    EXPECT_EQ(res->get_header_value("Content-Type"), "application/problem+json");
    const json problem = json::parse(res->body);
    EXPECT_EQ(problem.at("status"), status);
    EXPECT_TRUE(problem.contains("type"));
    EXPECT_TRUE(problem.contains("title"));
    EXPECT_TRUE(problem.contains("detail"));
  }

  std::unique_ptr<TestStore> location_;
  std::unique_ptr<JobStore> store_;
  std::unique_ptr<CacheStore> cache_;
  Metrics metrics_;
  std::unique_ptr<WorkerPool> pool_;
  std::unique_ptr<HttpService> service_;
  std::unique_ptr<HttpServer> server_;
  std::unique_ptr<httplib::Client> client_;
  std::thread thread_;
  int port_ = -1;
};

}  // namespace aeroresp::server
