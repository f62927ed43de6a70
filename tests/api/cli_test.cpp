// Runs the real `aeroresp` binary on temporary files and checks exit codes and the problem JSON.

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api/jobs/job_kinds.hpp"
#include "tests/support/input_error_cases.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "aeroresp_cli_test_XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  // fork + exec of the CLI with stdout/stderr captured to files (no shell, no quoting issues).
  CliRun run(const std::vector<std::string>& args,
             const std::optional<fs::path>& stdin_file = std::nullopt,
             const std::vector<std::pair<std::string, std::string>>& environment = {}) const {
    const fs::path out_path = dir_ / "stdout.txt";
    const fs::path err_path = dir_ / "stderr.txt";
    std::vector<std::string> argv_storage{AERORESP_CLI_PATH};
    argv_storage.insert(argv_storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_storage) argv.push_back(a.data());
    argv.push_back(nullptr);

    const pid_t pid = ::fork();
    if (pid == 0) {
      const int in_fd = ::open(stdin_file ? stdin_file->c_str() : "/dev/null", O_RDONLY);
      const int out_fd = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
      const int err_fd = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
      if (in_fd < 0 || out_fd < 0 || err_fd < 0) ::_exit(127);
      for (const auto& [name, value] : environment) ::setenv(name.c_str(), value.c_str(), 1);
      ::dup2(in_fd, STDIN_FILENO);
      ::dup2(out_fd, STDOUT_FILENO);
      ::dup2(err_fd, STDERR_FILENO);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    CliRun result;
    int status = 0;
    if (pid < 0 || ::waitpid(pid, &status, 0) != pid) return result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = read_file(out_path);
    result.err = read_file(err_path);
    return result;
  }

  fs::path dir_;
};

const json kGoodJob = {{"kind", "growth_functions"}, {"vehicle", "saturn-c5-like"},
                       {"flight_time_s", 70},        {"aero", {"PWLG", "PP", "II"}},
                       {"input", "step"},            {"t_end_s", 0.5},
                       {"dt_s", 0.0005}};

json good_cli_job_with(const std::string& key, const json& value) {
  json job = kGoodJob;
  job[key] = value;
  return job;
}

// Exit 2, nothing on stdout, and stderr is one problem JSON with the given status/slug/pointer.
void expect_cli_problem(const CliRun& r, int status, const std::string& slug,
                        const std::optional<std::string>& pointer) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  json problem;
  ASSERT_NO_THROW(problem = json::parse(r.err)) << r.err;
  EXPECT_EQ(problem.value("status", 0), status) << r.err;
  EXPECT_EQ(problem.value("type", ""), "https://aeroresp.dev/problems/" + slug) << r.err;
  EXPECT_TRUE(problem.contains("title")) << r.err;
  EXPECT_TRUE(problem.contains("detail")) << r.err;
  if (pointer) {
    EXPECT_EQ(problem.value("pointer", ""), *pointer) << r.err;
  }
}

TEST_F(CliTest, NoArgumentsIsUsageProblem) {
  expect_cli_problem(run({}), 400, "usage", std::nullopt);
}

TEST_F(CliTest, UnknownCommandIsUsageProblem) {
  const CliRun r = run({"frobnicate"});
  expect_cli_problem(r, 400, "usage", std::nullopt);
  EXPECT_NE(r.err.find("frobnicate"), std::string::npos) << r.err;
}

TEST_F(CliTest, RunWithoutFileIsUsageProblem) {
  expect_cli_problem(run({"run"}), 400, "usage", std::nullopt);
  expect_cli_problem(run({"run", "a.json", "b.json"}), 400, "usage", std::nullopt);
  expect_cli_problem(run({"run", "--fast", "a.json"}), 400, "usage", std::nullopt);
}

TEST_F(CliTest, Version) {
  const CliRun r = run({"--version"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("aeroresp ", 0), 0u) << r.out;
}

// `aeroresp kinds`: the registry's names, one a line, in its order (scripts/generate-kind-lists
// writes the schema's enum and the fuzz dictionary from this).
TEST_F(CliTest, KindsPrintsTheRegistryOneALine) {
  const CliRun r = run({"kinds"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string expected;
  for (const aeroresp::api::JobKind& kind : aeroresp::api::job_kind_registry()) expected += std::string(kind.name) + "\n";
  EXPECT_EQ(r.out, expected);
  expect_cli_problem(run({"kinds", "extra"}), 400, "usage", std::nullopt);
}

TEST_F(CliTest, Help) {
  const CliRun r = run({"--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("aeroresp run"), std::string::npos) << r.out;
}

TEST_F(CliTest, MissingFileIsUnreadable) {
  const CliRun r = run({"run", (dir_ / "absent.json").string()});
  expect_cli_problem(r, 400, "unreadable-file", std::nullopt);
  EXPECT_NE(r.err.find("absent.json"), std::string::npos) << r.err;
}

TEST_F(CliTest, DirectoryIsUnreadable) {
  expect_cli_problem(run({"run", dir_.string()}), 400, "unreadable-file", std::nullopt);
}

TEST_F(CliTest, MalformedJson) {
  const CliRun r = run({"run", write("bad.json", "{\"kind\": \"growth_functions\",").string()});
  expect_cli_problem(r, 400, "malformed-json", std::nullopt);
  EXPECT_NE(r.err.find("byte"), std::string::npos) << r.err;
}

// A repeated key is refused at the repeat (nlohmann would keep the last one silently).
TEST_F(CliTest, DuplicateKeyIsRefusedAtTheKey) {
  const CliRun r = run({"run", write("dup.json", R"({"kind":"growth_functions","vehicle":"saturn-c5-like",)"
                                                 R"("flight_time_s":70,"input":"step","t_end_s":0.1,"dt_s":0.001,)"
                                                 R"("t_end_s":1000})").string()});
  expect_cli_problem(r, 400, "duplicate-key", "/t_end_s");
  EXPECT_NE(r.err.find("t_end_s"), std::string::npos) << r.err;
}

TEST_F(CliTest, MissingKind) {
  expect_cli_problem(run({"run", write("job.json", "{}").string()}), 422, "schema-violation",
                     "/kind");
}

TEST_F(CliTest, UnknownKind) {
  expect_cli_problem(run({"run", write("job.json", R"({"kind":"teleport"})").string()}), 422,
                     "unknown-kind", "/kind");
}

TEST_F(CliTest, NonPositiveTimeStepNamesTheField) {
  const CliRun r = run({"run", write("job.json", good_cli_job_with("dt_s", 0).dump()).string()});
  expect_cli_problem(r, 422, "schema-violation", "/dt_s");
  EXPECT_NE(r.err.find("dt_s"), std::string::npos) << r.err;
}

TEST_F(CliTest, UnknownRepresentationNamesTheItem) {
  expect_cli_problem(
      run({"run", write("job.json", good_cli_job_with("aero", {"PP", "XX"}).dump()).string()}), 422,
      "schema-violation", "/aero/1");
}

TEST_F(CliTest, WrongInputAndExtraProperty) {
  expect_cli_problem(
      run({"run", write("job.json", good_cli_job_with("input", "ramp").dump()).string()}), 422,
      "schema-violation", "/input");
  expect_cli_problem(
      run({"run", write("job.json", good_cli_job_with("colour", "red").dump()).string()}), 422,
      "schema-violation", "/colour");
}

TEST_F(CliTest, ReadsTheJobFromStdin) {
  const fs::path job = write("job.json", good_cli_job_with("dt_s", -1).dump());
  expect_cli_problem(run({"run", "-"}, job), 422, "schema-violation", "/dt_s");
}

// Needs the lead's growth_functions handler and the saturn-c5-like catalog entry.
TEST_F(CliTest, GoodJobPrintsCompactResult) {
  const CliRun r = run({"run", write("job.json", kGoodJob.dump(2)).string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  json result;
  ASSERT_NO_THROW(result = json::parse(r.out)) << r.out.substr(0, 200);
  EXPECT_TRUE(result.is_object());
  // Compact: a single line.
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1);
}

TEST_F(CliTest, GoodJobPretty) {
  const fs::path job = write("job.json", kGoodJob.dump());
  const CliRun r = run({"run", "--pretty", "-"}, job);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json result;
  ASSERT_NO_THROW(result = json::parse(r.out)) << r.out.substr(0, 200);
  EXPECT_NE(r.out.find("\n  \""), std::string::npos) << r.out.substr(0, 200);
}

// --name=value, and every option from its AERORESP_* variable.
TEST_F(CliTest, PrettyFromEqualsFormAndEnvironment) {
  const fs::path job = write("job.json", kGoodJob.dump());
  const CliRun equals = run({"run", "--pretty=true", "-"}, job);
  ASSERT_EQ(equals.exit_code, 0) << equals.err;
  EXPECT_NE(equals.out.find("\n  \""), std::string::npos) << equals.out.substr(0, 200);

  const CliRun from_env = run({"run", "-"}, job, {{"AERORESP_PRETTY", "1"}});
  ASSERT_EQ(from_env.exit_code, 0) << from_env.err;
  EXPECT_EQ(from_env.out, equals.out);

  // The command line wins over the environment.
  const CliRun overridden = run({"run", "--pretty=false", "-"}, job, {{"AERORESP_PRETTY", "1"}});
  ASSERT_EQ(overridden.exit_code, 0) << overridden.err;
  EXPECT_EQ(overridden.out.find('\n'), overridden.out.size() - 1);

  const CliRun bad = run({"run", "-"}, job, {{"AERORESP_PRETTY", "maybe"}});
  expect_cli_problem(bad, 400, "usage", std::nullopt);
  EXPECT_NE(bad.err.find("AERORESP_PRETTY"), std::string::npos) << bad.err;
}

TEST_F(CliTest, HelpIsAManualListingOptionsWithVariablesAndDefaults) {
  const CliRun r = run({"run", "--help"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* needle : {"NAME", "SYNOPSIS", "OPTIONS", "EXIT STATUS", "--pretty", "AERORESP_PRETTY",
                             "default: false"}) {
    EXPECT_NE(r.out.find(needle), std::string::npos) << needle << "\n" << r.out;
  }
}

TEST_F(CliTest, UnknownVehicle) {
  expect_cli_problem(
      run({"run", write("job.json", good_cli_job_with("vehicle", "saturn-c9-imaginary").dump())
                      .string()}),
      404, "unknown-vehicle", "/vehicle");
}

// The mistakes of tests/support/input_error_cases.hpp: exit 2 and the same one problem as the
// server gives, at the field that is wrong.
TEST_F(CliTest, EveryMistakeGetsOneErrorAtTheWrongField) {
  for (const auto& c : aeroresp::testing::input_error_cases()) {
    SCOPED_TRACE(c.name);
    const CliRun r = run({"run", write("job.json", c.job.dump()).string()});
    expect_cli_problem(r, 422, "schema-violation", c.pointer);
    json problem;
    ASSERT_NO_THROW(problem = json::parse(r.err)) << r.err;
    const std::string detail = problem.value("detail", "");
    for (const std::string& words : c.says) EXPECT_NE(detail.find(words), std::string::npos) << words << " in " << detail;
    for (const std::string& words : c.not_says) EXPECT_EQ(detail.find(words), std::string::npos) << words << " in " << detail;
    EXPECT_EQ(detail.find("Also:"), std::string::npos) << "more than one error: " << detail;
  }
}

// A profile in feet and knots, units spelt as a listing spells them, runs (exit 0).
TEST_F(CliTest, FeetAndKnotsAsWrittenAreAccepted) {
  json wind = aeroresp::testing::feet_and_knots_profile();
  wind["altitude_unit"] = "feet";
  wind["speed_unit"] = "knots";
  const CliRun r = run({"run", write("job.json", aeroresp::testing::wind_job_with(wind).dump()).string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out).value("kind", ""), "wind_response");
}

}  // namespace
