#include "api/jobs/job_runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "api/inputs/field_reader.hpp"
#include "api/inputs/json_reader.hpp"
#include "api/validation/problem.hpp"
#include "api/validation/problem_types.hpp"
#include "api/validation/utf8_text.hpp"
#include "api/validation/schema_validation.hpp"
#include "core/parameter_error.hpp"

namespace aeroresp::api {
namespace {

constexpr std::string_view kJobEnvelopeSchema = "schemas/job.schema.json";

// Every result carries `warnings` (api/jobs/result_warnings.hpp), empty when its kind found none. A
// shard's part (no "kind") is an internal record and gets none.
void with_warnings(nlohmann::json& result) {
  if (result.is_object() && result.contains("kind") && !result.contains("warnings")) {
    result["warnings"] = nlohmann::json::array();
  }
}

}  // namespace

nlohmann::json parse_job_text(std::string_view text) {
  // UTF-8 checked, nesting and value count bounded while parsing.
  return read_json(text);
}

std::string internal_error_reference(std::string_view message) {
  std::uint32_t hash = 2166136261u;  // FNV-1a: the same failure gets the same reference
  for (const char c : message) hash = (hash ^ static_cast<unsigned char>(c)) * 16777619u;
  char text[9];
  std::snprintf(text, sizeof text, "%08x", hash);
  return text;
}

Problem internal_error_problem(std::string_view message) {
  // The library's text goes to the log (the server's, or the CLI's stderr), never to the client:
  // the problem carries a reference to find it there.
  const std::string reference = internal_error_reference(message);
  std::cerr << "aeroresp: internal error " << reference << ": " << message << '\n';
  return Problem{500, problem_type("internal"), "Internal error",
                 "an internal error stopped the job (reference " + reference +
                     "; the service's log has the message): please report it with the job",
                 ""};
}

void throw_internal_error(std::string_view message) { throw ProblemError(internal_error_problem(message)); }

nlohmann::json run_handler(JobHandler handler, const nlohmann::json& job, JobContext& context) {
  try {
    return handler(job, context);
  } catch (const ProblemError&) {
    throw;
  } catch (const JobCancelled&) {
    throw;
  } catch (const ParameterError& e) {
    // A core parameter out of range is the request's fault even where a handler did not map
    // it: its path is relative to the job (the core's names are the job's).
    rethrow_parameter_error(e, "");
  } catch (const std::exception& e) {
    // A handler is expected to raise problems for bad input; anything else is our fault.
    throw_internal_error(e.what());
  } catch (...) {
    throw_problem("internal", "unknown exception while running the job");
  }
}

const JobKind& validate_job_request(const nlohmann::json& job) {
  // A kind that is a non-empty string but not one of ours is "unknown-kind" (with the list), not
  // a schema violation of the envelope's enum.
  if (job.is_object()) {
    const auto it = job.find("kind");
    if (it != job.end() && it->is_string() && !it->get<std::string>().empty() &&
        find_job_kind(it->get<std::string>()) == nullptr) {
      throw_problem("unknown-kind", "job kind '" + echo_text(it->get<std::string>()) + "' is not known; known kinds: " +
                        job_kind_names_text(), "/kind");
    }
  }
  validate_against_schema(job, kJobEnvelopeSchema);
  const JobKind& kind = *find_job_kind(job.at("kind").get<std::string>());
  validate_against_schema(job, kind.job_schema());
  return kind;
}

nlohmann::json run_job(const nlohmann::json& job, JobContext& context) {
  // A shard or a sharded parent carries the service's own members, "shard" and
  // "shard_results", which no user may send (the schema refuses them at POST); the rest is the
  // user's job and is checked as such.
  if (job.is_object() && (job.contains("shard") || job.contains("shard_results"))) {
    nlohmann::json user = job;
    user.erase("shard");
    user.erase("shard_results");
    const JobKind& kind = validate_job_request(user);
    nlohmann::json result = run_handler(kind.run, job, context);
    // A parent's result counts its shards' cache use (the handler summed their results') and
    // its own run's; a shard's handler reports none, so its own run's is all.
    std::int64_t hits = context.cache_usage().hits, misses = context.cache_usage().misses;
    if (job.contains("shard_results") && result.contains("cache") && result.at("cache").is_object()) {
      hits += result.at("cache").value("hits", std::int64_t{0});
      misses += result.at("cache").value("misses", std::int64_t{0});
    }
    result["cache"] = {{"hits", hits}, {"misses", misses}};
    with_warnings(result);
    return result;
  }
  return run_validated_job(validate_job_request(job), job, context);
}

nlohmann::json run_validated_job(const JobKind& kind, const nlohmann::json& job, JobContext& context) {
  nlohmann::json result = run_handler(kind.run, job, context);
  result["cache"] = {{"hits", context.cache_usage().hits}, {"misses", context.cache_usage().misses}};
  with_warnings(result);
  return result;
}

namespace {

// Whether any number in `value` is not finite: a walk without strings, for every result, over
// the containers themselves (a result's histories are long arrays of numbers).
bool has_non_finite(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::number_float:
      return !std::isfinite(value.get_ref<const nlohmann::json::number_float_t&>());
    case nlohmann::json::value_t::array:
      for (const nlohmann::json& element : value.get_ref<const nlohmann::json::array_t&>()) {
        if (element.is_number_float() ? !std::isfinite(element.get_ref<const nlohmann::json::number_float_t&>())
                                      : has_non_finite(element)) {
          return true;
        }
      }
      return false;
    case nlohmann::json::value_t::object:
      for (const auto& [name, element] : value.get_ref<const nlohmann::json::object_t&>()) {
        if (has_non_finite(element)) return true;
      }
      return false;
    default:
      return false;
  }
}

// The path of the first number in `value` that is not finite, or nothing (only when there is one).
std::optional<std::string> non_finite_member(const nlohmann::json& value, const std::string& path) {
  if (value.is_number_float()) {
    if (!std::isfinite(value.get<double>())) return path.empty() ? "/" : path;
    return std::nullopt;
  }
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (auto found = non_finite_member(it.value(), append_json_pointer(path, it.key()))) return found;
    }
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (auto found = non_finite_member(value[i], path + "/" + std::to_string(i))) return found;
    }
  }
  return std::nullopt;
}

}  // namespace

void require_finite_result(const nlohmann::json& result) {
  if (has_non_finite(result)) {
    const std::string member = non_finite_member(result, "").value_or("/");
    throw_problem("non-finite-result",
                  "the result's " + member + " is not a finite number: an input is outside the range where the model "
                  "holds (see the field ranges in the kind's schema); narrow it",
                  "");
  }
}

std::string checked_result_text(const nlohmann::json& result, double max_result_bytes) {
  require_finite_result(result);
  std::string text = result.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (max_result_bytes > 0.0 && static_cast<double>(text.size()) > max_result_bytes) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%.3g", max_result_bytes / 1e6);
    throw_problem("result-too-large",
                  "the result has " + std::to_string(text.size()) + " bytes; the limit (--max-result-mb) is " + limit +
                      " MB: reduce the job's size fields (counts, spans, refinement)",
                  "");
  }
  return text;
}

std::vector<nlohmann::json> shard_jobs(const nlohmann::json& job, std::size_t units, std::size_t per_shard) {
  std::vector<nlohmann::json> shards;
  if (per_shard == 0 || units <= per_shard) return shards;
  for (std::size_t first = 0; first < units; first += per_shard) {
    nlohmann::json shard = job;
    shard["shard"] = {{"first", first}, {"count", std::min(per_shard, units - first)}};
    shards.push_back(std::move(shard));
  }
  return shards;
}

nlohmann::json run_job(const nlohmann::json& job) {
  JobContext context;
  return run_job(job, context);
}

std::vector<std::string_view> job_kinds() {
  std::vector<std::string_view> names;
  for (const JobKind& kind : job_kind_registry()) names.push_back(kind.name);
  return names;
}

}  // namespace aeroresp::api
