// Names of enum values, as scenario files spell them: one table per enum serves both
// directions (reading a key with ConfigNode::choice, printing with nameOf).
#pragma once

#include <cstddef>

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

}  // namespace skyroute
