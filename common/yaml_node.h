// A YAML node that knows where it came from: its file, line, column and key path.
// Every read either returns a checked value or throws a ConfigError that says exactly
// which key in which file is wrong, so bad input never gets past loading.
#pragma once

#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/error.h"
#include "common/named.h"

namespace skyroute {

class ConfigNode {
 public:
  ConfigNode(YAML::Node node, std::string key_path, std::shared_ptr<const std::string> file);

  // Parses YAML text; a syntax error becomes a ConfigError with its position.
  static ConfigNode parse(const std::string& text, const std::string& source_name);

  const std::string& keyPath() const { return key_path_; }
  const std::string& file() const { return *file_; }
  SourceLocation location() const;
  [[noreturn]] void fail(const std::string& message) const;

  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }

  // Map access. `child` requires the key; `optionalChild` returns nothing when absent,
  // and fails for a key given without a value (`key: ~`).
  bool has(const std::string& key) const;
  ConfigNode child(const std::string& key) const;
  std::optional<ConfigNode> optionalChild(const std::string& key) const;
  // Fails on the first key not in `allowed` or given twice, at that key's position.
  void allowOnlyKeys(std::initializer_list<const char*> allowed) const;
  void allowOnlyKeys(const std::vector<std::string>& allowed) const;
  void requireMap() const;

  // Sequence access.
  void requireSequence() const;
  std::size_t size() const { return node_.size(); }
  ConfigNode at(std::size_t i) const;

  // Scalars, with a clear message on a wrong type or a non-finite number.
  double asNumber() const;
  long long asInteger() const;
  bool asBool() const;
  std::string asString() const;

  // Convenience: an optional number in [min, max] (bounds inclusive unless *_open).
  double number(const std::string& key, double fallback, double min, double max,
                bool min_open = false, bool max_open = false) const;
  long long integer(const std::string& key, long long fallback, long long min, long long max) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  // An optional key naming one of `names`; an unknown name fails listing the allowed.
  template <class Enum, std::size_t N>
  Enum choice(const std::string& key, Enum fallback, const Named<Enum> (&names)[N]) const {
    const auto node = optionalChild(key);
    if (!node) return fallback;
    const std::string value = node->asString();
    std::string list;
    for (const Named<Enum>& n : names) {
      if (value == n.name) return n.value;
      list += (list.empty() ? "" : ", ") + std::string(n.name);
    }
    node->fail("unknown value '" + value + "' (expected one of: " + list + ")");
  }

  const YAML::Node& raw() const { return node_; }

 private:
  YAML::Node node_;
  std::string key_path_;
  std::shared_ptr<const std::string> file_;
  // Where to report a missing key: the nearest position known (the node itself or its
  // parent's, since yaml-cpp has no mark for absent nodes).
  YAML::Mark mark_;
};

// "must be in (0, 1], got 1.5"
std::string rangeMessage(double value, double min, double max, bool min_open, bool max_open);

}  // namespace skyroute
