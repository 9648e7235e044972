// The checks every message decoder applies before anything reaches the logic: sizes and
// finite numbers, each throwing BadMessage with the field's name.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "transport/messages.h"

namespace skyroute {

inline void requireSize(std::size_t actual, std::size_t expected, const char* field) {
  if (actual != expected) {
    throw BadMessage(std::string(field) + " has " + std::to_string(actual) + " entries, expected " +
                     std::to_string(expected));
  }
}

inline void requireFinite(const std::vector<double>& values, const char* field) {
  for (double v : values) {
    if (!std::isfinite(v)) throw BadMessage(std::string(field) + " holds a non-finite number");
  }
}

}  // namespace skyroute
