// api/openapi.yaml (bundled by scripts/bundle-openapi) lists the registry's kinds
// (api/jobs/job_kinds.cpp), no more and no fewer, and maps each to its request and result schema.

#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "api/jobs/job_kinds.hpp"
#include "server/http/openapi_document.hpp"

namespace aeroresp::server {
namespace {

using nlohmann::json;

std::set<std::string> registry_kind_names() {
  std::set<std::string> names;
  for (const api::JobKind& kind : api::job_kind_registry()) names.emplace(kind.name);
  return names;
}

TEST(OpenApiKinds, KindEnumEqualsRegistry) {
  const json& kind_schema = openapi_document().at("components").at("schemas").at("Kind");
  const auto listed = kind_schema.at("enum").get<std::vector<std::string>>();
  EXPECT_EQ(std::set<std::string>(listed.begin(), listed.end()), registry_kind_names());
  EXPECT_EQ(listed.size(), registry_kind_names().size());
}

// Job and Result are a oneOf over every kind's schema, with a discriminator on `kind` whose
// mapping names each registered kind and a schema that exists.
TEST(OpenApiKinds, JobAndResultMapEveryKindToItsSchema) {
  const json& schemas = openapi_document().at("components").at("schemas");
  for (const char* which : {"Job", "Result"}) {
    SCOPED_TRACE(which);
    const json& union_schema = schemas.at(which);
    EXPECT_EQ(union_schema.at("oneOf").size(), registry_kind_names().size());
    const json& mapping = union_schema.at("discriminator").at("mapping");
    std::set<std::string> mapped;
    for (const auto& [kind, ref] : mapping.items()) {
      mapped.insert(kind);
      const std::string prefix = "#/components/schemas/";
      ASSERT_EQ(ref.get<std::string>().rfind(prefix, 0), 0u) << ref;
      EXPECT_TRUE(schemas.contains(ref.get<std::string>().substr(prefix.size()))) << ref;
    }
    EXPECT_EQ(mapped, registry_kind_names());
  }
}

}  // namespace
}  // namespace aeroresp::server
