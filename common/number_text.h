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

}  // namespace skyroute
