// Reads the `fleet:` block (common/fleet_spec.h) of a scenario whose map, no-fly cells,
// layers and places are already read. Used by the scenario reader only.
#pragma once

#include "common/scenario.h"
#include "common/scenario_places.h"
#include "common/yaml_node.h"

namespace skyroute {

// Missions are checked as the single UAV's start and goal are (on the map, not no-fly,
// apart, the goal reachable), ids are unique, and two take-offs at the same departure
// time are at least the separation apart.
FleetSpec readFleet(const ConfigNode& node, const Scenario& scenario, const PlaceContext& places);

}  // namespace skyroute
