// api/openapi.yaml is self-contained (one file for client generators): every $ref points inside the document and
// resolves, Job and Result are discriminated on `kind` over every kind, and info.version is the
// project's (the CLI prints the CMake project version).

#include "server/http/openapi_document.hpp"

#include <array>
#include <cstdio>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api/resources.hpp"

namespace aeroresp::server {
namespace {

using nlohmann::json;

void collect_refs(const json& node, std::set<std::string>& refs) {
  if (node.is_object()) {
    for (const auto& [key, value] : node.items()) {
      if (key == "$ref" && value.is_string()) refs.insert(value.get<std::string>());
      collect_refs(value, refs);
    }
  } else if (node.is_array()) {
    for (const json& item : node) collect_refs(item, refs);
  }
}

TEST(OpenApiDocument, EveryReferenceResolvesInsideTheDocument) {
  const json& doc = openapi_document();
  std::set<std::string> refs;
  collect_refs(doc, refs);
  ASSERT_GT(refs.size(), 20u);
  for (const std::string& ref : refs) {
    ASSERT_EQ(ref.rfind("#/", 0), 0u) << "reference outside the document: " << ref;
    EXPECT_TRUE(doc.contains(json::json_pointer(ref.substr(1)))) << "unresolved: " << ref;
  }
}

TEST(OpenApiDocument, JobAndResultAreDiscriminatedOnKindOverEveryKind) {
  const json& schemas = openapi_document().at("components").at("schemas");
  const json& kinds = schemas.at("Kind").at("enum");
  ASSERT_GE(kinds.size(), 6u);
  for (const char* union_name : {"Job", "Result"}) {
    const json& u = schemas.at(union_name);
    EXPECT_EQ(u.at("discriminator").at("propertyName"), "kind");
    const json& mapping = u.at("discriminator").at("mapping");
    EXPECT_EQ(mapping.size(), kinds.size()) << union_name;
    EXPECT_EQ(u.at("oneOf").size(), kinds.size()) << union_name;
    for (const json& kind : kinds) {
      const std::string k = kind.get<std::string>();
      ASSERT_TRUE(mapping.contains(k)) << union_name << " " << k;
      const std::string target = mapping.at(k).get<std::string>();
      const json& member = openapi_document().at(json::json_pointer(target.substr(1)));
      // Each member pins its kind, so the discriminator's value selects exactly one schema.
      EXPECT_EQ(member.at("properties").at("kind").at("const"), k) << target;
      // ... and the same kind's schema is served one by one too.
      const std::string role = std::string(union_name) == "Job" ? "job" : "result";
      EXPECT_TRUE(api::resource("schemas/" + k + "." + role + ".schema.json")) << k;
    }
  }
}

TEST(OpenApiDocument, VersionIsTheProjectVersion) {
  const std::string command = std::string("'") + AERORESP_CLI_PATH + "' --version";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::array<char, 256> buffer{};
  std::string out;
  while (const std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) out.append(buffer.data(), n);
  ::pclose(pipe);
  ASSERT_EQ(out.rfind("aeroresp ", 0), 0u) << out;
  const std::string cli_version = out.substr(9, out.find_first_of("\n ", 9) - 9);
  EXPECT_EQ(openapi_document().at("info").at("version"), cli_version);
}

}  // namespace
}  // namespace aeroresp::server
