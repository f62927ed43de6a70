// aeroresp: runs a job description offline, exactly as POST /v1/jobs would (docs/design.md §3).
//
//   aeroresp run [--pretty] JOB.json   (JOB.json may be "-" for standard input)
//   aeroresp kinds                     (the job kinds of the registry, one a line)
//   aeroresp --version | --help        (--help: the manual; options also from AERORESP_* variables)
//
// Exit status: 0 with the result JSON on stdout; 2 with an RFC 9457 problem JSON on stderr.

#include "api/process/freed_memory_reuse.hpp"
#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "api/process/command_line.hpp"
#include "api/jobs/job_cost.hpp"
#include "api/jobs/job_kinds.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"
#include "api/validation/problem_types.hpp"

namespace {

#ifdef AERORESP_VERSION
constexpr std::string_view kVersion = AERORESP_VERSION;
#else
constexpr std::string_view kVersion = "0.1.0";
#endif

constexpr int kExitSuccess = 0;
constexpr int kExitProblem = 2;

constexpr std::string_view kUsage =
    "usage: aeroresp run [--pretty] JOB.json   run a job (\"-\" reads it from stdin)\n"
    "       aeroresp estimate JOB.json         check a job as the server does; print its\n"
    "                                          estimated work and result size\n"
    "       aeroresp kinds                     print the job kinds, one a line\n"
    "       aeroresp --version                 print the version\n"
    "       aeroresp --help                    print the manual (options, environment)\n";

struct RunOptions {
  bool pretty = false;
  aeroresp::api::JobLimits limits;  // the server's defaults
};

// The options of `aeroresp run`, each also from its AERORESP_* variable (api/process/command_line.hpp).
std::vector<aeroresp::api::CommandLineOption> run_option_table(RunOptions& o) {
  return {
      {"pretty", "", "AERORESP_PRETTY", "false",
       "Indent the result JSON (two spaces) instead of printing it on one line; "
       "--pretty=false turns it off again.",
       [&o](std::string_view v) { return aeroresp::api::parse_flag(v, o.pretty); }},
      {"max-job-cost", "UNITS", "AERORESP_MAX_JOB_COST", "6e8",
       "Refuse (exit 2, problem job-too-large) a job whose estimated work is beyond this many "
       "units of about a microsecond of one core, as aeroresp-server does.",
       [&o](std::string_view v) { return aeroresp::api::parse_double_in(v, 1.0, 1e15, o.limits.max_work); }},
      {"max-result-mb", "MB", "AERORESP_MAX_RESULT_MB", "64",
       "Refuse a job whose estimated result is larger than this, as aeroresp-server does.",
       [&o](std::string_view v) -> std::optional<std::string> {
         double mb = 0.0;
         if (auto error = aeroresp::api::parse_double_in(v, 0.001, 1e6, mb)) return error;
         o.limits.max_result_bytes = mb * 1e6;
         return std::nullopt;
       }},
      {"job-memory-mb", "MIB", "AERORESP_JOB_MEMORY_MB", "4096",
       "Refuse a job whose estimated peak memory is beyond this, as aeroresp-server does for its "
       "workers' limit. 0: no limit.",
       [&o](std::string_view v) -> std::optional<std::string> {
         double mib = 0.0;
         if (auto error = aeroresp::api::parse_double_in(v, 0.0, 1048576.0, mib)) return error;
         o.limits.max_memory_bytes = mib * 1048576.0;
         return std::nullopt;
       }},
  };
}

std::string help_text() {
  RunOptions scratch;
  const std::vector<aeroresp::api::CommandLineOption> table = run_option_table(scratch);
  const aeroresp::api::CommandLineHelp help{
      "aeroresp",
      "runs an aeroresp job description offline",
      "aeroresp run [OPTION]... JOB.json\n  aeroresp estimate JOB.json\n  aeroresp kinds\n  aeroresp --version\n  aeroresp --help",
      "Runs a job (wind_response, gust_sweep, flutter, ...; see the JSON Schemas in schemas/ and "
      "the examples in api/examples/) exactly as POST /v1/jobs on aeroresp-server would, and "
      "prints the result JSON on standard output. JOB.json may be - for standard input.",
      "EXIT STATUS\n"
      "  0  the result JSON is on standard output\n"
      "  2  a bad job or command line: an RFC 9457 problem JSON is on standard error\n"
      "     (its pointer names the field)\n"};
  return aeroresp::api::command_line_help(help, table);
}

std::string dump(const nlohmann::json& value, bool pretty) {
  // Replace invalid UTF-8 rather than throw while reporting.
  return value.dump(pretty ? 2 : -1, ' ', false, nlohmann::json::error_handler_t::replace);
}

[[noreturn]] void usage_problem(std::string detail) {
  aeroresp::api::throw_problem("usage", detail + "\n" + std::string(kUsage));
}

std::string read_all(std::istream& in) {
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string read_job_text(const std::string& path) {
  if (path == "-") {
    std::string text = read_all(std::cin);
    if (std::cin.bad()) {
      aeroresp::api::throw_problem("unreadable-file", "reading standard input failed");
    }
    return text;
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    aeroresp::api::throw_problem("unreadable-file", "'" + path + "' is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    aeroresp::api::throw_problem("unreadable-file", "cannot open '" + path + "': " + std::strerror(errno));
  }
  std::string text = read_all(in);
  if (in.bad()) {
    aeroresp::api::throw_problem("unreadable-file", "reading '" + path + "' failed");
  }
  return text;
}

int run_command(const std::vector<std::string>& args) {
  RunOptions options;
  const std::vector<aeroresp::api::CommandLineOption> table = run_option_table(options);
  aeroresp::api::ParsedCommandLine parsed;
  try {
    parsed = aeroresp::api::parse_command_line(table, args);
  } catch (const aeroresp::api::CommandLineError& e) {
    usage_problem(std::string(e.what()) + " for 'run'");
  }
  if (parsed.help) {
    std::cout << help_text();
    return kExitSuccess;
  }
  const std::vector<std::string>& paths = parsed.positional;
  if (paths.size() != 1) usage_problem("'run' takes exactly one job file");
  const bool pretty = options.pretty;

  const nlohmann::json job = aeroresp::api::parse_job_text(read_job_text(paths.front()));
  aeroresp::api::JobEstimate estimate;
  // What POST /v1/jobs checks before queueing; the run does not check the schemas again.
  const aeroresp::api::JobKind& kind = aeroresp::api::validate_job(job, options.limits, estimate);
  aeroresp::api::JobContext context;  // no cache: nothing is kept between runs
  const nlohmann::json result = aeroresp::api::run_validated_job(kind, job, context);
  // As a worker does: a non-finite or oversized result is a problem, not an answer.
  const std::string text = aeroresp::api::checked_result_text(result, options.limits.max_result_bytes);
  std::cout << (pretty ? dump(result, true) : text) << '\n';
  std::cout.flush();
  return kExitSuccess;
}

int dispatch(const std::vector<std::string>& args) {
  if (args.empty()) usage_problem("no command given");
  const std::string& command = args.front();
  if (command == "--version" || command == "version") {
    std::cout << "aeroresp " << kVersion << '\n';
    return kExitSuccess;
  }
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << help_text();
    return kExitSuccess;
  }
  if (command == "run") return run_command({args.begin() + 1, args.end()});
  if (command == "kinds") {
    // The registry's names in its order: scripts/generate-kind-lists writes the lists of
    // schemas/job.schema.json and tests/fuzz/job.dict from them.
    if (args.size() != 1) usage_problem("'kinds' takes no arguments");
    for (const aeroresp::api::JobKind& kind : aeroresp::api::job_kind_registry()) std::cout << kind.name << '\n';
    return kExitSuccess;
  }
  if (command == "estimate") {
    if (args.size() != 2) usage_problem("'estimate' takes exactly one job file");
    const nlohmann::json job = aeroresp::api::parse_job_text(read_job_text(args[1]));
    aeroresp::api::validate_job_request(job);
    const aeroresp::api::JobEstimate e = aeroresp::api::estimate_job(job);
    std::cout << nlohmann::json{{"work", e.work}, {"result_bytes", e.result_bytes}, {"memory_bytes", e.memory_bytes},
                                {"work_pointer", e.work_pointer}, {"size_pointer", e.size_pointer},
                                {"memory_pointer", e.memory_pointer.empty() ? e.size_pointer : e.memory_pointer}}
                     .dump()
              << '\n';
    return kExitSuccess;
  }
  usage_problem("unknown command '" + command + "'");
}

}  // namespace

// Before the program's other static objects allocate, so that the heap they start is one.
__attribute__((constructor(101))) void prepare_the_heap() {
  aeroresp::api::keep_freed_memory_for_reuse();
  aeroresp::api::back_the_heap_with_huge_pages();
}

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    return dispatch(args);
  } catch (const aeroresp::api::ProblemError& e) {
    std::cerr << dump(e.problem().to_json(), false) << '\n';
  } catch (const std::exception& e) {
    const aeroresp::api::Problem internal = aeroresp::api::internal_error_problem(e.what());
    std::cerr << dump(internal.to_json(), false) << '\n';
  }
  return kExitProblem;
}
