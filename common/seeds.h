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

// The seed of learner k of a federation seeded `seed` (learning.federation): `seed`
// itself for learner 0, so a federation of one is the learner alone; the stream
// "federation.learner.k" of it beyond.
std::uint64_t federatedLearnerSeed(std::uint64_t seed, int learner);
// The seed of UAV `uav`'s learner in a fleet learned by best responses seeded `seed`
// (fleet_learning/): the stream "fleet.learner.uav" of it.
std::uint64_t fleetLearnerSeed(std::uint64_t seed, int uav);
// Every learner's seed of federations of `learners` seeded `seeds`, each seed's K in a
// row: what a federated run's results list.
std::vector<std::uint64_t> federationSeeds(const std::vector<std::uint64_t>& seeds, int learners);

// Comma-separated names ("qlearning,sarsa"); throws UsageError on an empty item.
std::vector<std::string> parseNameList(const std::string& text);

// The inverse for messages and arguments: the names joined by `separator`.
std::string joinNames(const std::vector<std::string>& names, const char* separator = ",");

}  // namespace skyroute
