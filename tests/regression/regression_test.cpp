// Golden-file regression tests (in the manner of OpenFAST's r-test): every directory under
// tests/regression/cases/ holds
//   job.json         a job description, run through api::run_job (the path the CLI and the
//                    service take);
//   expected.json    the accepted result, written by scripts/regen-golden;
//   tolerances.json  how closely the result must match (all keys optional):
//     {"rtol": 1e-7,                      relative tolerance
//      "channel_atol_fraction": 1e-9,     absolute tolerance of a numeric array (a channel) as a
//                                         fraction of max|expected| over that array
//      "atol": 0.0,                       a fixed absolute tolerance instead of the fraction
//      "overrides": {"/series/PWLG": {"rtol": 1e-6, "atol": ..., "channel_atol_fraction": ...}},
//                                         per JSON pointer prefix (whole reference tokens; the
//                                         longest matching prefix wins, field by field)
//      "ignore": ["/some/pointer"]}       subtrees not compared at all (may be absent on
//                                         either side)
// The comparison walks both trees: every key of expected must be in the result and vice versa;
// strings and booleans must be equal; numbers must satisfy |a - e| <= atol + rtol |e|. A null in
// expected fails (nlohmann::json writes NaN and infinities as null, so a regenerated non-finite
// number must not become a silent pass) unless an enclosing object holds "reason" or "reasons" (a
// value the result says it cannot give, and why); then the result must hold null there too. A
// non-finite number in the result fails.
// On failure the report names the JSON pointer, the index, expected and actual values of the
// first five mismatches of each channel.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"

namespace aeroresp::regression {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// --- tolerances --------------------------------------------------------------------------------

struct Tolerance {
  double rtol = 1e-7;
  double channel_atol_fraction = 1e-9;
  std::optional<double> atol;  // when set, replaces channel_atol_fraction * max|e|
};

struct ToleranceSpec {
  Tolerance defaults;
  std::map<std::string, json> overrides;  // pointer prefix -> {"rtol"?, "atol"?, "channel_atol_fraction"?}
  std::vector<std::string> ignore;

  // Throws std::invalid_argument on an unknown key or a bad value, so that a misspelt
  // tolerance cannot silently fall back to the default.
  static ToleranceSpec from_json(const json& j);

  Tolerance at(const std::string& pointer) const;
  bool ignored(const std::string& pointer) const;
};

// `prefix` covers `pointer` when it is the pointer itself or an ancestor (whole tokens).
bool covers(const std::string& prefix, const std::string& pointer) {
  if (prefix.empty()) return true;
  if (pointer.size() < prefix.size() || pointer.compare(0, prefix.size(), prefix) != 0) return false;
  return pointer.size() == prefix.size() || pointer[prefix.size()] == '/';
}

double tolerance_number(const json& j, const std::string& key, const std::string& where) {
  const auto& v = j.at(key);
  if (!v.is_number() || !(v.get<double>() >= 0.0) || !std::isfinite(v.get<double>())) {
    throw std::invalid_argument(where + "/" + key + " must be a finite number >= 0");
  }
  return v.get<double>();
}

void apply(Tolerance& t, const json& j, const std::string& where, bool top_level) {
  if (!j.is_object()) throw std::invalid_argument(where + " must be an object");
  for (const auto& [key, value] : j.items()) {
    if (key == "rtol") {
      t.rtol = tolerance_number(j, key, where);
    } else if (key == "atol") {
      t.atol = tolerance_number(j, key, where);
    } else if (key == "channel_atol_fraction") {
      t.channel_atol_fraction = tolerance_number(j, key, where);
    } else if (!(top_level && (key == "overrides" || key == "ignore" || key == "comment"))) {
      throw std::invalid_argument("unknown tolerance key '" + where + "/" + key + "'");
    }
  }
}

ToleranceSpec ToleranceSpec::from_json(const json& j) {
  ToleranceSpec spec;
  apply(spec.defaults, j, "", true);
  if (j.contains("overrides")) {
    const auto& o = j.at("overrides");
    if (!o.is_object()) throw std::invalid_argument("/overrides must be an object keyed by JSON pointer");
    for (const auto& [pointer, value] : o.items()) {
      if (!pointer.empty() && pointer.front() != '/') {
        throw std::invalid_argument("override key '" + pointer + "' is not a JSON pointer");
      }
      Tolerance probe;
      apply(probe, value, "/overrides/" + pointer, false);  // validates
      spec.overrides[pointer] = value;
    }
  }
  if (j.contains("ignore")) {
    const auto& ig = j.at("ignore");
    if (!ig.is_array()) throw std::invalid_argument("/ignore must be an array of JSON pointers");
    for (const auto& p : ig) {
      if (!p.is_string() || (!p.get<std::string>().empty() && p.get<std::string>().front() != '/')) {
        throw std::invalid_argument("/ignore holds a non-pointer: " + p.dump());
      }
      spec.ignore.push_back(p.get<std::string>());
    }
  }
  return spec;
}

Tolerance ToleranceSpec::at(const std::string& pointer) const {
  Tolerance t = defaults;
  // Shorter (outer) prefixes first, so that the longest matching prefix has the last word.
  std::vector<const std::pair<const std::string, json>*> hits;
  for (const auto& entry : overrides) {
    if (covers(entry.first, pointer)) hits.push_back(&entry);
  }
  std::sort(hits.begin(), hits.end(), [](auto* a, auto* b) { return a->first.size() < b->first.size(); });
  for (const auto* h : hits) apply(t, h->second, "/overrides/" + h->first, false);
  return t;
}

bool ToleranceSpec::ignored(const std::string& pointer) const {
  return std::any_of(ignore.begin(), ignore.end(), [&](const std::string& p) { return covers(p, pointer); });
}

// --- comparison --------------------------------------------------------------------------------

struct Mismatch {
  std::string pointer;              // of the value, or of the channel for an element
  std::optional<std::size_t> index;  // element of a numeric channel
  std::string expected, actual;
  std::string what;                 // why it failed
};

struct Comparison {
  std::vector<Mismatch> mismatches;
  std::size_t numbers_compared = 0;
  std::size_t channels_compared = 0;

  bool ok() const { return mismatches.empty(); }
  // Grouped by pointer; at most `per_channel` lines for each, with the count of the rest.
  std::string report(std::size_t per_channel = 5) const;
};

std::string num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string token(const std::string& pointer, const std::string& key) {
  std::string escaped;
  for (char c : key) {
    if (c == '~') {
      escaped += "~0";
    } else if (c == '/') {
      escaped += "~1";
    } else {
      escaped += c;
    }
  }
  return pointer + "/" + escaped;
}

bool is_channel(const json& j) {
  return j.is_array() && !j.empty() && std::all_of(j.begin(), j.end(), [](const json& e) { return e.is_number(); });
}

std::string type_of(const json& j) {
  if (is_channel(j)) return "numeric array";
  return j.type_name();
}

class Comparator {
 public:
  explicit Comparator(const ToleranceSpec& spec) : spec_(spec) {}

  // `explained`: an object enclosing e carries "reason" or "reasons", the results' way of saying
  // why values are null (unavailable ratios and fits); only there may expected hold null.
  void walk(const json& e, const json& a, const std::string& p, bool explained = false) {
    if (spec_.ignored(p)) return;
    if (e.is_null()) {
      if (!explained) {
        fail(p, std::nullopt, "null", a.dump(), "expected holds null: was a non-finite number regenerated?");
      } else if (!a.is_null()) {
        fail(p, std::nullopt, "null", short_dump(a), "expected an explained null, result has " + type_of(a));
      }
      return;
    }
    if (e.is_number()) {
      if (!a.is_number()) {
        fail(p, std::nullopt, e.dump(), short_dump(a), "expected a number, result has " + type_of(a));
        return;
      }
      // A scalar is a channel of one value.
      const Tolerance t = spec_.at(p);
      const double ev = e.get<double>();
      number(p, std::nullopt, ev, a.get<double>(), t.atol.value_or(t.channel_atol_fraction * std::abs(ev)), t.rtol);
      return;
    }
    if (is_channel(e)) {
      channel(e, a, p);
      return;
    }
    if (e.is_array()) {
      if (!a.is_array()) {
        fail(p, std::nullopt, "array of " + std::to_string(e.size()), short_dump(a), "result is not an array");
        return;
      }
      if (a.size() != e.size()) {
        fail(p, std::nullopt, std::to_string(e.size()) + " elements", std::to_string(a.size()) + " elements",
             "array length differs");
      }
      for (std::size_t i = 0; i < std::min(e.size(), a.size()); ++i) walk(e[i], a[i], p + "/" + std::to_string(i));
      return;
    }
    if (e.is_object()) {
      if (!a.is_object()) {
        fail(p, std::nullopt, "object", short_dump(a), "result is not an object");
        return;
      }
      const bool has_reason = explained || e.contains("reason") || e.contains("reasons");
      for (const auto& [key, value] : e.items()) {
        const std::string child = token(p, key);
        if (spec_.ignored(child)) continue;
        const auto it = a.find(key);
        if (it == a.end()) {
          fail(child, std::nullopt, short_dump(value), "(absent)", "key missing in the result");
        } else {
          walk(value, *it, child, has_reason);
        }
      }
      for (const auto& [key, value] : a.items()) {
        const std::string child = token(p, key);
        if (!e.contains(key) && !spec_.ignored(child)) {
          fail(child, std::nullopt, "(absent)", short_dump(value), "key in the result but not in expected");
        }
      }
      return;
    }
    // string, boolean
    if (e != a) fail(p, std::nullopt, e.dump(), short_dump(a), "value differs");
  }

  Comparison take() { return std::move(out_); }

 private:
  void channel(const json& e, const json& a, const std::string& p) {
    if (!is_channel(a)) {
      fail(p, std::nullopt, "numeric array of " + std::to_string(e.size()), short_dump(a),
           "result is not a numeric array (" + type_of(a) + ")");
      return;
    }
    ++out_.channels_compared;
    if (a.size() != e.size()) {
      fail(p, std::nullopt, std::to_string(e.size()) + " values", std::to_string(a.size()) + " values",
           "channel length differs");
    }
    double peak = 0.0;
    for (const auto& v : e) peak = std::max(peak, std::abs(v.get<double>()));
    const Tolerance t = spec_.at(p);
    const double atol = t.atol.value_or(t.channel_atol_fraction * peak);
    for (std::size_t i = 0; i < std::min(e.size(), a.size()); ++i) {
      number(p, i, e[i].get<double>(), a[i].get<double>(), atol, t.rtol);
    }
  }

  void number(const std::string& p, std::optional<std::size_t> i, double ev, double av, double atol, double rtol) {
    ++out_.numbers_compared;
    if (!std::isfinite(av)) {
      fail(p, i, num(ev), num(av), "non-finite value in the result");
      return;
    }
    const double bound = atol + rtol * std::abs(ev);
    if (!(std::abs(av - ev) <= bound)) {
      fail(p, i, num(ev), num(av), "|a-e| = " + num(std::abs(av - ev)) + " > " + num(bound));
    }
  }

  static std::string short_dump(const json& j) {
    std::string s = j.dump();
    return s.size() > 80 ? s.substr(0, 77) + "..." : s;
  }

  void fail(const std::string& p, std::optional<std::size_t> i, std::string e, std::string a, std::string what) {
    out_.mismatches.push_back({p, i, std::move(e), std::move(a), std::move(what)});
  }

  const ToleranceSpec& spec_;
  Comparison out_;
};

Comparison compare_json(const json& expected, const json& actual, const ToleranceSpec& spec) {
  Comparator c(spec);
  c.walk(expected, actual, "");
  return c.take();
}

std::string Comparison::report(std::size_t per_channel) const {
  // Keep the order of first appearance, grouping by pointer.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const Mismatch*>> by_pointer;
  for (const auto& m : mismatches) {
    auto& list = by_pointer[m.pointer];
    if (list.empty()) order.push_back(m.pointer);
    list.push_back(&m);
  }
  std::ostringstream s;
  s << mismatches.size() << " mismatch(es) in " << order.size() << " place(s):\n";
  for (const auto& p : order) {
    const auto& list = by_pointer[p];
    s << "  " << (p.empty() ? "(root)" : p) << ": " << list.size() << " mismatch(es)\n";
    for (std::size_t k = 0; k < std::min(per_channel, list.size()); ++k) {
      const auto& m = *list[k];
      s << "    ";
      if (m.index) s << "[" << *m.index << "] ";
      s << "expected " << m.expected << ", actual " << m.actual << " (" << m.what << ")\n";
    }
    if (list.size() > per_channel) s << "    ... and " << list.size() - per_channel << " more\n";
  }
  return s.str();
}

// --- the cases ---------------------------------------------------------------------------------

fs::path cases_dir() { return fs::path(AERORESP_SOURCE_DIR) / "tests" / "regression" / "cases"; }

std::vector<std::string> case_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(cases_dir(), ec)) {
    if (entry.is_directory() && fs::exists(entry.path() / "job.json")) names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  return json::parse(in);
}

class GoldenFile : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenFile, ResultMatchesExpected) {
  const fs::path dir = cases_dir() / GetParam();
  ASSERT_TRUE(fs::exists(dir / "expected.json")) << dir << ": no expected.json (run scripts/regen-golden)";
  ASSERT_TRUE(fs::exists(dir / "tolerances.json")) << dir << ": no tolerances.json";
  const json job = read_json(dir / "job.json");
  const json expected = read_json(dir / "expected.json");
  ToleranceSpec spec;
  try {
    spec = ToleranceSpec::from_json(read_json(dir / "tolerances.json"));
  } catch (const std::invalid_argument& e) {
    FAIL() << dir / "tolerances.json" << ": " << e.what();
  }
  ASSERT_TRUE(expected.is_object() && !expected.empty()) << "expected.json is not a result object";

  json result;
  try {
    result = api::run_job(job);
  } catch (const api::ProblemError& e) {
    FAIL() << "run_job failed: " << e.problem().to_json().dump();
  }
  // How the job used the cache depends on who ran it (CLI, a worker with a warm cache), not on
  // the numbers: it is not part of the golden result.
  result.erase("cache");
  const auto cmp = compare_json(expected, result, spec);
  // Results of scalar fields in objects (a flutter point per branch) have no channel; every
  // number in them is compared all the same.
  EXPECT_GT(cmp.numbers_compared, 0u) << "no number was compared: the check would pass vacuously";
  EXPECT_TRUE(cmp.ok()) << "case " << GetParam() << " (" << cmp.numbers_compared << " numbers in "
                        << cmp.channels_compared << " channels compared)\n"
                        << cmp.report()
                        << "If the change is intended, run scripts/regen-golden and justify it in the commit message.";
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenFile, ::testing::ValuesIn(case_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

TEST(GoldenFileCases, TheListedCasesArePresentAndComplete) {
  const auto names = case_names();
  for (const char* required :
       {"growth_functions_step_70s", "growth_functions_impulse_70s", "growth_functions_step_30s_quadrature"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << "missing case " << required;
  }
  for (const auto& n : names) {
    for (const char* file : {"job.json", "expected.json", "tolerances.json"}) {
      EXPECT_TRUE(fs::exists(cases_dir() / n / file)) << n << "/" << file;
    }
  }
}

// --- the comparator itself: a differing channel is caught, a difference within tolerance is not

json sample_result() {
  return {{"kind", "growth_functions"},
          {"closed", true},
          {"time_s", {0.0, 0.1, 0.2, 0.3}},
          {"series",
           {{"PP", {{"N", {0.0, 10.0, 20.0, 1000.0}}, {"Q", {{1.0, 2.0, 3.0}, {-4.0, 5.0, -6.0}}}}},
            {"PWLG", {{"N", {0.0, 8.0, 19.0, 999.0}}}}}},
          {"steady", {{"N", 1000.0}}},
          {"fits", {{{"a", 1.5}, {"mode", 1}}, {{"a", -2.5}, {"mode", 2}}}}};
}

TEST(GoldenFileComparator, IdenticalTreesMatchAndEveryNumberIsCompared) {
  const auto cmp = compare_json(sample_result(), sample_result(), {});
  EXPECT_TRUE(cmp.ok()) << cmp.report();
  EXPECT_EQ(cmp.numbers_compared, 4u + 4u + 6u + 4u + 1u + 2u + 2u);
  EXPECT_EQ(cmp.channels_compared, 5u);
}

TEST(GoldenFileComparator, ADifferingChannelIsCaughtWithPointerAndIndex) {
  auto actual = sample_result();
  actual["series"]["PP"]["N"][2] = 20.01;  // 5e-4 relative
  const auto cmp = compare_json(sample_result(), actual, {});
  ASSERT_EQ(cmp.mismatches.size(), 1u) << cmp.report();
  EXPECT_EQ(cmp.mismatches[0].pointer, "/series/PP/N");
  ASSERT_TRUE(cmp.mismatches[0].index.has_value());
  EXPECT_EQ(*cmp.mismatches[0].index, 2u);
  EXPECT_EQ(cmp.mismatches[0].expected, "20");
  EXPECT_EQ(cmp.mismatches[0].actual, "20.01");
  EXPECT_NE(cmp.report().find("/series/PP/N"), std::string::npos);
  EXPECT_NE(cmp.report().find("[2] expected 20, actual 20.01"), std::string::npos) << cmp.report();
}

TEST(GoldenFileComparator, ADifferenceWithinToleranceIsNotCaught) {
  auto actual = sample_result();
  actual["series"]["PP"]["N"][3] = 1000.0 * (1.0 + 5e-8);  // rtol 1e-7
  actual["series"]["PP"]["N"][0] = 5e-7;                   // atol 1e-9 * max|e| = 1e-6
  actual["series"]["PP"]["Q"][1][2] = -6.0 * (1.0 + 9e-8);
  actual["steady"]["N"] = 1000.00005;
  const auto cmp = compare_json(sample_result(), actual, {});
  EXPECT_TRUE(cmp.ok()) << cmp.report();
}

TEST(GoldenFileComparator, TheChannelAbsoluteToleranceScalesWithTheChannelPeak) {
  auto actual = sample_result();
  actual["series"]["PP"]["N"][0] = 2e-6;  // > 1e-9 * 1000
  auto cmp = compare_json(sample_result(), actual, {});
  ASSERT_EQ(cmp.mismatches.size(), 1u);
  EXPECT_EQ(*cmp.mismatches[0].index, 0u);
  // A similar offset in a channel of peak 3 is far outside its atol of 3e-9.
  actual = sample_result();
  actual["series"]["PP"]["Q"][0][0] = 1.0 + 1e-6;
  cmp = compare_json(sample_result(), actual, {});
  ASSERT_EQ(cmp.mismatches.size(), 1u);
  EXPECT_EQ(cmp.mismatches[0].pointer, "/series/PP/Q/0");
}

TEST(GoldenFileComparator, MissingExtraAndChangedValuesAreCaught) {
  auto actual = sample_result();
  actual["series"].erase("PWLG");
  actual["extra"] = 1;
  actual["kind"] = "impulse_response";
  actual["closed"] = false;
  actual["time_s"].push_back(0.4);
  actual["fits"][1]["mode"] = 3;
  const auto cmp = compare_json(sample_result(), actual, {});
  std::vector<std::string> pointers;
  for (const auto& m : cmp.mismatches) pointers.push_back(m.pointer);
  std::sort(pointers.begin(), pointers.end());
  const std::vector<std::string> want = {"/closed", "/extra", "/fits/1/mode", "/kind", "/series/PWLG", "/time_s"};
  EXPECT_EQ(pointers, want) << cmp.report();
}

TEST(GoldenFileComparator, NullInExpectedAndNonFiniteInResultFail) {
  auto expected = sample_result();
  expected["steady"]["N"] = nullptr;
  EXPECT_FALSE(compare_json(expected, sample_result(), {}).ok());
  auto actual = sample_result();
  actual["series"]["PP"]["N"][1] = std::nan("");
  const auto cmp = compare_json(sample_result(), actual, {});
  ASSERT_EQ(cmp.mismatches.size(), 1u) << cmp.report();
  EXPECT_EQ(cmp.mismatches[0].pointer, "/series/PP/N");
  // A channel replaced by a non-numeric array is a mismatch, not a silent skip.
  actual = sample_result();
  actual["series"]["PP"]["N"] = json::array({nullptr, nullptr, nullptr, nullptr});
  EXPECT_FALSE(compare_json(sample_result(), actual, {}).ok());
}

TEST(GoldenFileComparator, ANullBesideAReasonMustStayNullAndOnlyThere) {
  const json expected =
      json::parse(R"({"ratio": null, "reason": "1 envelope extreme", "n": 1, "gumbel": {"a": null}})");
  EXPECT_TRUE(compare_json(expected, expected, {}).ok());
  json actual = expected;
  actual["ratio"] = 1.25;  // a value appearing where the result said there is none
  const auto cmp = compare_json(expected, actual, {});
  ASSERT_EQ(cmp.mismatches.size(), 1u) << cmp.report();
  EXPECT_EQ(cmp.mismatches[0].pointer, "/ratio");
  // Without the reason beside it, a null in expected is still refused.
  const json unexplained = json::parse(R"({"ratio": null, "n": 1})");
  EXPECT_FALSE(compare_json(unexplained, unexplained, {}).ok());
}

TEST(GoldenFileComparator, OverridesApplyByPointerPrefixAndIgnoreSkipsSubtrees) {
  const auto spec = ToleranceSpec::from_json(json::parse(R"({
    "rtol": 1e-7,
    "overrides": {"/series/PWLG": {"rtol": 1e-3}, "/series/PWLG/N": {"atol": 0.5}, "/series/PW": {"rtol": 0}},
    "ignore": ["/extra", "/series/PP/Q"]
  })"));
  EXPECT_DOUBLE_EQ(spec.at("/series/PWLG/N").rtol, 1e-3);
  EXPECT_DOUBLE_EQ(*spec.at("/series/PWLG/N").atol, 0.5);
  EXPECT_FALSE(spec.at("/series/PWLG/M").atol.has_value());
  EXPECT_DOUBLE_EQ(spec.at("/series/PP/N").rtol, 1e-7);  // "/series/PW" is not a prefix of ".../PP"
  EXPECT_DOUBLE_EQ(spec.at("/series/PW").rtol, 0.0);
  EXPECT_TRUE(spec.ignored("/series/PP/Q/1"));
  EXPECT_FALSE(spec.ignored("/series/PP/N"));

  auto actual = sample_result();
  actual["series"]["PWLG"]["N"][3] = 999.5;              // 5e-4 relative: within the override
  actual["series"]["PP"]["Q"] = json::array({1, 2});   // ignored subtree
  actual["extra"] = {{"anything", 1}};                  // ignored extra key
  EXPECT_TRUE(compare_json(sample_result(), actual, spec).ok()) << compare_json(sample_result(), actual, spec).report();
  actual["series"]["PP"]["N"][3] = 1000.5;              // the same change where no override applies
  const auto cmp = compare_json(sample_result(), actual, spec);
  ASSERT_EQ(cmp.mismatches.size(), 1u) << cmp.report();
  EXPECT_EQ(cmp.mismatches[0].pointer, "/series/PP/N");
}

TEST(GoldenFileComparator, ReportShowsTheFirstFiveMismatchesOfAChannel) {
  json expected = {{"c", json::array()}};
  json actual = {{"c", json::array()}};
  for (int i = 0; i < 8; ++i) {
    expected["c"].push_back(1.0 + i);
    actual["c"].push_back(2.0 + i);
  }
  const auto cmp = compare_json(expected, actual, {});
  EXPECT_EQ(cmp.mismatches.size(), 8u);
  const auto text = cmp.report();
  EXPECT_NE(text.find("[4] expected 5, actual 6"), std::string::npos) << text;
  EXPECT_EQ(text.find("[5] expected"), std::string::npos) << text;
  EXPECT_NE(text.find("and 3 more"), std::string::npos) << text;
}

TEST(GoldenFileComparator, UnknownToleranceKeysAreRejected) {
  EXPECT_THROW(ToleranceSpec::from_json(json::parse(R"({"rtoll": 1e-6})")), std::invalid_argument);
  EXPECT_THROW(ToleranceSpec::from_json(json::parse(R"({"overrides": {"/a": {"rtol": -1}}})")), std::invalid_argument);
  EXPECT_THROW(ToleranceSpec::from_json(json::parse(R"({"overrides": {"a": {"rtol": 1}}})")), std::invalid_argument);
  EXPECT_NO_THROW(ToleranceSpec::from_json(json::parse(R"({"comment": "defaults"})")));
}

}  // namespace
}  // namespace aeroresp::regression
