// api/json_reader: the limits hold while parsing (hostile nesting or size never exhausts the process) and every failure is
// a 400 problem in our words.

#include "api/inputs/json_reader.hpp"

#include <string>

#include <gtest/gtest.h>

#include "api/validation/problem.hpp"

namespace aeroresp::api {
namespace {

Problem reader_problem_of(std::string_view text, const JsonReadLimits& limits = {}) {
  try {
    read_json(text, limits);
  } catch (const ProblemError& e) {
    return e.problem();
  }
  ADD_FAILURE() << "no problem for " << text.substr(0, 80);
  return {};
}

std::string nested_arrays(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

TEST(JsonReader, ReadsADocument) {
  const nlohmann::json j = read_json(R"({"kind":"flutter","speeds":[1,2.5,-3],"ok":true,"none":null})");
  EXPECT_EQ(j.at("kind"), "flutter");
  EXPECT_EQ(j.at("speeds").size(), 3u);
  EXPECT_DOUBLE_EQ(j.at("speeds").at(1).get<double>(), 2.5);
  EXPECT_TRUE(j.at("none").is_null());
}

TEST(JsonReader, NestingUpToTheLimitIsRead) {
  EXPECT_NO_THROW(read_json(nested_arrays(64)));
  const Problem p = reader_problem_of(nested_arrays(65));
  EXPECT_EQ(p.status, 400);
  EXPECT_EQ(p.type, problem_type("json-too-deep"));
  // The 65th array is element 0 of the 64th: its pointer has 64 tokens.
  std::string pointer;
  for (int i = 0; i < 64; ++i) pointer += "/0";
  EXPECT_EQ(p.pointer, pointer);
}

TEST(JsonReader, DeepObjectNamesItsKeys) {
  const Problem p = reader_problem_of(R"({"a":{"b":[0,{"c":[]}]}})", JsonReadLimits{3, 1000});
  EXPECT_EQ(p.type, problem_type("json-too-deep"));
  EXPECT_EQ(p.pointer, "/a/b/1");
}

// 8 MiB of '[' once took 3.7 s and 661 MB; it now stops at level 65.
TEST(JsonReader, EightMebibytesOfOpenBracketsStopAtTheDepthLimit) {
  const std::string brackets(8u << 20, '[');
  EXPECT_EQ(reader_problem_of(brackets).type, problem_type("json-too-deep"));
}

TEST(JsonReader, ValueCountIsBounded) {
  EXPECT_NO_THROW(read_json("[1,2,3]", JsonReadLimits{64, 4}));  // the array and its three numbers
  const Problem p = reader_problem_of("[1,2,3,4]", JsonReadLimits{64, 4});
  EXPECT_EQ(p.status, 400);
  EXPECT_EQ(p.type, problem_type("json-too-many-values"));
  EXPECT_EQ(p.pointer, "/3");
  std::string zeros = "[0";
  for (int i = 0; i < 300000; ++i) zeros += ",0";
  zeros += "]";
  EXPECT_EQ(reader_problem_of(zeros).type, problem_type("json-too-many-values"));
}

TEST(JsonReader, InvalidUtf8IsRefusedWithItsByte) {
  const Problem p = reader_problem_of("{\"kind\":\"\xFF\"}");  // the issue's body
  EXPECT_EQ(p.status, 400);
  EXPECT_EQ(p.type, problem_type("malformed-json"));
  EXPECT_NE(p.detail.find("UTF-8 at byte 10"), std::string::npos) << p.detail;
}

TEST(JsonReader, SyntaxErrorsNameTheByteNotTheLibrary) {
  const Problem p = reader_problem_of(R"({"kind": "growth_functions",})");
  EXPECT_EQ(p.type, problem_type("malformed-json"));
  EXPECT_NE(p.detail.find("byte 29"), std::string::npos) << p.detail;
  EXPECT_EQ(p.detail.find("json.exception"), std::string::npos) << p.detail;
  EXPECT_EQ(reader_problem_of("").type, problem_type("malformed-json"));
  EXPECT_EQ(reader_problem_of("{} trailing").type, problem_type("malformed-json"));
  const Problem overflow = reader_problem_of(R"({"t":1e999})");
  EXPECT_NE(overflow.detail.find("beyond the range of a double"), std::string::npos) << overflow.detail;
  EXPECT_EQ(overflow.detail.find("json.exception"), std::string::npos) << overflow.detail;
}

TEST(JsonReader, ProblemsOfHugeKeysStayShort) {
  const std::string key(1 << 20, 'k');
  const Problem p = reader_problem_of("{\"" + key + "\":[[]]}", JsonReadLimits{2, 100});
  EXPECT_LE(p.to_json().dump().size(), 2000u);
}

}  // namespace
}  // namespace aeroresp::api
