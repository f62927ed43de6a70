// The user's documents say what the service does today: README.md lists every server option and
// the limits a client meets; README, docs/ and the API descriptions of api/openapi.yaml speak of
// the service, never of issue numbers; every repository file the Markdown documents name exists.

#include <fnmatch.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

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

// Every Markdown document of the repository (README.md, docs/, each folder's README), not the
// build trees or the installed npm tooling.
std::vector<std::filesystem::path> markdown_documents() {
  std::vector<std::filesystem::path> files;
  auto it = std::filesystem::recursive_directory_iterator(kRoot);
  for (; it != std::filesystem::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name.rfind("build", 0) == 0 || name == "node_modules" || name == "vendor" ||
                               name.front() == '.' || it->path() == kRoot / "tests" / "regression" / "cases")) {
      it.disable_recursion_pending();
    } else if (it->is_regular_file() && it->path().extension() == ".md") {
      files.push_back(it->path());
    }
  }
  return files;
}

// Whether `components` (a relative path whose components may hold shell wildcards) names at least
// one file or folder under `base`.
bool matches_under(const std::filesystem::path& base, const std::vector<std::string>& components, std::size_t k) {
  if (k == components.size()) return true;
  const std::string& part = components[k];
  if (part.find_first_of("*?[") == std::string::npos) {
    return std::filesystem::exists(base / part) && matches_under(base / part, components, k + 1);
  }
  if (!std::filesystem::is_directory(base)) return false;
  for (const auto& entry : std::filesystem::directory_iterator(base)) {
    if (fnmatch(part.c_str(), entry.path().filename().c_str(), 0) == 0 &&
        matches_under(entry.path(), components, k + 1)) {
      return true;
    }
  }
  return false;
}

// `dir/name.*` and `dir/*/job.json` as a shell would glob them; `a/{b,c}.hpp` each alternative.
// Relative to the repository or to the document's own folder.
bool named_files_exist(const std::filesystem::path& document, const std::string& reference) {
  if (const auto brace = reference.find('{'); brace != std::string::npos) {
    const auto close = reference.find('}', brace);
    if (close == std::string::npos) return false;
    const std::string head = reference.substr(0, brace), tail = reference.substr(close + 1);
    std::stringstream alternatives(reference.substr(brace + 1, close - brace - 1));
    std::string alternative;
    while (std::getline(alternatives, alternative, ',')) {
      if (!named_files_exist(document, head + alternative + tail)) return false;
    }
    return true;
  }
  std::vector<std::string> components;
  std::stringstream parts(reference);
  for (std::string part; std::getline(parts, part, '/');) {
    if (!part.empty()) components.push_back(part);
  }
  return matches_under(kRoot, components, 0) || matches_under(document.parent_path(), components, 0);
}

TEST(UserDocs, EveryRepositoryFileTheDocumentsNameExists) {
  // A path in backticks that starts with one of the repository's top folders.
  const std::regex reference(
      R"(`((?:core|api|server|apps|tests|scripts|docs|schemas|dashboard|packaging|docker|cmake|clients)/[^`\s]*)`)");
  const auto files = markdown_documents();
  EXPECT_GT(files.size(), 30u);
  std::size_t checked = 0;
  for (const auto& file : files) {
    const std::string text = read_text(file);
    for (auto m = std::sregex_iterator(text.begin(), text.end(), reference); m != std::sregex_iterator(); ++m) {
      std::string path = (*m)[1].str();
      path = std::regex_replace(path, std::regex(R"(:[0-9].*$)"), "");  // file.cpp:123
      path = std::regex_replace(path, std::regex(R"([.,;:)]+$)"), "");
      // Placeholders of the how-to (a new kind `my_kind`, `jobs/<kind>/`) name no file, and npm's
      // node_modules is installed by the browser tests, not kept in the repository.
      if (path.find("my_kind") != std::string::npos || path.find('<') != std::string::npos ||
          path.find("node_modules") != std::string::npos) {
        continue;
      }
      ++checked;
      EXPECT_TRUE(named_files_exist(file, path)) << file << " names `" << path << "`, which is not in the repository";
    }
  }
  EXPECT_GT(checked, 200u);
}

}  // namespace
}  // namespace aeroresp::server
