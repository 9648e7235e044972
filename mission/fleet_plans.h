// A fleet plan (planner/fleet_planner.h) as files for the UAVs' ground stations and for
// maps, and a folder of plans read back and checked against each other:
//
//   <id>.plan, <id>.waypoints   each UAV's mission (export_formats.h) with its schedule:
//                               the departure as NAV_DELAY, the planned speeds, a hold
//                               time at every waypoint it hovers at; it lands at its
//                               destination (a return would cross the others unplanned)
//   fleet.geojson               RFC 7946: a LineString per UAV from the ground at its
//                               departure to the ground at its destination, with
//                               "times_s" (s from the fleet's start) and "coordTimes"
//                               (ISO 8601 UTC) at each vertex in its properties
//   fleet.kml                   KML 2.2 with a gx:Track per UAV (Google Earth's
//                               extension, namespace http://www.google.com/kml/ext/2.2),
//                               which Google Earth animates over the time slider
//
// Times count from `start_time_utc` (ISO 8601, "2000-01-01T00:00:00Z" when empty).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "cellular_channel/channel_model.h"
#include "common/scenario.h"
#include "mission/flight_plan.h"
#include "planner/fleet_planner.h"

namespace skyroute {

inline constexpr const char* kDefaultFleetStart = "2000-01-01T00:00:00Z";

// (file name, text) in the order written. Throws InputError when the scenario is not
// placed on the earth or `start_time_utc` is not an ISO 8601 UTC time.
std::vector<std::pair<std::string, std::string>> fleetPlanFiles(
    const Scenario& scenario, const ChannelModel& model, const FleetPlan& plan,
    const std::string& start_time_utc = kDefaultFleetStart);

// Seconds since 1970 of "YYYY-MM-DDTHH:MM:SSZ"; and back, to the millisecond.
double parseUtcTime(const std::string& iso);
std::string utcTime(double seconds_since_epoch);

// Plans made anywhere, one per UAV, flown in time (mission/flight_schedule.h) and
// checked pair by pair: every pair closer than fleet.separation_m horizontally while
// closer than fleet.vertical_separation_m in height, with its closest approach.
struct PlanCheck {
  std::vector<std::vector<Motion>> flights;  // per plan, in time order
  std::vector<ClosestApproach> conflicts;
  ClosestApproach closest;  // of all pairs; distance +infinity when none share the air
};
PlanCheck checkPlans(const std::vector<FlightPlan>& plans, const Scenario& scenario);
// Where a flight is at `time_s` (its last position after it, its first before).
Point positionAt(const std::vector<Motion>& flight, double time_s);

}  // namespace skyroute
