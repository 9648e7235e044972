// Lists as users type them: seeds ("7", "1-30", "1,2,5-8") and names ("qlearning,sarsa").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace skyroute {

// Throws UsageError on anything else (empty items, reversed ranges, non-digits,
// duplicates, more than kMaxSeeds seeds).
std::vector<std::uint64_t> parseSeedList(const std::string& text);

inline constexpr std::size_t kMaxSeeds = 100000;

// Comma-separated names ("qlearning,sarsa"); throws UsageError on an empty item.
std::vector<std::string> parseNameList(const std::string& text);

// The inverse for messages and arguments: the names joined by `separator`.
std::string joinNames(const std::vector<std::string>& names, const char* separator = ",");

}  // namespace skyroute
