// Reading the measurement CSV files: lines split at plain commas (no quoting, a trailing
// '\r' dropped, a trailing comma giving an empty last field), fields read as numbers.
#pragma once

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace skyroute {

inline std::vector<std::string> splitCsvLine(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> fields(1);
  for (const char c : line) {
    if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

// Field `column` of `fields` as a finite number; false when absent, empty or not one.
inline bool csvNumber(const std::vector<std::string>& fields, int column, double& value) {
  if (column < 0 || static_cast<std::size_t>(column) >= fields.size()) return false;
  const std::string& text = fields[static_cast<std::size_t>(column)];
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return *end == '\0' && std::isfinite(value);
}

}  // namespace skyroute
