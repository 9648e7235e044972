#include "recorder/export/idl_types.h"

#include <cstring>
#include <map>
#include <sstream>
#include <stdexcept>

#include "common/error.h"
#include "common/number_text.h"
#include "idl/idl_text.h"

namespace skyroute {
namespace {

// The text without comments, each comment's newlines kept so lines still count.
std::string withoutComments(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "//") == 0) {
      while (i < text.size() && text[i] != '\n') ++i;
      if (i < text.size()) out += '\n';
    } else if (text.compare(i, 2, "/*") == 0) {
      const std::size_t end = text.find("*/", i + 2);
      for (std::size_t k = i; k < std::min(end, text.size()); ++k)
        if (text[k] == '\n') out += '\n';
      i = end == std::string::npos ? text.size() : end + 1;
    } else {
      out += text[i];
    }
  }
  return out;
}

// Tokens: words, and each of { } ; < > as its own; with the line each starts on.
std::vector<std::pair<std::string, int>> tokens(const std::string& text) {
  std::vector<std::pair<std::string, int>> out;
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (std::strchr("{};<>", c)) {
      out.push_back({std::string(1, c), line});
      ++i;
    } else {
      std::size_t j = i;
      while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) &&
             !std::strchr("{};<>", text[j]))
        ++j;
      out.push_back({text.substr(i, j - i), line});
      i = j;
    }
  }
  return out;
}

const std::map<std::string, IdlPrimitive>& primitiveNames() {
  static const std::map<std::string, IdlPrimitive> names = {
      {"boolean", IdlPrimitive::kBoolean},
      {"octet", IdlPrimitive::kOctet},
      {"char", IdlPrimitive::kChar},
      {"short", IdlPrimitive::kShort},
      {"unsigned short", IdlPrimitive::kUShort},
      {"long", IdlPrimitive::kLong},
      {"unsigned long", IdlPrimitive::kULong},
      {"long long", IdlPrimitive::kLongLong},
      {"unsigned long long", IdlPrimitive::kULongLong},
      {"float", IdlPrimitive::kFloat},
      {"double", IdlPrimitive::kDouble},
      {"string", IdlPrimitive::kString}};
  return names;
}

class Parser {
 public:
  explicit Parser(const std::string& text) : tokens_(tokens(withoutComments(text))) {}

  std::vector<IdlStruct> structs() {
    std::vector<IdlStruct> out;
    std::vector<std::string> modules;
    while (at_ < tokens_.size()) {
      const std::string word = next();
      if (word == "module") {
        modules.push_back(next());
        expect("{");
      } else if (word == "struct") {
        IdlStruct s;
        for (const std::string& m : modules) s.name += m + "::";
        s.name += next();
        expect("{");
        while (peek() != "}") s.fields.push_back(field());
        expect("}");
        expect(";");
        out.push_back(std::move(s));
      } else if (word == "}" && !modules.empty()) {
        modules.pop_back();
        expect(";");
      } else {
        fail("unexpected '" + word + "'");
      }
    }
    return out;
  }

 private:
  IdlField field() {
    IdlField f;
    std::string type = next();
    // Annotations (@key) do not change a field's layout in the CDR payload.
    while (type.size() > 1 && type[0] == '@') type = next();
    if (type == "sequence") {
      f.sequence = true;
      expect("<");
      type = typeName(next());
      expect(">");
    } else {
      type = typeName(type);
    }
    const auto known = primitiveNames().find(type);
    if (known == primitiveNames().end()) fail("type '" + type + "' is outside the subset");
    f.type = known->second;
    f.name = next();
    expect(";");
    return f;
  }
  // "unsigned long long" and "long long" span tokens.
  std::string typeName(std::string first) {
    while ((first == "unsigned" || first == "long" || first == "unsigned long") &&
           (peek() == "long" || peek() == "short"))
      first += " " + next();
    return first;
  }
  std::string peek() const { return at_ < tokens_.size() ? tokens_[at_].first : ""; }
  std::string next() {
    if (at_ >= tokens_.size()) fail("the text ends early");
    return tokens_[at_++].first;
  }
  void expect(const std::string& token) {
    if (next() != token) fail("expected '" + token + "'");
  }
  [[noreturn]] void fail(const std::string& why) const {
    const int line =
        tokens_.empty() ? 1 : tokens_[std::min(at_, tokens_.size()) - (at_ > 0)].second;
    throw std::invalid_argument("IDL line " + std::to_string(line) + ": " + why);
  }
  std::vector<std::pair<std::string, int>> tokens_;
  std::size_t at_ = 0;
};

}  // namespace

std::vector<IdlStruct> parseIdl(const std::string& text) {
  return Parser(text).structs();
}

const IdlStruct& idlStructOf(const std::string& type) {
  static const std::vector<IdlStruct> all = [] {
    std::vector<IdlStruct> structs;
    for (const IdlFile& file : idlFiles()) {
      for (IdlStruct& s : parseIdl(file.text)) {
        s.idl_text = &file.text;
        structs.push_back(std::move(s));
      }
    }
    return structs;
  }();
  for (const IdlStruct& s : all)
    if (s.name == type) return s;
  throw InputError("no IDL of this build defines the type " + type);
}

}  // namespace skyroute
