// Flying a fixed policy once through the world: the greedy path of a learner or of the
// exact planner, with the path metrics of the episode.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "sim_world/grid_world.h"

namespace skyroute {

using Policy = std::function<int(const Observation&)>;

// Runs until the destination or the step limit.
Rollout rollout(GridWorld& world, const Policy& policy, std::uint64_t seed);

}  // namespace skyroute
