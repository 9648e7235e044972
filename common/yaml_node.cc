#include "common/yaml_node.h"

#include <cmath>
#include <optional>
#include <set>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

namespace skyroute {
namespace {

std::string describe(const YAML::Node& node) {
  if (node.IsScalar()) return quotedExcerpt(node.Scalar());
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list";
  return "nothing";
}

std::string formatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// The first line (1-based) with something other than blanks, comments and document
// markers; 0 when there is none.
int firstContentLine(const std::string& text) {
  std::istringstream lines(text);
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::string rest = line.substr(first, 3);
    if (rest == "---" || rest == "...") continue;
    return number;
  }
  return 0;
}

// Where the second YAML document of a stream starts, if it holds anything. yaml-cpp 0.7's
// LoadAll loops for ever on some malformed input (a document that yields a lone null
// without consuming a token is handled again and again: jbeder/yaml-cpp#1319, fixed in
// 0.8, found here by fuzz/fuzz_scenario.cc), so the documents are walked here with
// events only, at most two, and an empty one ends the stream as in that fix.
class DocumentWalker : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark&) override { content_ = false; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { saw(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    saw(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    saw(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    saw(mark);
  }
  void OnMapEnd() override {}

  std::optional<YAML::Mark> secondDocument(const std::string& text) {
    std::istringstream in(text);
    YAML::Parser parser(in);
    if (!parser.HandleNextDocument(*this)) return std::nullopt;
    if (!parser.HandleNextDocument(*this) || !content_) return std::nullopt;
    return first_;
  }

 private:
  // Where the document's first node starts.
  void saw(const YAML::Mark& mark) {
    if (!content_) first_ = mark;
    content_ = true;
  }
  YAML::Mark first_;
  bool content_ = false;
};

}  // namespace

ConfigNode::ConfigNode(YAML::Node node, std::string key_path,
                       std::shared_ptr<const std::string> file)
    : node_(std::move(node)), key_path_(std::move(key_path)), file_(std::move(file)) {
  if (node_.IsDefined()) mark_ = node_.Mark();
}

ConfigNode ConfigNode::parse(const std::string& text, const std::string& source_name) {
  auto file = std::make_shared<const std::string>(source_name);
  try {
    const YAML::Node root = YAML::Load(text);
    if (!root.IsDefined() || root.IsNull()) {
      // yaml-cpp 0.7 reads some malformed text (a leading ',') as an empty document.
      if (const int line = firstContentLine(text)) {
        throw ConfigError({source_name, line, 1}, "",
                          "YAML syntax error: no YAML map of keys could be read here");
      }
      throw ConfigError({source_name, 1, 1}, "", "the file is empty: expected a YAML map of keys");
    }
    if (const auto second = DocumentWalker().secondDocument(text)) {
      throw ConfigError({source_name, second->line + 1, second->column + 1}, "",
                        "a second YAML document: a file holds one (remove the '---')");
    }
    ConfigNode node(root, "", file);
    if (!root.IsMap()) {
      throw ConfigError({source_name, node.mark_.line + 1, node.mark_.column + 1}, "",
                        "the scenario must be a YAML map of keys, got " + describe(root));
    }
    return node;
  } catch (const YAML::Exception& e) {
    throw ConfigError({source_name, e.mark.line + 1, e.mark.column + 1}, "",
                      "YAML syntax error: " + e.msg);
  }
}

SourceLocation ConfigNode::location() const {
  if (mark_.line < 0) return {*file_, 0, 0};
  return {*file_, mark_.line + 1, mark_.column + 1};
}

void ConfigNode::fail(const std::string& message) const {
  throw ConfigError(location(), key_path_, message);
}

bool ConfigNode::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

ConfigNode ConfigNode::child(const std::string& key) const {
  requireMap();
  const std::string path = key_path_.empty() ? key : key_path_ + "." + key;
  if (!has(key)) {
    ConfigNode missing(YAML::Node(), path, file_);
    missing.mark_ = mark_;
    missing.fail("missing required key");
  }
  return ConfigNode(node_[key], path, file_);
}

std::optional<ConfigNode> ConfigNode::optionalChild(const std::string& key) const {
  requireMap();
  if (node_[key].IsDefined() && node_[key].IsNull()) {
    // `episodes: ~` is not the default: it is a value someone forgot.
    ConfigNode(node_[key], key_path_.empty() ? key : key_path_ + "." + key, file_)
        .fail("has no value (leave the key out for its default)");
  }
  if (!has(key)) return std::nullopt;
  return child(key);
}

void ConfigNode::allowOnlyKeys(std::initializer_list<const char*> allowed) const {
  allowOnlyKeys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void ConfigNode::allowOnlyKeys(const std::vector<std::string>& allowed) const {
  requireMap();
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (!seen.insert(key).second) {
      // yaml-cpp keeps the first of duplicate keys silently; a user meant one of them.
      ConfigNode(it->first, key_path_.empty() ? key : key_path_ + "." + key, file_)
          .fail("duplicate key");
    }
    bool known = false;
    for (const std::string& name : allowed) known = known || key == name;
    if (known) continue;
    std::string list;
    for (const std::string& name : allowed) list += (list.empty() ? "" : ", ") + name;
    ConfigNode at_key(it->first, key_path_.empty() ? key : key_path_ + "." + key, file_);
    at_key.fail("unknown key (expected one of: " + list + ")");
  }
}

void ConfigNode::requireMap() const {
  if (!node_.IsMap()) fail("expected a map of keys, got " + describe(node_));
}

void ConfigNode::requireSequence() const {
  if (!node_.IsSequence()) fail("expected a list, got " + describe(node_));
}

ConfigNode ConfigNode::at(std::size_t i) const {
  requireSequence();
  return ConfigNode(node_[i], key_path_ + "[" + std::to_string(i) + "]", file_);
}

double ConfigNode::asNumber() const {
  if (!node_.IsScalar()) fail("expected a number, got " + describe(node_));
  double value = 0.0;
  if (!YAML::convert<double>::decode(node_, value)) {
    fail("expected a number, got " + describe(node_));
  }
  if (!std::isfinite(value)) fail("expected a finite number, got " + describe(node_));
  return value;
}

long long ConfigNode::asInteger() const {
  if (!node_.IsScalar()) fail("expected an integer, got " + describe(node_));
  long long value = 0;
  if (!YAML::convert<long long>::decode(node_, value)) {
    fail("expected an integer, got " + describe(node_));
  }
  return value;
}

bool ConfigNode::asBool() const {
  bool value = false;
  if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, value)) {
    fail("expected true or false, got " + describe(node_));
  }
  return value;
}

std::string ConfigNode::asString() const {
  if (!node_.IsScalar()) fail("expected a string, got " + describe(node_));
  return node_.Scalar();
}

double ConfigNode::number(const std::string& key, double fallback, double min, double max,
                          bool min_open, bool max_open) const {
  const auto node = optionalChild(key);
  if (!node) return fallback;
  const double value = node->asNumber();
  const bool below = min_open ? value <= min : value < min;
  const bool above = max_open ? value >= max : value > max;
  if (below || above) node->fail(rangeMessage(value, min, max, min_open, max_open));
  return value;
}

long long ConfigNode::integer(const std::string& key, long long fallback, long long min,
                              long long max) const {
  const auto node = optionalChild(key);
  if (!node) return fallback;
  const long long value = node->asInteger();
  if (value < min || value > max) {
    node->fail("must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
               std::to_string(value));
  }
  return value;
}

std::string ConfigNode::string(const std::string& key, const std::string& fallback) const {
  const auto node = optionalChild(key);
  return node ? node->asString() : fallback;
}

std::string rangeMessage(double value, double min, double max, bool min_open, bool max_open) {
  return std::string("must be in ") + (min_open ? "(" : "[") + formatNumber(min) + ", " +
         formatNumber(max) + (max_open ? ")" : "]") + ", got " + formatNumber(value);
}

}  // namespace skyroute
