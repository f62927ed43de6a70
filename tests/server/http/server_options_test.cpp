// aeroresp-server's option table: both value forms, every option from its
// AERORESP_* variable, --help listing them with defaults. The binary itself is run too.

#include "server/http/server_options.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <tuple>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

using aeroresp::api::CommandLineError;
using aeroresp::server::parse_server_command_line;
using aeroresp::server::ServerOptions;

struct ServerEnvironment {
  std::map<std::string, std::string> values;
  const char* operator()(const char* name) const {
    const auto it = values.find(name);
    return it == values.end() ? nullptr : it->second.c_str();
  }
};

ServerOptions parse_server_options(const std::vector<std::string>& args, const ServerEnvironment& env = {}) {
  return parse_server_command_line(args, env).options;
}

TEST(ServerOptions, BothValueFormsForEveryOption) {
  const std::vector<std::string> separate{"--port", "9001", "--host", "0.0.0.0", "--db", "/tmp/x.db",
                                          "--workers", "3", "--token", "s3cret", "--cache-mb", "12",
                                          "--grace-s", "1.5", "--cors-origin", "*", "--max-queue", "50",
                                          "--http-threads", "8", "--max-streams", "2"};
  std::vector<std::string> equals;
  for (std::size_t i = 0; i < separate.size(); i += 2) equals.push_back(separate[i] + "=" + separate[i + 1]);
  for (const auto& args : {separate, equals}) {
    const ServerOptions o = parse_server_options(args);
    EXPECT_EQ(o.port, 9001);
    EXPECT_EQ(o.host, "0.0.0.0");
    EXPECT_EQ(o.db, "/tmp/x.db");
    EXPECT_EQ(o.workers, 3);
    EXPECT_EQ(o.token, "s3cret");
    EXPECT_EQ(o.cache_mb, 12);
    EXPECT_DOUBLE_EQ(o.grace_s, 1.5);
    EXPECT_EQ(o.cors_origin, "*");
    EXPECT_EQ(o.max_queue, 50);
    EXPECT_EQ(o.http_threads, 8);
    EXPECT_EQ(o.max_streams, 2);
  }
}

// Every row of the table has a variable, and setting it changes the option: one generic loop,
// so an option added later without a working variable fails here.
TEST(ServerOptions, EveryOptionComesFromItsVariable) {
  ServerOptions scratch = aeroresp::server::default_server_options();
  const std::map<std::string, std::string> sample{
      {"port", "9002"},  {"host", "::1"},        {"db", "a.db"},         {"workers", "5"},
      {"token", "t"},    {"cache-mb", "7"},      {"grace-s", "2"},      {"cors-origin", "https://d.example"},
      {"max-queue", "9"}, {"http-threads", "16"}, {"max-streams", "3"},
      {"store", "postgresql://u@db:5432/jobs"}, {"node", "node-7"}, {"lease-s", "4.5"},
      {"job-memory-mb", "512"}, {"job-cpu-s", "5"}, {"job-wall-s", "60"}, {"max-attempts", "3"},
      {"test-worker-faults", R"([{"match":{"kind":"x"},"action":"segv"}])"}, {"metrics-public", "true"},
      {"max-job-cost", "1e9"}, {"max-result-mb", "100"}, {"shard-profiles", "25"}, {"max-waits", "5"},
      {"header-deadline-s", "2.5"}, {"body-deadline-s", "7"}, {"worker-silence-s", "5"}};
  for (const auto& row : aeroresp::server::server_option_table(scratch)) {
    ASSERT_EQ(row.env.rfind("AERORESP_", 0), 0u) << "--" << row.name << " has no AERORESP_* variable";
    EXPECT_FALSE(row.help.empty()) << row.name;
    EXPECT_FALSE(row.default_text.empty()) << row.name;
    const auto value = sample.find(row.name);
    if (value == sample.end()) {
      ADD_FAILURE() << "--" << row.name << " has no sample value in this test: add one";
      continue;
    }
    const ServerOptions from_env = parse_server_options({}, ServerEnvironment{{{row.env, value->second}}});
    const ServerOptions from_args = parse_server_options({"--" + row.name + "=" + value->second});
    const ServerOptions defaults = parse_server_options({});
    // The variable and the option land in the same field, and that field differs from the default.
    const auto fields = [](const ServerOptions& o) {
      return std::tuple(o.port, o.host, o.db, o.workers, o.token, o.cache_mb, o.grace_s, o.cors_origin,
                        o.max_queue, o.http_threads, o.max_streams, o.store, o.node, o.lease_s,
                        o.job_memory_mb, o.job_cpu_s, o.job_wall_s, o.max_attempts, o.test_worker_faults,
                        o.metrics_public, o.job_limits.max_work, o.job_limits.max_result_bytes, o.shard_profiles,
                        o.max_waits, o.header_deadline_s, o.body_deadline_s, o.worker_silence_s);
    };
    EXPECT_EQ(fields(from_env), fields(from_args)) << row.env;
    EXPECT_NE(fields(from_env), fields(defaults)) << row.env;
  }
}

TEST(ServerOptions, LongPollsDefaultToAQuarterOfTheHttpThreads) {
  EXPECT_EQ(parse_server_options({}).max_waits, 16);
  EXPECT_EQ(parse_server_options({"--http-threads=8"}).max_waits, 2);
  EXPECT_EQ(parse_server_options({"--max-waits=3"}).max_waits, 3);
  // A default never makes a valid thread and stream count invalid; an explicit value may.
  EXPECT_EQ(parse_server_options({"--http-threads=5", "--max-streams=4"}).max_waits, 0);
  EXPECT_THROW(parse_server_options({"--http-threads=5", "--max-streams=4", "--max-waits=1"}), CommandLineError);
  EXPECT_DOUBLE_EQ(parse_server_options({}).header_deadline_s, 10.0);
  EXPECT_DOUBLE_EQ(parse_server_options({}).body_deadline_s, 60.0);
}

TEST(ServerOptions, MetricsPublicIsAFlag) {
  EXPECT_FALSE(parse_server_options({}).metrics_public);
  EXPECT_TRUE(parse_server_options({"--metrics-public"}).metrics_public);
  EXPECT_FALSE(parse_server_options({"--metrics-public=false"}).metrics_public);
}

TEST(ServerOptions, CommandLineWinsOverEnvironment) {
  const ServerEnvironment env{{{"AERORESP_PORT", "7000"}, {"AERORESP_TOKEN", "from-env"}}};
  EXPECT_EQ(parse_server_options({}, env).port, 7000);
  EXPECT_EQ(parse_server_options({}, env).token, "from-env");
  EXPECT_EQ(parse_server_options({"--port=7001"}, env).port, 7001);
  EXPECT_EQ(parse_server_options({"--token", "from-args"}, env).token, "from-args");
}

TEST(ServerOptions, BadValuesAreRefused) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"--port=65536"}, {"--port", "-1"}, {"--workers=2000"}, {"--token="}, {"--cache-mb=x"},
           {"--grace-s=-1"}, {"--cors-origin=a\r\nb"}, {"--max-queue=0"}, {"--http-threads=1"},
           {"--max-streams=64"}, {"--port"}, {"--bogus=1"}, {"stray"}, {"--job-memory-mb=-1"}, {"--job-cpu-s=x"},
           {"--job-wall-s=-2"}, {"--max-attempts=0"}, {"--store="}, {"--node=a b"},
           {"--lease-s=0.1"}, {"--max-waits=60"}, {"--header-deadline-s=0"}, {"--body-deadline-s=-1"},
           {"--worker-silence-s=1"}}) {
    EXPECT_THROW(parse_server_options(args), CommandLineError) << args.front();
  }
  EXPECT_THROW(parse_server_options({}, ServerEnvironment{{{"AERORESP_WORKERS", "many"}}}), CommandLineError);
}

TEST(ServerOptions, HelpListsEveryOptionWithItsVariableAndDefault) {
  const std::string help = aeroresp::server::server_help_text();
  ServerOptions scratch = aeroresp::server::default_server_options();
  for (const auto& row : aeroresp::server::server_option_table(scratch)) {
    const std::string head = "  --" + row.name + (row.value_name.empty() ? "" : "=" + row.value_name) + "\n";
    EXPECT_NE(help.find(head), std::string::npos) << row.name;  // a flag takes no value
    EXPECT_NE(help.find(row.env), std::string::npos) << row.name;
  }
  EXPECT_NE(help.find("default: 8080"), std::string::npos) << help;
  EXPECT_NE(help.find("default: var/aeroresp.db"), std::string::npos) << help;
  EXPECT_NE(help.find("EXIT STATUS"), std::string::npos) << help;
  std::size_t start = 0;
  while (start < help.size()) {  // fits a terminal (and help2man)
    const std::size_t end = std::min(help.find('\n', start), help.size());
    EXPECT_LE(end - start, 79u) << help.substr(start, end - start);
    start = end + 1;
  }
}

// The real binary: --help exits 0 with the manual, a bad value exits 2 naming the option.
int run_server(const std::string& arguments, std::string& output) {
  const std::string command = "'" + std::string(AERORESP_SERVER_PATH) + "' " + arguments + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return -1;
  std::array<char, 4096> buffer{};
  output.clear();
  while (const std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ServerOptions, BinaryHelpAndBadValue) {
  std::string output;
  EXPECT_EQ(run_server("--help", output), 0) << output;
  EXPECT_NE(output.find("--max-streams=N"), std::string::npos) << output;
  EXPECT_EQ(run_server("--port=eighty", output), 2) << output;
  EXPECT_NE(output.find("--port: must be an integer in 0..65535, not 'eighty'"), std::string::npos) << output;
  // A bad variable is refused even with --help: a typo in a unit file must not stay hidden.
  EXPECT_EQ(::system(("AERORESP_GRACE_S=soon '" + std::string(AERORESP_SERVER_PATH) + "' --help >/dev/null 2>&1").c_str()) >> 8, 2);
}

}  // namespace
