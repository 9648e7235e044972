// The fleet planners of a fleet scenario (`fleet:`, common/fleet_spec.h), over each
// UAV's single-UAV MDP (the cell world and its rewards, undiscounted; the mobility legs
// of rewards.handover are a single UAV's and are not used here):
//
//   fleet_independent   each UAV's own exact optimum (planner/exact_optimum.h) flown
//                       from its departure at cruise speed, the others ignored: the
//                       baseline, and every UAV's lower bound; its conflicts are reported
//   fleet_prioritised   the UAVs in mission order, each by the space-time A* of
//                       planner/space_time_search.h avoiding the motions of the UAVs
//                       planned before it (their take-off climbs and landings too);
//                       exact for a UAV's first 100,000 expansions, then weighted 1.5
//                       (TimedRoute::search_weight says which).
//
// A route's cost is minus its return in its own MDP, waits included.
#pragma once

#include <string>
#include <vector>

#include "common/radio_map.h"
#include "common/scenario.h"
#include "planner/fleet_separation.h"
#include "sim_world/grid_world.h"

namespace skyroute {

inline constexpr const char* kFleetIndependentName = "fleet_independent";
inline constexpr const char* kFleetPrioritisedName = "fleet_prioritised";
inline constexpr const char* kFleetCbsName = "fleet_cbs";

struct FleetPlan {
  std::string algorithm;
  std::vector<TimedRoute> routes;  // in mission order
  long long expansions = 0;        // low-level A* nodes expanded
  // Conflict-based search: whether the plan is proven the fleet's optimum, else the
  // lower bound it proved on the summed cost; its high-level nodes and how it stopped.
  bool proven_optimal = false;
  double lower_bound = 0.0;
  long long search_nodes = 0;
  std::string note;
  // Interference-aware planning: per best-response round, the routes that changed and the
  // fleet's summed price (MDP costs and network prices) after it.
  struct Round {
    int changed = 0;
    double summed_price = 0.0;
  };
  std::vector<Round> rounds;
};

FleetPlan planFleetIndependent(const Scenario& scenario, const RadioMap& radio);
// Throws InputError when a UAV finds no conflict-free route within its step limit or the
// planner's bound on expansions, naming it.
FleetPlan planFleetPrioritised(const Scenario& scenario, const RadioMap& radio);

// The scenario as mission `m`'s own: its take-off and destination.
Scenario missionScenario(const Scenario& scenario, const Mission& m);
// Mission `m`'s world, derived from `base` (any mission's world over the same map).
GridWorld missionWorld(const GridWorld& base, const Mission& m);
// `world` (any mission's over the map) turned to mission `m` in place: a planner going
// through the missions one by one holds one world, and so one transition table.
void aimWorld(GridWorld& world, const Mission& m);
// The exact optimum's return of each mission alone (planOptimal on its own world).
std::vector<double> missionOptima(const Scenario& scenario, const GridWorld& base,
                                  const std::vector<Mission>& missions);

}  // namespace skyroute
