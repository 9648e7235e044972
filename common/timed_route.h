// A UAV's route in space and time, as plain data: what the fleet planners produce
// (planner/), the flight plans write (mission/), the fleet's world processes fly and the
// fleet plan topic carries (transport/fleet_messages.h).
#pragma once

#include <string>
#include <vector>

#include "common/geometry.h"

namespace skyroute {

// A UAV over `cell`'s centre at `time_s`: the route's vertices, the first its departure.
struct TimedCell {
  Cell cell;
  double time_s = 0.0;
};

// One UAV's route in space and time, and what it cost (minus its return). steps[0] is
// over the take-off at its altitude, climbSeconds() after the departure; an arrived
// route lands from its last step.
struct TimedRoute {
  std::string id;
  double departure_s = 0.0;  // leaves the ground
  std::vector<TimedCell> steps;
  double cost = 0.0;
  double network_cost = 0.0;  // fleet_interference: the network's prices it paid besides
  bool arrived = false;
  // 1 for a route searched exactly; w > 1 where the search ran out of its exact budget
  // and went on weighted: the route costs at most w times the cheapest clear one
  // (planner/space_time_search.h, SpaceTimeBudget).
  double search_weight = 1.0;
};

}  // namespace skyroute
