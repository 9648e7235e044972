// Seed lists as users type them: "7", "1-30", "1,2,5-8".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace skyroute {

// Throws UsageError on anything else (empty items, reversed ranges, non-digits,
// duplicates, more than kMaxSeeds seeds).
std::vector<std::uint64_t> parseSeedList(const std::string& text);

inline constexpr std::size_t kMaxSeeds = 100000;

}  // namespace skyroute
