// The catalogs (vehicles, winds, surfaces) are read entry by entry as jobs name them: a named
// entry is found through its own file, api/catalog/<group>/<name>.json. These tests hold the
// catalogs to that rule (every entry is named by its file's stem, once), check that each
// lookup by name returns the entry that carries that name, and that an unknown name is still
// refused at its field with the whole list of known names. Schemas are compiled when a kind is
// first validated, only that kind's: every kind's own schema still admits its examples and
// refuses a stray member, whichever kinds were validated before.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/jobs/job_kinds.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/resources.hpp"
#include "api/inputs/surface_catalog.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "api/inputs/wind_json.hpp"
#include "tests/api/problem_testing.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

// The stem of every embedded file under `prefix`, and the name each document gives itself.
struct CatalogFile {
  std::string stem;
  std::string name;
};

std::vector<CatalogFile> catalog_files(std::string_view prefix) {
  std::vector<CatalogFile> files;
  for (const std::string_view resource_name : resource_names(prefix)) {
    std::string stem(resource_name.substr(prefix.size()));
    stem = stem.substr(0, stem.rfind(".json"));
    const json document = json::parse(*resource(resource_name));
    files.push_back({stem, document.value("name", stem)});
  }
  return files;
}

void expect_named_by_their_stems(std::string_view prefix, const std::vector<std::string>& listed) {
  const std::vector<CatalogFile> files = catalog_files(prefix);
  ASSERT_FALSE(files.empty()) << prefix;
  std::set<std::string> names;
  for (const CatalogFile& f : files) {
    EXPECT_EQ(f.name, f.stem) << prefix << f.stem << ".json names itself '" << f.name
                              << "': a lookup by name reads the file of that name first";
    EXPECT_TRUE(names.insert(f.name).second) << "two entries are named '" << f.name << "'";
  }
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.end()), listed) << prefix;
}

TEST(LazyCatalog, EveryVehicleIsNamedByItsFileAndListed) {
  expect_named_by_their_stems("api/catalog/vehicles/", catalog_vehicle_names());
}

TEST(LazyCatalog, EveryWindIsNamedByItsFileAndListed) {
  expect_named_by_their_stems("api/catalog/winds/", catalog_wind_names());
}

TEST(LazyCatalog, EverySurfaceIsNamedByItsFileAndListed) {
  expect_named_by_their_stems("api/catalog/surfaces/", surface_catalog_names());
}

TEST(LazyCatalog, EachNameFindsTheEntryThatCarriesIt) {
  for (const std::string& name : catalog_vehicle_names()) {
    const auto vehicle = catalog_vehicle(name);
    ASSERT_NE(vehicle, nullptr) << name;
    EXPECT_EQ(vehicle->name, name);
    ASSERT_NE(catalog_vehicle_document(name), nullptr);
    EXPECT_EQ(catalog_vehicle_document(name)->at("name"), name);
    EXPECT_EQ(catalog_vehicle(name), vehicle) << "a second lookup returns the entry already read";
  }
  for (const std::string& name : catalog_wind_names()) {
    ASSERT_NE(catalog_wind_document(name), nullptr) << name;
    // A generator model (its amplitude a required input) is a document, not a profile.
    if (!catalog_wind_document(name)->contains("generator_model")) {
      ASSERT_NE(catalog_wind(name), nullptr) << name;
    }
    EXPECT_EQ(catalog_wind_document(name)->value("name", name), name);
  }
  for (const std::string& name : surface_catalog_names()) {
    ASSERT_NE(surface_catalog_document(name), nullptr) << name;
    EXPECT_EQ(surface_catalog_document(name)->at("name"), name);
  }
}

TEST(LazyCatalog, UnknownNamesFindNothing) {
  // Names no file is called by, including ones that look like paths to other files.
  for (const char* name : {"saturn-c9-imaginary", "", "../winds/profile-1-like", "SATURN-C5-LIKE"}) {
    EXPECT_EQ(catalog_vehicle(name), nullptr) << name;
    EXPECT_EQ(catalog_vehicle_document(name), nullptr) << name;
    EXPECT_EQ(catalog_wind(name), nullptr) << name;
    EXPECT_EQ(surface_catalog_document(name), nullptr) << name;
  }
}

// A wind_response job on the catalog vehicle and wind, with one member replaced.
json wind_response_with(const char* member, const json& value) {
  json job = {{"kind", "wind_response"},
              {"vehicle", "saturn-c5-like"},
              {"flight_times_s", {70}},
              {"aero", {"PWLG"}},
              {"wind", "profile-1-like"}};
  job[member] = value;
  return job;
}

void expect_refused_at(const json& job, int status, const std::string& slug, const std::string& pointer,
                       const std::vector<std::string>& known) {
  const Problem p = testing::problem_of(job);
  EXPECT_EQ(p.status, status) << p.detail;
  EXPECT_NE(p.type.find(slug), std::string::npos) << p.type;
  EXPECT_EQ(p.pointer, pointer);
  for (const std::string& name : known) {
    EXPECT_NE(p.detail.find(name), std::string::npos) << "the detail lists '" << name << "': " << p.detail;
  }
}

TEST(LazyCatalog, UnknownVehicleIsRefusedAtItsFieldListingEveryVehicle) {
  expect_refused_at(wind_response_with("vehicle", "saturn-c9-imaginary"), 404, "unknown-vehicle", "/vehicle",
                    catalog_vehicle_names());
}

TEST(LazyCatalog, UnknownWindIsRefusedAtItsFieldListingEveryWind) {
  expect_refused_at(wind_response_with("wind", "profile-9-imaginary"), 404, "unknown-wind", "/wind",
                    catalog_wind_names());
}

TEST(LazyCatalog, UnknownSurfaceIsRefusedAtItsFieldListingEverySurface) {
  const json job = {{"kind", "flutter"},
                    {"model", {{"catalog", "sws-9-imaginary"}}},
                    {"aerodynamics", "supersonic"},
                    {"method", "pk"},
                    {"speed", {{"from", 200}, {"to", 900}, {"count", 3}}}};
  expect_refused_at(job, 404, "unknown-surface", "/model/catalog", surface_catalog_names());
}

TEST(LazySchemas, EveryKindsSchemaAdmitsItsExamplesAndRefusesAStrayMember) {
  for (const JobKind& kind : job_kind_registry()) {
    for (const std::string_view example : kind.examples) {
      const std::string name = "api/examples/" + std::string(example) + ".json";
      ASSERT_TRUE(resource(name).has_value()) << name;
      json job = json::parse(*resource(name));
      EXPECT_EQ(&validate_job_request(job), &kind) << name;
      job["not_a_member_of_any_kind"] = 1;
      const Problem p = testing::problem_from([&] { validate_job_request(job); });
      EXPECT_EQ(p.status, 422) << name << ": " << p.detail;
      EXPECT_EQ(p.pointer, "/not_a_member_of_any_kind") << name << ": " << p.detail;
    }
  }
}

}  // namespace
}  // namespace aeroresp::api
