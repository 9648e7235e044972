// A flight plan flown in continuous time, so that plans made anywhere (a fleet's exports
// read back, or one `.plan` per UAV from QGroundControl) can be checked against each
// other for separation (planner/fleet_separation.h):
//
//   the UAV leaves the ground at the plan's departure (its NAV_DELAY before the first
//   position) and climbs over its take-off to the take-off's altitude; it flies straight
//   to each position in turn, horizontally at the leg's commanded ground speed (else the
//   plan's cruiseSpeed, else the scenario's), vertically at the climb or descent speed,
//   a leg that does both taking the longer of the two; it holds at each position for its
//   hold time; a return to launch flies home at the last altitude; at the end it
//   descends to the ground and leaves the airspace.
//
// Heights are above home plus the plan's home above mean sea level when it gives one,
// so that plans from different homes compare; a position without an altitude keeps the
// one before (the scenario's for the first).
#pragma once

#include <vector>

#include "common/geo.h"
#include "common/scenario.h"
#include "mission/flight_plan.h"
#include "planner/fleet_separation.h"

namespace skyroute {

// Throws InputError naming the plan when its schedule is not known (a delay until a
// time of day).
std::vector<Motion> flownInTime(const FlightPlan& plan, const MapProjection& projection,
                                const Scenario& scenario);

}  // namespace skyroute
