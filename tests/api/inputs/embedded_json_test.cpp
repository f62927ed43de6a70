// api/inputs/embedded_json: the reader of the programs' own documents builds the tree
// nlohmann::json::parse builds, value for value and type for type, for every embedded document
// and for the corners of the grammar (escapes, surrogate pairs, integers beyond 64 bits, -0).

#include "api/inputs/embedded_json.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "api/resources.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

// Equal types and equal values all the way down: 1, 1u and 1.0 differ here (== would equate
// them), and doubles compare by their bits (-0.0 is not 0.0).
::testing::AssertionResult same_tree(const json& a, const json& b, const std::string& at = "") {
  if (a.type() != b.type()) {
    return ::testing::AssertionFailure() << at << ": type " << a.type_name() << " vs " << b.type_name();
  }
  switch (a.type()) {
    case json::value_t::object: {
      if (a.size() != b.size()) return ::testing::AssertionFailure() << at << ": " << a.size() << " vs " << b.size() << " members";
      for (auto it = a.begin(), jt = b.begin(); it != a.end(); ++it, ++jt) {
        if (it.key() != jt.key()) return ::testing::AssertionFailure() << at << ": member " << it.key() << " vs " << jt.key();
        if (auto r = same_tree(it.value(), jt.value(), at + "/" + it.key()); !r) return r;
      }
      return ::testing::AssertionSuccess();
    }
    case json::value_t::array: {
      if (a.size() != b.size()) return ::testing::AssertionFailure() << at << ": " << a.size() << " vs " << b.size() << " elements";
      for (std::size_t i = 0; i < a.size(); ++i) {
        if (auto r = same_tree(a[i], b[i], at + "/" + std::to_string(i)); !r) return r;
      }
      return ::testing::AssertionSuccess();
    }
    case json::value_t::number_float: {
      const double x = a.get<double>(), y = b.get<double>();
      if (std::memcmp(&x, &y, sizeof x) != 0) return ::testing::AssertionFailure() << at << ": " << x << " vs " << y;
      return ::testing::AssertionSuccess();
    }
    default:
      if (a != b) return ::testing::AssertionFailure() << at << ": " << a.dump() << " vs " << b.dump();
      return ::testing::AssertionSuccess();
  }
}

TEST(EmbeddedJson, EveryEmbeddedDocumentReadsAsNlohmannReadsIt) {
  std::size_t documents = 0;
  for (const std::string_view name : resource_names("")) {
    if (name.size() < 5 || name.substr(name.size() - 5) != ".json") continue;
    const std::string_view text = *resource(name);
    EXPECT_TRUE(same_tree(read_embedded_json(text), json::parse(text))) << name;
    ++documents;
  }
  EXPECT_GT(documents, 40u);  // the schemas, the catalog's entries and the examples
}

TEST(EmbeddedJson, CornersOfTheGrammarReadAsNlohmannReadsThem) {
  for (const char* text : {
           R"({"a": [1, -1, 0, -0, 1.0, -0.0, 1e3, 1E-3, 2.5e+10, 18446744073709551615, 18446744073709551616,
                    -9223372036854775808, -9223372036854775809, 0.1, 1.7976931348623157e308, 5e-324, 4.9e-324]})",
           R"(["", "a\"b\\c\/d\b\f\n\r\t", "\u00e9\u20ac\ud83d\ude00", "é€😀", "\u0000x"])",
           R"( { "k" : true , "k" : false, "n": null, "o": {}, "e": [] } )",
           R"([[[[]]], {"x": {"y": {"z": [0]}}}])",
           "3.14159",
       }) {
    EXPECT_TRUE(same_tree(read_embedded_json(text), json::parse(text))) << text;
  }
}

TEST(EmbeddedJson, TextThatIsNotJsonIsRefusedWithItsByte) {
  for (const char* text : {"", "[1,]", "{\"a\" 1}", "[1] 2", "01x", "-", "1.", "1e", "\"open", "[\"\\x\"]", "tru",
                           "[\"\\ud800\"]", "1e400"}) {
    EXPECT_THROW(read_embedded_json(text), std::invalid_argument) << text;
  }
  try {
    read_embedded_json("[1, 2, x]");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("byte 8"), std::string::npos) << e.what();
  }
}

// The skim's spans read as the tree's members and elements, for every embedded object and
// array at the top of a document and one level down (a catalog vehicle's bands).
TEST(EmbeddedJsonSkim, MembersAndElementsAreTheTreesOwn) {
  std::size_t objects = 0, arrays = 0;
  const auto check_object = [&](std::string_view text, const json& tree, const std::string& at) {
    const auto members = embedded_object_members(text);
    ASSERT_EQ(members.size(), tree.size()) << at;
    std::size_t i = 0;
    for (auto it = tree.begin(); it != tree.end(); ++it, ++i) {
      // The tree orders its members by name; the skim keeps the text's order.
      const auto found = std::find_if(members.begin(), members.end(), [&](const EmbeddedMember& m) { return m.name == it.key(); });
      ASSERT_NE(found, members.end()) << at << "/" << it.key();
      EXPECT_TRUE(same_tree(read_embedded_json(found->value), it.value())) << at << "/" << it.key();
      const auto first = embedded_object_member(text, it.key());
      ASSERT_TRUE(first.has_value()) << at << "/" << it.key();
      EXPECT_EQ(*first, found->value) << at << "/" << it.key();
    }
    EXPECT_FALSE(embedded_object_member(text, "no such member").has_value()) << at;
    ++objects;
  };
  for (const std::string_view name : resource_names("")) {
    if (name.size() < 5 || name.substr(name.size() - 5) != ".json") continue;
    const std::string_view text = *resource(name);
    const json tree = json::parse(text);
    if (tree.is_object()) {
      check_object(text, tree, std::string(name));
      for (const EmbeddedMember& m : embedded_object_members(text)) {
        const json value = json::parse(m.value);
        if (value.is_object()) check_object(m.value, value, std::string(name) + "/" + std::string(m.name));
        if (!value.is_array()) continue;
        const auto elements = embedded_array_elements(m.value);
        ASSERT_EQ(elements.size(), value.size()) << name << "/" << m.name;
        // The same elements, and the same members, in one pass over the document.
        std::vector<std::string_view> in_passing;
        const auto members = embedded_object_members(text, m.name, in_passing);
        EXPECT_EQ(in_passing, elements) << name << "/" << m.name;
        const auto plain = embedded_object_members(text);
        ASSERT_EQ(members.size(), plain.size()) << name;
        for (std::size_t i = 0; i < members.size(); ++i) {
          EXPECT_EQ(members[i].name, plain[i].name) << name;
          EXPECT_EQ(members[i].value, plain[i].value) << name << "/" << members[i].name;
        }
        for (std::size_t k = 0; k < elements.size(); ++k) {
          EXPECT_TRUE(same_tree(read_embedded_json(elements[k]), value[k])) << name << "/" << m.name << "/" << k;
          if (value[k].is_object()) check_object(elements[k], value[k], std::string(name) + "/" + std::string(m.name));
        }
        ++arrays;
      }
    }
  }
  EXPECT_GT(objects, 100u);
  EXPECT_GT(arrays, 20u);
}

TEST(EmbeddedJsonSkim, CornersAndRefusals) {
  const std::string text = R"( { "a" : [1, {"b": "x}]\"y"}] , "c":-2.5e3,"d" :"q,\\" ,"e":{}, "f": [] } )";
  const auto members = embedded_object_members(text);
  ASSERT_EQ(members.size(), 5u);
  EXPECT_EQ(members[0].name, "a");
  EXPECT_EQ(members[0].value, R"([1, {"b": "x}]\"y"}])");
  EXPECT_EQ(members[1].value, "-2.5e3");
  EXPECT_EQ(members[2].value, R"("q,\\")");
  EXPECT_EQ(members[3].value, "{}");
  EXPECT_EQ(members[4].value, "[]");
  std::vector<std::string_view> in_passing = {"stale"};
  EXPECT_EQ(embedded_object_members(text, "c", in_passing).size(), 5u);
  EXPECT_TRUE(in_passing.empty());  // "c" is no array
  EXPECT_EQ(embedded_object_members(text, "a", in_passing)[0].value, members[0].value);
  ASSERT_EQ(in_passing.size(), 2u);
  EXPECT_EQ(in_passing[1], R"({"b": "x}]\"y"})");
  EXPECT_TRUE(embedded_array_elements(" [ ] ").empty());
  EXPECT_TRUE(embedded_object_members("{}").empty());
  const auto elements = embedded_array_elements(R"([true, null, "]", [[]], {"k": [1]}])");
  ASSERT_EQ(elements.size(), 5u);
  EXPECT_EQ(elements[2], R"("]")");
  EXPECT_EQ(elements[4], R"({"k": [1]})");
  for (const char* bad : {"", "[1]", "{\"a\" 1}", "{\"a\": [1}", "{\"a\": \"open}", "{\"a\": 1,}", "{\"a\": 1} x", "{\"a\":}"}) {
    EXPECT_THROW(embedded_object_members(bad), std::invalid_argument) << bad;
  }
  for (const char* bad : {"{}", "[1, [2]", "[1,]", "[1] 2"}) {
    EXPECT_THROW(embedded_array_elements(bad), std::invalid_argument) << bad;
  }
}

}  // namespace
}  // namespace aeroresp::api
