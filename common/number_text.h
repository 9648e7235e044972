// Numbers as text that reads back as the same number: what every CSV and JSON writer of
// the project uses, so a value keeps its bits through a file.
#pragma once

#include <charconv>
#include <string>

namespace skyroute {

// Shortest decimal text that reads back as the same double.
inline std::string exactNumber(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

// The same, but a whole number below 1e15 as its digits (100000, not the shortest
// 1e+05): for values a person reads or a YAML integer key takes, such as swept values.
inline std::string plainNumber(double value) {
  if (value == static_cast<double>(static_cast<long long>(value)) && value > -1e15 &&
      value < 1e15) {
    return std::to_string(static_cast<long long>(value));
  }
  return exactNumber(value);
}

}  // namespace skyroute
