#include "api/inputs/field_reader.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "api/validation/problem_types.hpp"
#include "tests/api/problem_testing.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;
using testing::problem_from;

TEST(FieldReader, ReadsNumbersIntegersAndTextWithTheirPointers) {
  const json doc = {{"a", 1.5}, {"n", 3}, {"f", 4.0}, {"s", "x"}, {"sub", {{"list", {1, 2.5}}}}};
  const FieldReader r(doc);
  EXPECT_DOUBLE_EQ(r.number("a"), 1.5);
  EXPECT_EQ(r.integer("n"), 3);
  EXPECT_EQ(r.integer("f"), 4);  // an integral float is an integer
  EXPECT_EQ(r.text("s"), "x");
  EXPECT_DOUBLE_EQ(r.number_or("missing", 7.0), 7.0);
  const FieldReader sub = r.object("sub");
  EXPECT_EQ(sub.pointer(), "/sub");
  EXPECT_EQ(sub.numbers("list"), (std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(sub.at("a/b"), "/sub/a~1b");
}

TEST(FieldReader, BadValuesAreInvalidValuesAtTheirPointers) {
  const json doc = {{"s", "x"}, {"sub", {{"list", {1, "two"}}}}, {"big", std::numeric_limits<std::uint64_t>::max()},
                    {"half", 2.5}, {"two53", 9007199254740992.0}};
  const FieldReader r(doc);
  auto pointer_of = [&](auto&& f) {
    const Problem p = problem_from(f);
    EXPECT_EQ(p.status, 422);
    EXPECT_EQ(p.type, problem_type("invalid-value"));
    return p.pointer;
  };
  EXPECT_EQ(pointer_of([&] { r.number("s"); }), "/s");
  EXPECT_EQ(pointer_of([&] { r.number("absent"); }), "/absent");
  EXPECT_EQ(pointer_of([&] { r.object("sub").numbers("list"); }), "/sub/list/1");
  // 2^64 - 1 is not -1, 2.5 is not 2, 2^53 is not an int.
  EXPECT_EQ(pointer_of([&] { r.integer("big"); }), "/big");
  EXPECT_EQ(pointer_of([&] { r.integer("half"); }), "/half");
  EXPECT_EQ(pointer_of([&] { r.integer("two53", 1, std::numeric_limits<int>::max()); }), "/two53");
  EXPECT_EQ(r.integer("two53"), std::int64_t{1} << 53);
}

TEST(FieldReader, CoreParameterErrorsGetTheObjectsPointer) {
  const Problem p = problem_from([] {
    with_parameter_pointer("/model/typical_section", [] { throw ParameterError("/mu", "mu must be > 0"); });
  });
  EXPECT_EQ(p.pointer, "/model/typical_section/mu");
  EXPECT_EQ(p.detail, "mu must be > 0");
}

TEST(ProblemTypes, OneStatusAndTitlePerTypeSortedAndUnique) {
  const auto types = problem_types();
  ASSERT_FALSE(types.empty());
  for (std::size_t i = 1; i < types.size(); ++i) EXPECT_LT(types[i - 1].slug, types[i].slug);
  for (const ProblemType& t : types) {
    EXPECT_EQ(find_problem_type(t.slug), &t);
    EXPECT_GE(t.status, 400);
    EXPECT_FALSE(t.title.empty());
  }
  EXPECT_EQ(find_problem_type("no-such-type"), nullptr);
}

// A slug outside the table is a programming error: it becomes 500 "internal" naming the slug.
TEST(ProblemTypes, AnUnknownSlugIsAnInternalErrorNamingIt) {
  const Problem unknown = problem_from([] { throw_problem("not-a-type", "detail"); });
  EXPECT_EQ(unknown.status, 500);
  EXPECT_EQ(unknown.title, "Internal error");
  EXPECT_NE(unknown.detail.find("not-a-type"), std::string::npos);
}

}  // namespace
}  // namespace aeroresp::api
