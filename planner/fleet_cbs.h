// fleet_cbs: conflict-based search (Sharon, Stern, Felner and Sturtevant, "Conflict-based
// search for optimal multi-agent pathfinding", Artificial Intelligence 219, 2015) over
// the fleet's motions in continuous time, as CCBS does for continuous time (Andreychuk et
// al., IJCAI 2019): the minimum of the summed route costs under the separation rule.
//
//   high level   a best-first search over constraint trees, cheapest summed cost first
//                (ties: fewer conflicting pairs, then the order made); a node's routes
//                are each UAV's cheapest under its constraints. Its earliest conflict
//                (two motions closer than the separation, planner/fleet_separation.h)
//                splits it in two: one child forbids the first UAV its motion (that
//                move, hover, take-off or landing starting at that instant), the other
//                forbids the second UAV its. Every conflict-free plan keeps one of the
//                two, so the first conflict-free node taken is the optimum.
//   low level    planner/space_time_search.h under the UAV's forbidden motions.
//   anytime      the prioritised plan, when it exists, is the first incumbent, and any
//                cheaper conflict-free node replaces it; a node no cheaper than the
//                incumbent ends the search with the incumbent proven optimal.
//   limits       at `max_nodes` high-level nodes or `time_limit_s` of wall time, the
//                incumbent is returned with the cheapest open node's cost as the proven
//                lower bound (the wall-time limit makes a stopped result depend on the
//                machine; the node limit does not). No incumbent then is an InputError.
//
// Optimal over the routes the low level can find: within each UAV's step limit in time.
#pragma once

#include "planner/fleet_planner.h"

namespace skyroute {

struct CbsLimits {
  long long max_nodes = 100'000;
  double time_limit_s = 60.0;
};

FleetPlan planFleetCbs(const Scenario& scenario, const RadioMap& radio,
                       const CbsLimits& limits = {});

}  // namespace skyroute
