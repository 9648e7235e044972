// A block of a scenario (rewards:, vehicle:, channel.interference:, ...) whose keys are
// declared once: each row names a key and how it is read, and the keys the block
// allows are exactly the rows', so the allowed list and the reads cannot drift apart.
// readBlock refuses an unknown or duplicate key first (ConfigNode::allowOnlyKeys, whose
// error lists the rows in their order), then reads the rows in order; a key not given
// keeps the value `out` already holds (the default).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/named.h"
#include "common/yaml_node.h"

namespace skyroute {

template <class T>
struct ConfigKey {
  const char* key;
  std::function<void(const ConfigNode& block, const char* key, T& out)> read;
};

template <class T>
void readBlock(const ConfigNode& block, T& out, const std::vector<ConfigKey<T>>& keys) {
  std::vector<std::string> names;
  for (const ConfigKey<T>& k : keys) names.push_back(k.key);
  block.allowOnlyKeys(names);
  for (const ConfigKey<T>& k : keys) k.read(block, k.key, out);
}

// A number in [min, max] ((min, max] with min_open).
template <class T>
ConfigKey<T> numberKey(const char* key, double T::*member, double min, double max,
                       bool min_open = false) {
  return {key, [=](const ConfigNode& b, const char* k, T& o) {
            o.*member = b.number(k, o.*member, min, max, min_open);
          }};
}

// A number that is absent unless given.
template <class T>
ConfigKey<T> optionalNumberKey(const char* key, std::optional<double> T::*member, double min,
                               double max, bool min_open = false) {
  return {key, [=](const ConfigNode& b, const char* k, T& o) {
            if (b.has(k)) o.*member = b.number(k, 0.0, min, max, min_open);
          }};
}

// A whole number in [min, max].
template <class T>
ConfigKey<T> integerKey(const char* key, int T::*member, long long min, long long max) {
  return {key, [=](const ConfigNode& b, const char* k, T& o) {
            o.*member = static_cast<int>(b.integer(k, o.*member, min, max));
          }};
}

// One of a Named table's values.
template <class T, class Enum, std::size_t N>
ConfigKey<T> choiceKey(const char* key, Enum T::*member, const Named<Enum> (&names)[N]) {
  return {key, [member, &names](const ConfigNode& b, const char* k, T& o) {
            o.*member = b.choice(k, o.*member, names);
          }};
}

}  // namespace skyroute
