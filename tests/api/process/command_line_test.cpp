// The option table behind the programs' command lines (both forms, and the AERORESP_* environment).

#include "api/process/command_line.hpp"

#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

using aeroresp::api::CommandLineError;
using aeroresp::api::CommandLineOption;
using aeroresp::api::parse_command_line;

struct Settings {
  int port = 8080;
  double grace_s = 30.0;
  bool verbose = false;
};

std::vector<CommandLineOption> option_table(Settings& s) {
  return {
      {"port", "N", "TEST_PORT", "8080", "port",
       [&s](std::string_view v) { return aeroresp::api::parse_int_in(v, 0, 65535, s.port); }},
      {"grace-s", "SECONDS", "TEST_GRACE_S", "30", "grace",
       [&s](std::string_view v) { return aeroresp::api::parse_double_in(v, 0.0, 3600.0, s.grace_s); }},
      {"verbose", "", "TEST_VERBOSE", "false", "talk",
       [&s](std::string_view v) { return aeroresp::api::parse_flag(v, s.verbose); }},
  };
}

struct Environment {
  std::map<std::string, std::string> values;
  const char* operator()(const char* name) const {
    const auto it = values.find(name);
    return it == values.end() ? nullptr : it->second.c_str();
  }
};

Settings parse(const std::vector<std::string>& args, const Environment& env = {}) {
  Settings s;
  const std::vector<CommandLineOption> options = option_table(s);
  parse_command_line(options, args, env);
  return s;
}

std::string error_of(const std::vector<std::string>& args, const Environment& env = {}) {
  try {
    parse(args, env);
  } catch (const CommandLineError& e) {
    return e.what();
  }
  return "";
}

TEST(CommandLine, EqualsAndSeparateValueAreTheSame) {
  EXPECT_EQ(parse({"--port=9001"}).port, 9001);
  EXPECT_EQ(parse({"--port", "9001"}).port, 9001);
  EXPECT_DOUBLE_EQ(parse({"--grace-s=2.5"}).grace_s, 2.5);
  EXPECT_DOUBLE_EQ(parse({"--grace-s", "2.5"}).grace_s, 2.5);
  EXPECT_EQ(parse({}).port, 8080);  // the default stays when nothing is given
}

TEST(CommandLine, EnvironmentIsReadAndTheCommandLineWins) {
  const Environment env{{{"TEST_PORT", "7000"}, {"TEST_VERBOSE", "yes"}}};
  EXPECT_EQ(parse({}, env).port, 7000);
  EXPECT_TRUE(parse({}, env).verbose);
  EXPECT_EQ(parse({"--port=7001"}, env).port, 7001);
  EXPECT_FALSE(parse({"--verbose=false"}, env).verbose);
  // An empty variable counts as unset.
  EXPECT_EQ(parse({}, Environment{{{"TEST_PORT", ""}}}).port, 8080);
}

TEST(CommandLine, FlagsTakeNoSeparateValue) {
  Settings s;
  const std::vector<CommandLineOption> options = option_table(s);
  const auto parsed = parse_command_line(options, std::vector<std::string>{"--verbose", "job.json"}, Environment{});
  EXPECT_TRUE(s.verbose);
  ASSERT_EQ(parsed.positional.size(), 1u);
  EXPECT_EQ(parsed.positional[0], "job.json");
}

TEST(CommandLine, PositionalsHelpAndDoubleDash) {
  Settings s;
  const std::vector<CommandLineOption> options = option_table(s);
  const auto parsed =
      parse_command_line(options, std::vector<std::string>{"-", "--help", "--", "--port"}, Environment{});
  EXPECT_TRUE(parsed.help);
  EXPECT_EQ(parsed.positional, (std::vector<std::string>{"-", "--port"}));
  EXPECT_EQ(s.port, 8080);
}

TEST(CommandLine, ErrorsNameTheOptionAndTheVariable) {
  EXPECT_NE(error_of({"--port=70000"}).find("--port: must be an integer in 0..65535, not '70000'"), std::string::npos);
  EXPECT_NE(error_of({"--port"}).find("--port needs a value"), std::string::npos);
  EXPECT_NE(error_of({"--prot=1"}).find("unknown option --prot"), std::string::npos);
  EXPECT_NE(error_of({"-p"}).find("unknown option -p"), std::string::npos);
  EXPECT_NE(error_of({"--grace-s=nan"}).find("--grace-s"), std::string::npos);
  EXPECT_NE(error_of({"--grace-s=1e999"}).find("--grace-s"), std::string::npos);
  EXPECT_NE(error_of({"--port=12x"}).find("'12x'"), std::string::npos);
  const std::string from_env = error_of({}, Environment{{{"TEST_PORT", "eighty"}}});
  EXPECT_NE(from_env.find("--port (from TEST_PORT): must be an integer"), std::string::npos) << from_env;
  // A bad environment value is an error even when the command line sets the option again:
  // a typo in a unit file should not stay hidden.
  EXPECT_FALSE(error_of({"--port=1"}, Environment{{{"TEST_PORT", "eighty"}}}).empty());
}

TEST(CommandLine, HelpListsEveryOptionWithVariableAndDefault) {
  Settings s;
  const std::vector<CommandLineOption> options = option_table(s);
  const std::string help = aeroresp::api::command_line_help(
      {"prog", "does things", "prog [OPTION]...", "First paragraph.\n\nSecond paragraph.", "EXIT STATUS\n  0 fine\n"},
      options);
  for (const char* needle : {"NAME\n  prog - does things", "SYNOPSIS\n  prog [OPTION]...", "  --port=N\n",
                             "[TEST_PORT, default: 8080]", "  --grace-s=SECONDS\n", "  --verbose\n",
                             "TEST_VERBOSE", "--help", "First paragraph.\n\n  Second paragraph.",
                             "EXIT STATUS\n  0 fine"}) {
    EXPECT_NE(help.find(needle), std::string::npos) << needle << "\n" << help;
  }
  // Lines stay within 79 columns.
  std::size_t start = 0;
  while (start < help.size()) {
    const std::size_t end = help.find('\n', start);
    EXPECT_LE((end == std::string::npos ? help.size() : end) - start, 79u) << help.substr(start, end - start);
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

}  // namespace
