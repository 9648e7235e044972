// Splitting one line of a CSV file as the measurement files write it: plain commas, no
// quoting, a trailing '\r' dropped, a trailing comma giving an empty last field.
#pragma once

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

}  // namespace skyroute
