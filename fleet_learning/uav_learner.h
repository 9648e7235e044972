// What both ways of learning a fleet hold per UAV (fleet_learning/fleet_learning.h): its
// mission's scenario and world, and its learner, kept for the whole learning.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "common/radio_map.h"
#include "common/scenario.h"
#include "learner/learner.h"
#include "sim_world/grid_world.h"

namespace skyroute {

struct FleetLearningSpec;

struct UavLearner {
  Scenario scenario;  // missionScenario of its mission
  GridWorld world;    // missionWorld of its mission
  std::uint64_t seed;
  std::unique_ptr<Learner> learner;
  int episodes = 0;  // flown so far
};

// One per mission, in mission order, seeded fleetLearnerSeed(spec.seed, u). Throws
// UsageError for a learner that is not tabular. The vector is not to grow: each learner
// holds its UAV's scenario and world.
std::vector<UavLearner> makeUavLearners(const Scenario& scenario, const RadioMap& radio,
                                        const FleetLearningSpec& spec);

}  // namespace skyroute
