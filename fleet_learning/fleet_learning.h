// A fleet learned (issue 34, "Learning in the fleet"), two ways. Every UAV of a fleet scenario a
// learner of its own (any tabular `--learner` of the registry), trained on its mission in
// the sky the others fly (fleet_learning/shared_sky.h: their current routes refuse its
// conflicting moves, as a no-fly move is refused, and their load on the shared network
// prices its steps). By best responses: in round 0 the UAVs in mission order each learn
// against the routes learned before theirs; in every later round each learns on against
// all the others' current routes. After its turn's episodes a UAV flies its greedy
// policy there; the route replaces its current one when it lands, met no hover the
// others flew into, and its price (MDP cost and network price in time, as
// planner/fleet_interference.h counts them) is strictly below the current route's (or
// it had none). The rounds stop when every UAV has a route and none changes, or after
// fleet.interference.max_rounds. The fleet is conflict-free by construction (and
// checked: planner/fleet_separation.h).
#pragma once

#include <cstdint>
#include <string>

#include "cellular_channel/shared_network.h"
#include "planner/fleet_planner.h"

namespace skyroute {

inline constexpr const char* kFleetLearnedName = "fleet_learned";
inline constexpr const char* kFleetLearnedTogetherName = "fleet_learned_together";
// How many times learning at once flies the greedy fleet (every episodes / this).
inline constexpr int kTogetherEvaluations = 20;

struct FleetLearningSpec {
  std::string algorithm = "qlearning";  // every UAV's learner
  std::uint64_t seed = 1;               // UAV u's learner: fleetLearnerSeed(seed, u)
  // Best responses: each UAV's episodes in each turn; at once: every UAV's episodes.
  // 0: the scenario's learning.episodes.
  int episodes_per_turn = 0;
};

// Throws UsageError for a learner that is not tabular (none but the tabular learners
// have been tried on the fleet), InputError naming a UAV that never found a route.
FleetPlan learnFleet(const Scenario& scenario, const RadioMap& radio, const NetworkMap& network,
                     const FleetLearningSpec& spec);

// The fleet learned at once (`fleet_learned_together`): every episode all the UAVs fly
// together, each in the sky of the others' motions flown so far (the earliest UAV steps
// first, each motion reserved for the others as it is flown: first come, first served,
// so a move into another's airspace is refused as in the best responses), every learner
// learning from its own flight. Every episodes / kTogetherEvaluations episodes the greedy
// fleet flies the same way; its network prices are what the steps pay next, and whether
// it landed conflict-free is counted (the note: how often). The plan is the cheapest of
// those that did (InputError when none did); its rounds are the evaluations (routes
// changed since the last, summed price).
FleetPlan learnFleetTogether(const Scenario& scenario, const RadioMap& radio,
                             const NetworkMap& network, const FleetLearningSpec& spec);

}  // namespace skyroute
