// fleet_interference: the fleet planned for the network it shares (cellular_channel/
// shared_network.h) by best responses. It starts from the prioritised plan (conflict-
// free); then, round after round, each UAV in mission order plans again against all the
// others' current routes, kept clear of their motions. Its price in time, at each sample
// of fleet.network.sample_s it is in the air (planner/fleet_network.h), is its MDP cost and
//
//   -fleet.interference.outage_per_s  x sample_s   when its C2 rate under the others'
//                                                   load is below its demand
//   -fleet.interference.rise_per_db_s x sample_s x  the uplink rise over thermal it adds
//                                                   at the sites it does not use (dB)
//
// (shared_network.h's addUav, the others' instant fixed). Its response is the cheapest
// route by the space-time A* (planner/space_time_search.h) against the others' network
// averaged over their flights (meanInstant: a price per second in each state, so the
// A*'s heuristic is exact in free airspace and the search as narrow as the prioritised
// one's); it takes the response only when the response's price in time is strictly
// below its current route's, so the summed price falls with each change. A response is
// thus a best reply to the others' mean network, not proven the best in time. The rounds
// stop when no route changes, or after fleet.interference.max_rounds; every round's
// changes and summed price are reported.
#pragma once

#include "cellular_channel/shared_network.h"
#include "planner/fleet_planner.h"

namespace skyroute {

inline constexpr const char* kFleetInterferenceName = "fleet_interference";

// What the shared network charges UAV `uav` beside the others' `routes` (routes[uav] is
// its own, possibly empty: not yet flown), as the best responses above price it: per
// state, a second in the air there beside the others' network averaged over their
// flights (what the learned fleet's rewards add, fleet_learning/); and the route
// routes[uav]'s price in time.
std::vector<double> networkPriceRates(const Scenario& scenario, const NetworkMap& network,
                                      const std::vector<TimedRoute>& routes, int uav);
double networkPriceOf(const Scenario& scenario, const NetworkMap& network,
                      const std::vector<TimedRoute>& routes, int uav);
// Every route's network price under the others as they are (into its network_cost), and
// the fleet's summed price: MDP costs and network prices.
double priceFleet(const Scenario& scenario, const NetworkMap& network,
                  std::vector<TimedRoute>& routes);

FleetPlan planFleetInterference(const Scenario& scenario, const RadioMap& radio,
                                const NetworkMap& network);

}  // namespace skyroute
