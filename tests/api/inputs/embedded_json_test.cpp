// api/inputs/embedded_json: the reader of the programs' own documents builds the tree
// nlohmann::json::parse builds, value for value and type for type, for every embedded document
// and for the corners of the grammar (escapes, surrogate pairs, integers beyond 64 bits, -0).

#include "api/inputs/embedded_json.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace aeroresp::api
