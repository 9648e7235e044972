// Which route of a run to export: the exact optimum, a learner's greedy path for one
// seed, the path most of its seeds share, or ("best") the learner whose shared path
// has the highest return.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mission/mission_document.h"
#include "results/run_contents.h"

namespace skyroute {

inline constexpr const char* kBestLearnedName = "best";

struct ChosenRoute {
  std::vector<Cell> path;
  MissionLabels labels;
};

// Throws UsageError for an algorithm or seed the run lacks.
ChosenRoute chooseRoute(const RunContents& run, const std::string& algorithm,
                        std::optional<std::uint64_t> seed);

}  // namespace skyroute
