// A result parsed with its arrays of numbers and of objects left in the text
// (api/outputs/deferred_result.hpp) presents exactly what the whole document does: every figure,
// every table and the lists of both, byte for byte, for every example, with every array of
// numbers left out, and again with every array of objects left out too (the server leaves out
// only long ones of large results, so that these small results exercise every reading path);
// and the elements read back are nlohmann's own (integer, unsigned, double, null, objects).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/jobs/job_kinds.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/outputs/csv_export.hpp"
#include "api/outputs/deferred_result.hpp"
#include "api/outputs/json_writer.hpp"
#include "api/outputs/plots/plot_catalog.hpp"
#include "api/resources.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

// The text read in small pieces, as a store would give it; counts the reads.
struct TextBytes {
  std::string text;
  std::size_t reads = 0;
  ResultBytes source() {
    return [this](std::size_t offset, char* out, std::size_t n) {
      if (offset > text.size() || n > text.size() - offset) return false;
      std::memcpy(out, text.data() + offset, n);
      ++reads;
      return true;
    };
  }
};

std::string whole_csv(const json& result, const std::string& table) {
  std::string out;
  EXPECT_TRUE(write_csv(result, table, [&out](std::string_view piece) { out += piece; })) << table;
  return out;
}

void expect_presented_alike(const std::string& given_name, const json& job, const json& result,
                            std::size_t min_objects) {
  const std::string name = given_name + (min_objects > 0 ? " (arrays of objects left out too)" : "");
  TextBytes bytes{dump_json(result)};
  const auto deferred = DeferredResult::parse(bytes.source(), bytes.text.size(), 1, min_objects);
  ASSERT_GT(deferred->deferred_count(), 0u) << name << ": the example has no array to leave out";
  const json& skeleton = deferred->document();
  ASSERT_NE(skeleton, result) << name;  // the arrays really are left out

  const std::vector<std::string> tables = csv_tables(result);
  const std::vector<plots::PlotInfo> figures = plots::plots_for(job, result);
  const PresentedResult presented(*deferred);
  EXPECT_EQ(csv_tables(skeleton), tables) << name;
  const std::vector<plots::PlotInfo> skeleton_figures = plots::plots_for(job, skeleton);
  EXPECT_EQ(skeleton_figures.size(), figures.size()) << name;
  for (std::size_t k = 0; k < std::min(figures.size(), skeleton_figures.size()); ++k) {
    EXPECT_EQ(skeleton_figures[k].name, figures[k].name) << name;
    EXPECT_EQ(skeleton_figures[k].title, figures[k].title) << name;
    EXPECT_EQ(skeleton_figures[k].kind, figures[k].kind) << name;
  }
  for (const plots::PlotInfo& figure : figures) {
    // The whole document's arrays are not the left-out ones: it draws as it always did.
    const std::optional<std::string> expected = plots::render_plot(job, result, figure.name);
    std::optional<std::string> got;
    try {
      got = plots::render_plot(job, skeleton, figure.name);
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << ": the figure " << figure.name << ": " << e.what();
      continue;
    }
    ASSERT_TRUE(expected && got) << name << " " << figure.name;
    EXPECT_TRUE(*got == *expected) << name << ": the figure " << figure.name << " differs";
  }
  for (const std::string& table : tables) {
    try {
      EXPECT_TRUE(whole_csv(skeleton, table) == whole_csv(result, table)) << name << ": the table " << table << " differs";
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << ": the table " << table << ": " << e.what();
    }
  }
}

TEST(DeferredResultTest, EveryExamplePresentsTheSameFiguresAndTablesWithItsArraysLeftInTheText) {
  for (const JobKind& kind : job_kind_registry()) {
    for (const std::string_view example : kind.examples) {
      const std::string name(example);
      const json job = json::parse(*resource("api/examples/" + name + ".json"));
      const json result = run_job(job);
      // Arrays of numbers only, then of objects too (an array of objects left out holds its
      // elements' arrays of numbers in them).
      for (const std::size_t min_objects : {std::size_t{0}, std::size_t{1}}) {
        try {
          expect_presented_alike(name, job, result, min_objects);
        } catch (const std::exception& e) {
          ADD_FAILURE() << name << ": " << e.what();
        }
      }
    }
  }
}

TEST(DeferredResultTest, ElementsReadBackAsNlohmannParsesThem) {
  // Integers (signed, unsigned, beyond 64 bits), doubles in every spelling, nulls, spaces.
  TextBytes bytes{R"({"a": [ -3, 0, -0, 18446744073709551615, 18446744073709551616, -9223372036854775809,
    1.5, -2.5e-3, 1E10, 5e-324, 0.1, null , 7 ], "b": [1, 2], "c": [1, 2, 3, "x", 2.5], "d": [[1, 2], 3]})"};
  const json whole = json::parse(bytes.text);
  const auto deferred = DeferredResult::parse(bytes.source(), bytes.text.size(), 2);
  const json& skeleton = deferred->document();
  const DeferredArray* a = deferred->deferred(skeleton.at("a"));
  ASSERT_NE(a, nullptr);
  ASSERT_NE(deferred->deferred(skeleton.at("b")), nullptr);
  // An array with anything but numbers and nulls stays whole, its first elements read back.
  EXPECT_EQ(deferred->deferred(skeleton.at("c")), nullptr);
  EXPECT_EQ(skeleton.at("c"), whole.at("c"));
  // An array of arrays stays, its inner array of numbers is left out.
  ASSERT_EQ(skeleton.at("d").size(), 2u);
  EXPECT_NE(deferred->deferred(skeleton.at("d").at(0)), nullptr);
  EXPECT_EQ(skeleton.at("d").at(1), 3);
  ASSERT_EQ(a->count, whole.at("a").size());
  DeferredArrayCursor cursor = deferred->cursor(*a, 64);  // pieces smaller than the text
  for (const json& expected : whole.at("a")) {
    const json got = cursor.next();
    EXPECT_EQ(got.type(), expected.type()) << expected.dump();
    EXPECT_EQ(got.dump(), expected.dump());
  }
  const std::vector<double> values = deferred->doubles(*a);
  ASSERT_EQ(values.size(), whole.at("a").size());
  EXPECT_EQ(values[6], 1.5);
  EXPECT_TRUE(std::isnan(values[11]));
  // Outside a PresentedResult scope nothing is read back: the array is as empty as it looks.
  EXPECT_EQ(presented_result(), nullptr);
  EXPECT_EQ(presented_deferred(skeleton.at("a")), nullptr);
  {
    const PresentedResult presented(*deferred);
    EXPECT_EQ(presented_deferred(skeleton.at("a")), a);
  }
  EXPECT_EQ(presented_result(), nullptr);
}

TEST(DeferredResultTest, DoublesReadBackBitForBitAsNlohmannParsesThem) {
  // Doubles of every magnitude (subnormals, near the largest, random mantissas) as dump() writes
  // them, and integers of every size: read back from the text exactly as json::parse gives them.
  std::mt19937_64 random(27);
  json values = json::array();
  for (int k = 0; k < 20000; ++k) {
    const std::uint64_t bits = random();
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
    values.push_back(static_cast<std::int64_t>(random()));
    values.push_back(static_cast<std::uint64_t>(random()));
    values.push_back(std::ldexp(static_cast<double>(random() >> 11), -(static_cast<int>(random() % 1100))));
  }
  values.push_back(std::numeric_limits<double>::denorm_min());
  values.push_back(std::numeric_limits<double>::max());
  values.push_back(-std::numeric_limits<double>::min());
  TextBytes bytes{json{{"v", values}}.dump()};
  const json whole = json::parse(bytes.text);
  const auto deferred = DeferredResult::parse(bytes.source(), bytes.text.size(), 1);
  const DeferredArray* array = deferred->deferred(deferred->document().at("v"));
  ASSERT_NE(array, nullptr);
  DeferredArrayCursor cursor = deferred->cursor(*array, 4096);
  std::size_t differing = 0;
  for (const json& expected : whole.at("v")) {
    const json got = cursor.next();
    if (got.type() != expected.type() || got.dump() != expected.dump() ||
        (expected.is_number_float() && std::memcmp(&got.get_ref<const double&>(), &expected.get_ref<const double&>(),
                                                   sizeof(double)) != 0)) {
      ++differing;
    }
  }
  EXPECT_EQ(differing, 0u);
}

TEST(DeferredResultTest, NothingIsLeftOutBelowTheThresholdOrWithoutOne) {
  TextBytes bytes{R"({"a": [1, 2, 3], "b": {"c": [4.5, null]}})"};
  const json whole = json::parse(bytes.text);
  EXPECT_EQ(DeferredResult::parse(bytes.source(), bytes.text.size(), 0)->document(), whole);
  EXPECT_EQ(DeferredResult::parse(bytes.source(), bytes.text.size(), 4)->document(), whole);
  EXPECT_EQ(DeferredResult::parse(bytes.source(), bytes.text.size(), 3)->deferred_count(), 1u);
  EXPECT_EQ(DeferredResult::parse(bytes.source(), bytes.text.size(), 2)->deferred_count(), 2u);
}

TEST(DeferredResultTest, ArraysOfObjectsAreLeftOutAndReadBackOneElementAtATime) {
  // Strings with brackets, braces, quotes and escapes; nested objects and arrays; an element
  // longer than the cursor's buffer; an array that turns out not to hold objects only.
  std::string long_text(5000, 'x');
  TextBytes bytes{R"({"rows": [ {"a": 1, "s": "]}{[\"\\", "n": {"m": [1, 2.5, null]}}, {"a": -2, "t": true},
    {"a": 3, "long": ")" + long_text + R"(", "e": []}, {} ], "few": [{"a": 1}], "mixed": [{"a": 1}, {"b": 2}, 3],
    "nested": [{"rows": [{"x": 1}, {"x": 2}]}, {"rows": []}], "v": [1, 2, 3], "after": "]"})"};
  const json whole = json::parse(bytes.text);
  const auto deferred = DeferredResult::parse(bytes.source(), bytes.text.size(), 3, 2);
  const json& skeleton = deferred->document();
  const DeferredArray* rows = deferred->deferred(skeleton.at("rows"));
  ASSERT_NE(rows, nullptr);
  EXPECT_TRUE(rows->objects);
  EXPECT_EQ(rows->count, 4u);
  EXPECT_EQ(deferred->deferred(skeleton.at("few")), nullptr);
  EXPECT_EQ(skeleton.at("few"), whole.at("few"));
  EXPECT_EQ(deferred->deferred(skeleton.at("mixed")), nullptr);
  EXPECT_EQ(skeleton.at("mixed"), whole.at("mixed"));
  ASSERT_NE(deferred->deferred(skeleton.at("nested")), nullptr);
  ASSERT_NE(deferred->deferred(skeleton.at("v")), nullptr);
  EXPECT_FALSE(deferred->deferred(skeleton.at("v"))->objects);
  EXPECT_EQ(skeleton.at("after"), "]");
  EXPECT_EQ(skeleton.size(), whole.size());
  DeferredArrayCursor cursor = deferred->cursor(*rows, 64);  // smaller than the long element
  for (const json& expected : whole.at("rows")) EXPECT_EQ(cursor.next().dump(), expected.dump());
  EXPECT_TRUE(cursor.next().is_null());
  {
    const PresentedResult presented(*deferred);
    EXPECT_EQ(element_count(skeleton.at("rows")), 4u);
    EXPECT_EQ(element_count(skeleton.at("few")), 1u);
    std::vector<json> got;
    for (const json& row : elements_of(skeleton.at("rows"), 64)) got.push_back(row);
    EXPECT_EQ(json(got), whole.at("rows"));
    got.clear();
    for (const json& row : elements_of(skeleton.at("nested"))) got.push_back(row);
    EXPECT_EQ(json(got), whole.at("nested"));
    got.clear();
    for (const json& row : elements_of(skeleton.at("mixed"))) got.push_back(row);
    EXPECT_EQ(json(got), whole.at("mixed"));
    json storage;
    EXPECT_EQ(first_element(skeleton.at("rows"), storage), whole.at("rows").at(0));
    EXPECT_EQ(first_element(skeleton.at("few"), storage), whole.at("few").at(0));
    json whole_storage;
    EXPECT_EQ(whole_array(skeleton.at("rows"), whole_storage), whole.at("rows"));
  }
  // Objects only: the arrays of numbers stay (and the other way round).
  const auto objects_only = DeferredResult::parse(bytes.source(), bytes.text.size(), 0, 1);
  EXPECT_EQ(objects_only->deferred(objects_only->document().at("v")), nullptr);
  EXPECT_NE(objects_only->deferred(objects_only->document().at("few")), nullptr);
  const auto numbers_only = DeferredResult::parse(bytes.source(), bytes.text.size(), 4, 0);
  EXPECT_EQ(numbers_only->deferred_count(), 0u);
  EXPECT_TRUE(numbers_only->document() == whole);
}

TEST(DeferredResultTest, AnArrayOfObjectsThatIsNotJsonIsAnErrorWhenRead) {
  TextBytes bytes{R"({"rows": [{"a": 1}, {"a": 2}, {"a": 3,, }], "b": 1})"};
  const auto deferred = DeferredResult::parse(bytes.source(), bytes.text.size(), 0, 1);
  const DeferredArray* rows = deferred->deferred(deferred->document().at("rows"));
  ASSERT_NE(rows, nullptr);
  DeferredArrayCursor cursor = deferred->cursor(*rows, 64);
  cursor.next();
  cursor.next();
  EXPECT_THROW(cursor.next(), std::runtime_error);
}

TEST(DeferredResultTest, TextThatIsNotJsonIsAnError) {
  TextBytes bytes{R"({"a": [1, 2, )"};
  EXPECT_THROW(DeferredResult::parse(bytes.source(), bytes.text.size(), 1), std::runtime_error);
}


}  // namespace
}  // namespace aeroresp::api
