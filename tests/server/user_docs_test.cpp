// The user's documents say what the service does today: README.md lists every server option and
// the limits a client meets; README, docs/ and the API descriptions of api/openapi.yaml speak of
// the service, never of issue numbers.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "server/http/server_options.hpp"

namespace aeroresp::server {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::filesystem::path kRoot = AERORESP_SOURCE_DIR;

TEST(UserDocs, ReadmeListsEveryServerOptionAndTheWaitLimit) {
  const std::string readme = read_text(kRoot / "README.md");
  ASSERT_FALSE(readme.empty());
  ServerOptions options;
  for (const auto& option : server_option_table(options)) {
    EXPECT_NE(readme.find("--" + option.name), std::string::npos) << "README.md does not list --" << option.name;
  }
  EXPECT_TRUE(std::regex_search(readme, std::regex(R"(`\?wait` is at most 60 s)"))) << "the ?wait cap";
  // The README opens with what the service answers and a first job, before any build internals.
  const std::size_t first_job = readme.find("## A first job");
  ASSERT_NE(first_job, std::string::npos);
  for (const char* internal : {"unity batch", "precompiled", "ccache", "1,190 s"}) {
    const std::size_t at = readme.find(internal);
    ASSERT_NE(at, std::string::npos) << internal;
    EXPECT_GT(at, readme.find("## For contributors")) << internal << " belongs to the contributor section";
  }
}

TEST(UserDocs, NoIssueNumbersInUserFacingText) {
  const std::regex issue(R"(\b[Ii]ssues? #?[0-9]+)");
  std::vector<std::filesystem::path> files = {kRoot / "README.md", kRoot / "api" / "openapi.yaml"};
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kRoot / "docs")) {
    if (entry.is_regular_file() && entry.path().extension() == ".md") files.push_back(entry.path());
  }
  for (const auto& entry : std::filesystem::directory_iterator(kRoot / "schemas")) {
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  }
  EXPECT_GT(files.size(), 20u);
  for (const auto& file : files) {
    const std::string text = read_text(file);
    std::smatch m;
    EXPECT_FALSE(std::regex_search(text, m, issue)) << file << ": '" << m.str() << "'";
  }
}

}  // namespace
}  // namespace aeroresp::server
