#include "server/http/openapi_document.hpp"

#include <charconv>
#include <regex>
#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

#include "api/resources.hpp"

namespace aeroresp::server {
namespace {

nlohmann::json plain_scalar(const std::string& text) {
  // YAML 1.2 core schema (tag resolution of untagged plain scalars).
  static const std::regex null_re("~|null|Null|NULL|");
  static const std::regex true_re("true|True|TRUE");
  static const std::regex false_re("false|False|FALSE");
  static const std::regex int_re("[-+]?[0-9]+");
  static const std::regex float_re(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
  if (std::regex_match(text, null_re)) return nullptr;
  if (std::regex_match(text, true_re)) return true;
  if (std::regex_match(text, false_re)) return false;
  if (std::regex_match(text, int_re)) {
    long long value = 0;
    const auto [ptr, ec] = std::from_chars(text.data() + (text[0] == '+' ? 1 : 0), text.data() + text.size(), value);
    if (ec == std::errc() && ptr == text.data() + text.size()) return value;
  }
  if (std::regex_match(text, float_re)) return std::stod(text);
  return text;
}

nlohmann::json convert(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return nullptr;
    case YAML::NodeType::Scalar:
      // yaml-cpp tags untagged plain scalars "?" and quoted ones "!".
      return node.Tag() == "?" ? plain_scalar(node.Scalar()) : nlohmann::json(node.Scalar());
    case YAML::NodeType::Sequence: {
      nlohmann::json out = nlohmann::json::array();
      for (const auto& item : node) out.push_back(convert(item));
      return out;
    }
    case YAML::NodeType::Map: {
      nlohmann::json out = nlohmann::json::object();
      for (const auto& item : node) out[item.first.as<std::string>()] = convert(item.second);
      return out;
    }
  }
  return nullptr;
}

}  // namespace

nlohmann::json yaml_to_json(const std::string& yaml_text) {
  try {
    return convert(YAML::Load(yaml_text));
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string("not YAML: ") + e.what());
  }
}

const nlohmann::json& openapi_document() {
  static const nlohmann::json document = [] {
    const auto text = api::resource("api/openapi.yaml");
    if (!text) throw std::runtime_error("the OpenAPI document is not embedded in this build");
    return yaml_to_json(std::string(*text));
  }();
  return document;
}

}  // namespace aeroresp::server
