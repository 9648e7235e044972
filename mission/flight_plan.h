// Flight plans made elsewhere, read back to be checked against the coverage
// (`skyroute evaluate`): a QGroundControl `.plan`, a MAVLink "QGC WPL 110" list, or a
// GeoJSON LineString (the first one of a FeatureCollection, Feature or geometry).
// What is flown is the take-off point and every positioned navigation item in order;
// a return to launch at the end is kept apart (the route is measured to its
// destination, and the way back on its own). Items that change nothing for coverage
// (camera, gimbal, speed, servo, delay, jump-free DO_ commands) are listed and skipped;
// any other item (a survey, a loiter, a jump) is a clear error naming it.
//
// The schedule, for flying the plan in time (mission/flight_schedule.h): NAV_DELAY's
// seconds before the first position are its departure, after it a hold there; a
// waypoint's param1 is its hold time (s); DO_CHANGE_SPEED sets the ground speed of the
// legs after it (speed type 0 or 1) and the climb and descent speeds (2, 3).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/geo.h"

namespace skyroute {

struct FlightPlan {
  std::string source;                    // the file, for messages
  std::string format;                    // "plan", "waypoints", "geojson"
  std::vector<GeoPoint> points;          // flown in order, take-off first
  std::vector<double> altitudes_m;       // above home, one per point (NaN: not given)
  std::vector<std::string> point_items;  // the item each point comes from, for messages
  std::optional<double> cruise_speed_mps;
  std::optional<GeoPoint> return_to;  // home, when the mission ends by returning to launch
  std::vector<std::string> skipped;   // "item 4: MAV_CMD_DO_CHANGE_SPEED (178)"
  // The schedule.
  double departure_s = 0.0;
  std::vector<double> hold_s;     // one per point
  std::vector<double> speed_mps;  // one per point: the leg's to it, NaN when not commanded
  std::optional<double> climb_mps, descent_mps;
  std::optional<double> home_amsl_m;
  std::string untimed;  // why the schedule is not known ("item 1: NAV_DELAY until ..."), or ""
};

// Reads the file; the format is found from its content. Throws InputError naming the
// file and item for anything it cannot fly.
FlightPlan readFlightPlan(const std::string& path);
FlightPlan parseFlightPlan(const std::string& text, const std::string& source);

}  // namespace skyroute
