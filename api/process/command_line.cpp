#include "api/process/command_line.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace aeroresp::api {
namespace {

const CommandLineOption* find_option(std::span<const CommandLineOption> options, std::string_view name) {
  for (const CommandLineOption& o : options) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

void apply_value(const CommandLineOption& option, std::string_view value, const std::string& source) {
  if (const std::optional<std::string> error = option.apply(value)) {
    throw CommandLineError("--" + option.name + source + ": " + *error);
  }
}

// Wraps text to `width` columns, each line starting with `indent`.
std::string wrap(std::string_view text, std::size_t indent, std::size_t width) {
  std::ostringstream out;
  std::istringstream words{std::string(text)};
  std::string word;
  std::size_t column = 0;
  while (words >> word) {
    if (column == 0) {
      out << std::string(indent, ' ') << word;
      column = indent + word.size();
    } else if (column + 1 + word.size() > width) {
      out << '\n' << std::string(indent, ' ') << word;
      column = indent + word.size();
    } else {
      out << ' ' << word;
      column += 1 + word.size();
    }
  }
  if (column > 0) out << '\n';
  return out.str();
}

}  // namespace

const char* process_environment(const char* name) { return std::getenv(name); }

ParsedCommandLine parse_command_line(std::span<const CommandLineOption> options,
                                     std::span<const std::string> args,
                                     const EnvironmentLookup& environment) {
  for (const CommandLineOption& o : options) {
    if (o.env.empty()) continue;
    const char* value = environment(o.env.c_str());
    if (value == nullptr || *value == '\0') continue;
    apply_value(o, value, " (from " + o.env + ")");
  }
  ParsedCommandLine parsed;
  bool options_ended = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (options_ended || arg == "-" || arg.empty() || arg.front() != '-') {
      parsed.positional.push_back(arg);
      continue;
    }
    if (arg == "--") {
      options_ended = true;
      continue;
    }
    if (arg == "-h" || arg == "--help") {
      parsed.help = true;
      continue;
    }
    if (arg.rfind("--", 0) != 0) throw CommandLineError("unknown option " + arg + " (see --help)");
    const std::size_t equals = arg.find('=');
    const std::string name = arg.substr(2, equals == std::string::npos ? std::string::npos : equals - 2);
    const CommandLineOption* option = find_option(options, name);
    if (option == nullptr) throw CommandLineError("unknown option --" + name + " (see --help)");
    if (equals != std::string::npos) {
      apply_value(*option, std::string_view(arg).substr(equals + 1), "");
    } else if (option->value_name.empty()) {
      apply_value(*option, "true", "");
    } else if (i + 1 < args.size()) {
      apply_value(*option, args[++i], "");
    } else {
      throw CommandLineError("--" + name + " needs a value (--" + name + "=" + option->value_name +
                             " or --" + name + " " + option->value_name + ")");
    }
  }
  return parsed;
}

std::string command_line_help(const CommandLineHelp& help, std::span<const CommandLineOption> options) {
  constexpr std::size_t kWidth = 79;
  std::ostringstream out;
  out << "NAME\n  " << help.program << " - " << help.summary << "\n\n";
  out << "SYNOPSIS\n  " << help.synopsis << "\n\n";
  if (!help.description.empty()) {
    out << "DESCRIPTION\n";
    std::istringstream paragraphs(help.description);
    std::string paragraph;
    bool first = true;
    // Paragraphs are separated by blank lines in the source text.
    std::string line;
    auto flush = [&] {
      if (paragraph.empty()) return;
      if (!first) out << '\n';
      out << wrap(paragraph, 2, kWidth);
      paragraph.clear();
      first = false;
    };
    while (std::getline(paragraphs, line)) {
      if (line.empty()) {
        flush();
      } else {
        paragraph += (paragraph.empty() ? "" : " ") + line;
      }
    }
    flush();
    out << '\n';
  }
  out << "OPTIONS\n";
  out << wrap("Each option may also be set by its environment variable; the command line wins. "
              "A value may follow the option as --name=VALUE or as the next argument.",
              2, kWidth)
      << '\n';
  for (const CommandLineOption& o : options) {
    // The option, then its variable and default on the same line (each is one word or a short
    // phrase), then the help text indented below it.
    std::string head = "  --" + o.name + (o.value_name.empty() ? "" : "=" + o.value_name);
    std::string facts;
    if (!o.env.empty()) facts += o.env;
    if (!o.default_text.empty()) facts += (facts.empty() ? "" : ", ") + std::string("default: ") + o.default_text;
    out << head << '\n';
    if (!facts.empty()) out << wrap("[" + facts + "]", 6, kWidth);
    out << wrap(o.help, 6, kWidth);
  }
  out << "  -h, --help\n" << wrap("Print this help and exit.", 6, kWidth);
  if (!help.trailer.empty()) out << '\n' << help.trailer;
  return out.str();
}

std::optional<std::string> parse_int_in(std::string_view text, long long lo, long long hi, int& out) {
  long long value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty() || value < lo || value > hi) {
    return "must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ", not '" +
           std::string(text) + "'";
  }
  out = static_cast<int>(value);
  return std::nullopt;
}

std::optional<std::string> parse_double_in(std::string_view text, double lo, double hi, double& out) {
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty() || !std::isfinite(value) ||
      value < lo || value > hi) {
    std::ostringstream message;
    message << "must be a number in " << lo << ".." << hi << ", not '" << text << "'";
    return message.str();
  }
  out = value;
  return std::nullopt;
}

std::optional<std::string> parse_flag(std::string_view text, bool& out) {
  if (text == "1" || text == "true" || text == "yes" || text == "on") {
    out = true;
  } else if (text == "0" || text == "false" || text == "no" || text == "off") {
    out = false;
  } else {
    return "must be true or false (1/0, yes/no, on/off), not '" + std::string(text) + "'";
  }
  return std::nullopt;
}

}  // namespace aeroresp::api
