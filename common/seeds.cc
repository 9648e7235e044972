#include "common/seeds.h"

#include <algorithm>
#include <set>

#include "common/error.h"
#include "common/rng.h"

namespace skyroute {
namespace {

std::uint64_t parseSeed(const std::string& item, const std::string& whole) {
  if (item.empty() || item.size() > 19 ||
      !std::all_of(item.begin(), item.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    throw UsageError("bad seed list '" + whole + "': '" + item +
                     "' is not a non-negative integer (use e.g. 1-30 or 1,2,5)");
  }
  return std::stoull(item);
}

}  // namespace

std::vector<std::uint64_t> parseSeedList(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::set<std::uint64_t> seen;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, comma - begin);
    const std::size_t dash = item.find('-');
    std::uint64_t first = 0;
    std::uint64_t last = 0;
    if (dash == std::string::npos) {
      first = last = parseSeed(item, text);
    } else {
      first = parseSeed(item.substr(0, dash), text);
      last = parseSeed(item.substr(dash + 1), text);
      if (last < first)
        throw UsageError("bad seed list '" + text + "': range '" + item + "' is reversed");
    }
    if (last - first >= kMaxSeeds || seeds.size() + (last - first) >= kMaxSeeds) {
      throw UsageError("bad seed list '" + text + "': more than " + std::to_string(kMaxSeeds) +
                       " seeds");
    }
    for (std::uint64_t s = first;; ++s) {
      if (!seen.insert(s).second) {
        throw UsageError("bad seed list '" + text + "': seed " + std::to_string(s) +
                         " appears twice");
      }
      seeds.push_back(s);
      if (s == last) break;
    }
    begin = comma + 1;
  }
  return seeds;
}

std::vector<std::string> parseNameList(const std::string& text) {
  std::vector<std::string> names;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, comma - begin);
    if (item.empty()) throw UsageError("empty name in list '" + text + "'");
    names.push_back(item);
    begin = comma + 1;
  }
  return names;
}

std::string joinNames(const std::vector<std::string>& names, const char* separator) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : separator) + name;
  return text;
}

std::uint64_t federatedLearnerSeed(std::uint64_t seed, int learner) {
  if (learner == 0) return seed;
  return Rng(seed, "federation.learner." + std::to_string(learner)).next();
}

std::uint64_t fleetLearnerSeed(std::uint64_t seed, int uav) {
  return Rng(seed, "fleet.learner." + std::to_string(uav)).next();
}

std::vector<std::uint64_t> federationSeeds(const std::vector<std::uint64_t>& seeds, int learners) {
  std::vector<std::uint64_t> all;
  for (std::uint64_t seed : seeds)
    for (int k = 0; k < learners; ++k) all.push_back(federatedLearnerSeed(seed, k));
  return all;
}

}  // namespace skyroute
