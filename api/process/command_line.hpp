// Conventional command lines for the programs: one table of options, each with
// its AERORESP_* environment variable, default and help text; `--name=value` and `--name value`
// both work; the environment is read first, so the command line wins; --help is generated from
// the same table, so it cannot drift from what is parsed.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace aeroresp::api {

// A bad command line or environment value: the message names the option (and the variable when
// the value came from the environment). Programs print it and exit with status 2.
class CommandLineError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CommandLineOption {
  std::string name;          // "port" is given as --port
  std::string value_name;    // "N", "PATH", ...; empty for a flag (given without a value)
  std::string env;           // "AERORESP_PORT"; empty when the option has no variable
  std::string default_text;  // what --help shows as the default; empty: none
  std::string help;          // one sentence
  // Takes the value (for a flag "true" or "false") and stores it; returns an error message
  // (without the option's name) when the value is not acceptable.
  std::function<std::optional<std::string>(std::string_view value)> apply;
};

// How the environment is read (std::getenv by default; tests pass their own).
using EnvironmentLookup = std::function<const char*(const char* name)>;
const char* process_environment(const char* name);

struct ParsedCommandLine {
  bool help = false;                    // --help or -h was given
  std::vector<std::string> positional;  // the arguments that are not options, in order
};

// Applies every option's environment variable (when set and not empty), then the arguments in
// order. "--" ends the options. Throws CommandLineError for an unknown option, a missing value or
// a value the option's apply() refuses.
ParsedCommandLine parse_command_line(std::span<const CommandLineOption> options,
                                     std::span<const std::string> args,
                                     const EnvironmentLookup& environment = process_environment);

// Man-page style help: NAME, SYNOPSIS, DESCRIPTION, then OPTIONS with each option's value,
// variable and default, then any trailing text (exit status, files).
struct CommandLineHelp {
  std::string program;      // "aeroresp-server"
  std::string summary;      // "the aeroresp HTTP/JSON analysis service"
  std::string synopsis;     // "aeroresp-server [OPTION]..."
  std::string description;  // paragraphs
  std::string trailer;      // extra sections, already formatted ("EXIT STATUS\n  0 ...\n")
};
std::string command_line_help(const CommandLineHelp& help, std::span<const CommandLineOption> options);

// Value parsers for apply(): each returns an error message or stores the value.
std::optional<std::string> parse_int_in(std::string_view text, long long lo, long long hi, int& out);
std::optional<std::string> parse_double_in(std::string_view text, double lo, double hi, double& out);
std::optional<std::string> parse_flag(std::string_view text, bool& out);

}  // namespace aeroresp::api
