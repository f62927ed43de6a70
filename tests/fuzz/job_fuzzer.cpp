// libFuzzer target: job text -> parse -> envelope schema -> the kind's schema -> the
// parsers a handler runs first (catalog or inline vehicle and its band, wind profile, envelope
// selection). Everything short of the computation itself, for every job kind.
//
// A ProblemError is the expected answer to bad input, except a 5xx: bad input must never look
// like a server fault, so an internal problem (or any other exception) aborts and is reported.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>
#include <typeinfo>

#include <nlohmann/json.hpp>

#include "api/inputs/extremes_json.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"
#include "api/validation/schema_validation.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "api/inputs/wind_json.hpp"

namespace {

using nlohmann::json;
namespace api = aeroresp::api;

[[noreturn]] void report(const std::string& what, std::string_view input) {
  std::fprintf(stderr, "job_fuzzer: %s\ninput (%zu bytes): %.*s\n", what.c_str(), input.size(),
               static_cast<int>(std::min<std::size_t>(input.size(), 2000)), input.data());
  std::abort();
}

bool is_known_kind(const std::string& kind) {
  for (std::string_view k : api::job_kinds()) {
    if (k == kind) return true;
  }
  return false;
}

// The parsing a handler does before computing, for whichever fields the job has.
void parse_job_inputs(const json& job) {
  if (job.contains("vehicle")) {
    const auto vehicle = api::resolve_job_vehicle(job);
    // A band kind's flight time is one number; a trajectory's is a range (read by its job).
    if (job.contains("flight_time_s") && job.at("flight_time_s").is_number()) (void)api::resolve_band(*vehicle, job);
  }
  if (job.contains("wind")) (void)api::resolve_wind(job.at("wind"), "/wind");
  if (job.contains("selection")) (void)api::envelope_selection_from_job(job);
}

void run_one(std::string_view text) {
  const json job = api::parse_job_text(text);
  api::validate_against_schema(job, "schemas/job.schema.json");
  const std::string kind = job.at("kind").get<std::string>();
  if (!is_known_kind(kind)) return;
  api::validate_against_schema(job, "schemas/" + kind + ".job.schema.json");
  parse_job_inputs(job);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    run_one(text);
  } catch (const api::ProblemError& e) {
    if (e.problem().status >= 500) report("internal problem for bad input: " + e.problem().to_json().dump(), text);
  } catch (const std::exception& e) {
    report(std::string("exception escaped as ") + typeid(e).name() + ": " + e.what(), text);
  }
  return 0;
}
