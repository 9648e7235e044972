// A fleet learned (issue 34, "Learning in the fleet"): every UAV of a fleet scenario a
// learner of its own (any tabular `--learner` of the registry), trained on its mission in
// the sky the others fly (fleet_learning/shared_sky.h: their current routes refuse its
// conflicting moves, as a no-fly move is refused, and their load on the shared network
// prices its steps). By best responses: in round 0 the UAVs in mission order each learn
// against the routes learned before theirs; in every later round each learns on against
// all the others' current routes. After its turn's episodes a UAV flies its greedy
// policy there; the route replaces its current one when it lands, met no hover the
// others flew into, and its price (MDP cost and network price in time, as
// planner/fleet_interference.h counts them) is strictly below the current route's (or
// it had none). The rounds stop when no route changes, or after
// fleet.interference.max_rounds. A fleet whose every UAV has a route is conflict-free by
// construction (and checked: planner/fleet_separation.h); a UAV that never landed keeps
// an empty route that has not arrived.
#pragma once

#include <cstdint>
#include <string>

#include "cellular_channel/shared_network.h"
#include "planner/fleet_planner.h"

namespace skyroute {

inline constexpr const char* kFleetLearnedName = "fleet_learned";

struct FleetLearningSpec {
  std::string algorithm = "qlearning";  // every UAV's learner
  std::uint64_t seed = 1;               // UAV u's learner: fleetLearnerSeed(seed, u)
  int episodes_per_turn = 0;            // 0: the scenario's learning.episodes
};

// Throws UsageError for a learner that is not tabular (none but the tabular learners
// have been tried on the fleet).
FleetPlan learnFleet(const Scenario& scenario, const RadioMap& radio, const NetworkMap& network,
                     const FleetLearningSpec& spec);

}  // namespace skyroute
