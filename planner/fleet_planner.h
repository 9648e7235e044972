// The fleet planners of a fleet scenario (`fleet:`, common/fleet_spec.h), over each
// UAV's single-UAV MDP (the cell world and its rewards, undiscounted; the mobility legs
// of rewards.handover are a single UAV's and are not used here):
//
//   fleet_independent   each UAV's own exact optimum (planner/exact_optimum.h) flown
//                       from its departure at cruise speed, the others ignored: the
//                       baseline, and every UAV's lower bound; its conflicts are reported
//   fleet_prioritised   the UAVs in mission order, each by A* over (state, time) with the
//                       exact single-UAV cost-to-go as its heuristic (consistent, so the
//                       first arrival popped is the cheapest), avoiding the motions of
//                       the UAVs planned before it (planner/fleet_separation.h). A UAV
//                       may wait (hover) in its cell for one straight move's time,
//                       paid as a move into that cell plus its hover energy and outage
//                       time; before its take-off it may hold on the ground, at
//                       fleet.ground_hold_cost a move's time; it hovers over its
//                       destination while its landing is not clear.
//
// A route's cost is minus its return in its own MDP, waits included.
#pragma once

#include <string>
#include <vector>

#include "common/radio_map.h"
#include "common/scenario.h"
#include "planner/fleet_separation.h"

namespace skyroute {

inline constexpr const char* kFleetIndependentName = "fleet_independent";
inline constexpr const char* kFleetPrioritisedName = "fleet_prioritised";

struct FleetPlan {
  std::string algorithm;
  std::vector<TimedRoute> routes;  // in mission order
  long long expansions = 0;        // A* nodes expanded (prioritised)
};

FleetPlan planFleetIndependent(const Scenario& scenario, const RadioMap& radio);
// Throws InputError when a UAV finds no conflict-free route within its step limit or the
// planner's bound on expansions, naming it.
FleetPlan planFleetPrioritised(const Scenario& scenario, const RadioMap& radio);

// The scenario as mission `m`'s own: its take-off and destination.
Scenario missionScenario(const Scenario& scenario, const Mission& m);

}  // namespace skyroute
