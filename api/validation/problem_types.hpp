#pragma once
// The one table of problem types: slug -> HTTP status and title, shared by the api (job
// validation and running), the CLI and the server's routes. A title is the same for every
// problem of its type (RFC 9457 §3.1.3); the occurrence is in the detail.
//
//   throw_problem("invalid-value", "speed.to must exceed speed.from", "/speed/to");
//
// Adding a type: one row in problem_types.cpp (and the type in api/openapi.yaml's list when a
// route answers it). tests/api/inputs/field_reader_test.cpp (ProblemTypes) checks the table.

#include <span>
#include <string>
#include <string_view>

#include "api/validation/problem.hpp"

namespace aeroresp::api {

struct ProblemType {
  std::string_view slug;
  int status;
  std::string_view title;
};

// Every known type, sorted by slug.
std::span<const ProblemType> problem_types();

// The row of `slug`, or nullptr.
const ProblemType* find_problem_type(std::string_view slug);

// A problem of a known type (its status and title from the table). An unknown slug is a
// programming error: it becomes 500 "internal" naming the slug.
Problem make_problem(std::string_view slug, std::string detail, std::string pointer = "");

[[noreturn]] void throw_problem(std::string_view slug, std::string detail, std::string pointer = "");

}  // namespace aeroresp::api
