#pragma once
// A strict little XML reader for the tests of the SVG figures: it accepts only well-formed XML
// 1.0 of the kind the service writes (an optional declaration, comments, elements, quoted
// attributes, text, the five predefined entities and numeric character references) and gives
// back the element tree, so a test can count series and read their labels. Anything else
// throws std::runtime_error with the byte offset.

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace aeroresp::testing {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  // Child elements and, as elements named "#text", the character data between them, in
  // document order.
  std::vector<std::unique_ptr<XmlElement>> children;
  std::string text;  // all character data directly inside, entities decoded

  std::string attribute(const std::string& key) const {
    const auto it = attributes.find(key);
    return it == attributes.end() ? "" : it->second;
  }
  // Every descendant (and this element) for which `pick` is true, in document order.
  void collect(const std::function<bool(const XmlElement&)>& pick, std::vector<const XmlElement*>& out) const {
    if (pick(*this)) out.push_back(this);
    for (const auto& child : children) child->collect(pick, out);
  }
  std::vector<const XmlElement*> with_class(const std::string& cls) const {
    std::vector<const XmlElement*> out;
    collect([&](const XmlElement& e) { return e.attribute("class") == cls; }, out);
    return out;
  }
  std::vector<const XmlElement*> named(const std::string& element) const {
    std::vector<const XmlElement*> out;
    collect([&](const XmlElement& e) { return e.name == element; }, out);
    return out;
  }
  // The text of this element and its descendants in document order.
  std::string all_text() const {
    if (name == "#text") return text;
    std::string out;
    for (const auto& child : children) out += child->all_text();
    return out;
  }
};

class XmlReader {
 public:
  explicit XmlReader(std::string_view text) : s_(text) {}

  std::unique_ptr<XmlElement> document() {
    skip_space();
    if (starts("<?xml")) {
      const std::size_t end = s_.find("?>", pos_);
      if (end == std::string_view::npos) fail("unterminated XML declaration");
      pos_ = end + 2;
    }
    skip_misc();
    if (!starts("<")) fail("no root element");
    auto root = element();
    skip_misc();
    if (pos_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("XML not well formed at byte " + std::to_string(pos_) + ": " + what);
  }
  bool starts(std::string_view t) const { return s_.substr(pos_, t.size()) == t; }
  void skip_space() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\n' || s_[pos_] == '\r' || s_[pos_] == '\t')) ++pos_;
  }
  void skip_misc() {
    for (;;) {
      skip_space();
      if (!starts("<!--")) return;
      comment();
    }
  }
  void comment() {
    const std::size_t end = s_.find("-->", pos_ + 4);
    if (end == std::string_view::npos) fail("unterminated comment");
    pos_ = end + 3;
  }
  static bool name_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
           c == ':' || c == '.' || static_cast<unsigned char>(c) >= 0x80;
  }
  std::string name() {
    const std::size_t start = pos_;
    if (pos_ >= s_.size() || !name_char(s_[pos_]) || s_[pos_] == '-' || s_[pos_] == '.' ||
        (s_[pos_] >= '0' && s_[pos_] <= '9')) {
      fail("expected a name");
    }
    while (pos_ < s_.size() && name_char(s_[pos_])) ++pos_;
    return std::string(s_.substr(start, pos_ - start));
  }
  // Character data up to `stop`, entities decoded; '<' (and '&' not starting an entity) fail.
  std::string characters(char stop) {
    std::string out;
    while (pos_ < s_.size() && s_[pos_] != stop) {
      const char c = s_[pos_];
      if (c == '<') {
        if (stop == '<') break;
        fail("'<' inside an attribute value");
      }
      if (c == '&') {
        out += entity();
        continue;
      }
      out += c;
      ++pos_;
    }
    return out;
  }
  std::string entity() {
    const std::size_t end = s_.find(';', pos_);
    if (end == std::string_view::npos || end - pos_ > 12) fail("bad entity reference");
    const std::string_view ref = s_.substr(pos_ + 1, end - pos_ - 1);
    pos_ = end + 1;
    if (ref == "amp") return "&";
    if (ref == "lt") return "<";
    if (ref == "gt") return ">";
    if (ref == "quot") return "\"";
    if (ref == "apos") return "'";
    if (ref.size() > 1 && ref[0] == '#') {
      const bool hex = ref[1] == 'x';
      const std::string digits(ref.substr(hex ? 2 : 1));
      if (digits.empty() || digits.find_first_not_of(hex ? "0123456789abcdefABCDEF" : "0123456789") != std::string::npos) {
        fail("bad character reference");
      }
      return "?";  // the tests never read these back
    }
    fail("unknown entity '" + std::string(ref) + "'");
  }
  std::unique_ptr<XmlElement> element() {
    ++pos_;  // '<'
    auto e = std::make_unique<XmlElement>();
    e->name = name();
    for (;;) {
      const std::size_t before = pos_;
      skip_space();
      if (starts("/>")) {
        pos_ += 2;
        return e;
      }
      if (starts(">")) {
        ++pos_;
        break;
      }
      if (pos_ == before) fail("expected whitespace before an attribute");
      const std::string key = name();
      skip_space();
      if (!starts("=")) fail("attribute '" + key + "' without a value");
      ++pos_;
      skip_space();
      if (pos_ >= s_.size() || (s_[pos_] != '"' && s_[pos_] != '\'')) fail("attribute value not quoted");
      const char quote = s_[pos_++];
      std::string value = characters(quote);
      if (pos_ >= s_.size()) fail("unterminated attribute value");
      ++pos_;
      if (!e->attributes.emplace(key, std::move(value)).second) fail("attribute '" + key + "' repeated");
    }
    for (;;) {
      std::string chars = characters('<');
      if (!chars.empty()) {
        e->text += chars;
        auto node = std::make_unique<XmlElement>();
        node->name = "#text";
        node->text = std::move(chars);
        e->children.push_back(std::move(node));
      }
      if (pos_ >= s_.size()) fail("element '" + e->name + "' not closed");
      if (starts("<!--")) {
        comment();
      } else if (starts("</")) {
        pos_ += 2;
        const std::string closing = name();
        if (closing != e->name) fail("</" + closing + "> closes <" + e->name + ">");
        skip_space();
        if (!starts(">")) fail("bad end tag");
        ++pos_;
        return e;
      } else if (starts("<![CDATA[") || starts("<!") || starts("<?")) {
        fail("markup the service does not write");
      } else {
        e->children.push_back(element());
      }
    }
  }

  std::string_view s_;
  std::size_t pos_ = 0;
};

// The root element of well-formed XML; throws std::runtime_error otherwise.
inline std::unique_ptr<XmlElement> parse_xml(std::string_view text) { return XmlReader(text).document(); }

}  // namespace aeroresp::testing
