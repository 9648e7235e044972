// Names of enum values, as scenario files spell them: one table per enum serves both
// directions (reading a key with ConfigNode::choice or an option with valueNamed,
// printing with nameOf).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace skyroute {

template <class Enum>
struct Named {
  const char* name;
  Enum value;
};

template <class Enum, std::size_t N>
const char* nameOf(const Named<Enum> (&names)[N], Enum value) {
  for (const Named<Enum>& n : names)
    if (n.value == value) return n.name;
  return "?";
}

// The value named `name`; `fallback` when no row has it (the caller checked the names).
template <class Enum, std::size_t N>
Enum valueNamed(const Named<Enum> (&names)[N], const std::string& name, Enum fallback) {
  for (const Named<Enum>& n : names)
    if (name == n.name) return n.value;
  return fallback;
}

// Every name of the table, in its order (for a command line's allowed values).
template <class Enum, std::size_t N>
std::vector<std::string> namesOf(const Named<Enum> (&names)[N]) {
  std::vector<std::string> all;
  for (const Named<Enum>& n : names) all.push_back(n.name);
  return all;
}

}  // namespace skyroute
