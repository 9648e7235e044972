// The two MAVLink mission files: the QGroundControl plan (JSON; QGroundControl
// developer guide, "Plan File Format": mission version 2, geoFence version 2,
// rallyPoints version 2, overall version 1) and the plain-text "QGC WPL 110" list.
// Both fly: take-off at the first waypoint, a waypoint at each turn and at the
// destination, then return to launch or land there. Altitudes are above home
// (MAV_FRAME_GLOBAL_RELATIVE_ALT); home itself is given above mean sea level.
// A timed route (a fleet's) keeps its schedule in MAVLink's own items (common.xml):
// NAV_DELAY (93) holds it on the ground until its departure (ArduPilot takes off after
// it), DO_CHANGE_SPEED (178) sets the ground, climb and descent speeds it was planned
// at, and each waypoint's param1 is its hold time (s, rotary wing).
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <utility>

#include "mission/export_formats.h"

namespace skyroute {
namespace {

struct MissionItem {
  int command = 0;
  int frame = mavlink::kFrameGlobalRelativeAlt;
  double params[7] = {};  // NaN is written as null (yaw: "keep the current heading")
};

MissionItem unpositioned(int command, std::initializer_list<double> first_params) {
  MissionItem item;
  item.command = command;
  item.frame = mavlink::kFrameMission;
  std::copy(first_params.begin(), first_params.end(), item.params);
  return item;
}

// The schedule's items ahead of the take-off: the departure and the planned speeds.
void scheduleItems(const MissionDocument& m, std::vector<MissionItem>& items) {
  if (m.departure_s > 0.0)
    items.push_back(unpositioned(mavlink::kCmdNavDelay, {m.departure_s, -1, -1, -1}));
  const std::pair<int, double> speeds[] = {{mavlink::kSpeedGround, m.speed_mps},
                                           {mavlink::kSpeedClimb, m.climb_mps},
                                           {mavlink::kSpeedDescent, m.descent_mps}};
  for (const auto& [type, speed] : speeds)
    items.push_back(unpositioned(mavlink::kCmdDoChangeSpeed, {double(type), speed, -1, 0}));
}

std::vector<MissionItem> missionItems(const MissionDocument& m) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<MissionItem> items;
  const auto at = [&](int command, const GeoPoint& p, double altitude, double hold_s = 0.0) {
    MissionItem item;
    item.command = command;
    const double params[7] = {hold_s, 0, 0, nan, p.latitude_deg, p.longitude_deg, altitude};
    std::copy(std::begin(params), std::end(params), item.params);
    items.push_back(item);
  };
  const auto hold = [&](std::size_t i) {
    return m.timed() ? m.vertex_leave_s[i] - m.vertex_arrive_s[i] : 0.0;
  };
  if (m.timed()) scheduleItems(m, items);
  // Each waypoint at its layer's altitude; a climb is two waypoints over one place.
  at(mavlink::kCmdNavTakeoff, m.waypoints.front(), m.vertex_altitudes_m.front());
  if (hold(0) > 0.0)  // a take-off has no hold time: a waypoint over it holds
    at(mavlink::kCmdNavWaypoint, m.waypoints.front(), m.vertex_altitudes_m.front(), hold(0));
  for (std::size_t i = 1; i < m.waypoints.size(); ++i) {
    at(mavlink::kCmdNavWaypoint, m.waypoints[i], m.vertex_altitudes_m[i], hold(i));
  }
  if (m.options.end == MissionEnd::kLand) {
    at(mavlink::kCmdNavLand, m.waypoints.back(), 0.0);
  } else {
    MissionItem rtl;
    rtl.command = mavlink::kCmdNavReturnToLaunch;
    rtl.frame = mavlink::kFrameMission;
    items.push_back(rtl);
  }
  return items;
}

nlohmann::ordered_json number(double v) {
  return v == v ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json latLon(const GeoPoint& p) {
  return nlohmann::ordered_json::array({p.latitude_deg, p.longitude_deg});
}

}  // namespace

std::string writeQgcPlan(const MissionDocument& m) {
  nlohmann::ordered_json items = nlohmann::ordered_json::array();
  int jump_id = 1;
  for (const MissionItem& item : missionItems(m)) {
    nlohmann::ordered_json params = nlohmann::ordered_json::array();
    for (double p : item.params) params.push_back(number(p));
    const bool positioned = item.frame != mavlink::kFrameMission;
    items.push_back({{"AMSLAltAboveTerrain", nullptr},
                     {"Altitude", positioned ? item.params[6] : 0.0},
                     {"AltitudeMode", 1},  // relative to home
                     {"autoContinue", true},
                     {"command", item.command},
                     {"doJumpId", jump_id++},
                     {"frame", item.frame},
                     {"params", params},
                     {"type", "SimpleItem"}});
  }
  nlohmann::ordered_json polygons = nlohmann::ordered_json::array();
  for (const auto& ring : m.no_fly) {
    nlohmann::ordered_json points = nlohmann::ordered_json::array();
    for (const GeoPoint& p : ring) points.push_back(latLon(p));
    polygons.push_back({{"inclusion", false}, {"polygon", points}, {"version", 1}});
  }
  const GeoPoint home = m.home();
  const bool ardupilot = m.options.autopilot == Autopilot::kArduPilot;
  const nlohmann::ordered_json plan = {
      {"fileType", "Plan"},
      {"geoFence",
       {{"circles", nlohmann::ordered_json::array()}, {"polygons", polygons}, {"version", 2}}},
      {"groundStation", "skyroute"},
      {"mission",
       {{"cruiseSpeed", m.speed_mps},
        {"firmwareType", ardupilot ? mavlink::kAutopilotArduPilot : mavlink::kAutopilotPx4},
        {"globalPlanAltitudeMode", 1},
        {"hoverSpeed", m.options.hover_speed_mps},
        {"items", items},
        {"plannedHomePosition", {home.latitude_deg, home.longitude_deg, m.options.home_amsl_m}},
        {"vehicleType", mavlink::kTypeQuadrotor},
        {"version", 2}}},
      {"rallyPoints", {{"points", nlohmann::ordered_json::array()}, {"version", 2}}},
      {"skyroute", missionMetadata(m)},
      {"version", 1}};
  return plan.dump(4) + "\n";
}

std::string writeQgcWpl(const MissionDocument& m) {
  std::string text = "QGC WPL 110\n";
  char line[256];
  const auto row = [&](int index, int current, int frame, int command, const double p[7]) {
    const auto f = [](double v) { return v == v ? v : 0.0; };  // the format has no null
    std::snprintf(line, sizeof line,
                  "%d\t%d\t%d\t%d\t%.8g\t%.8g\t%.8g\t%.8g\t%.9f\t%.9f\t%.3f\t1\n", index, current,
                  frame, command, f(p[0]), f(p[1]), f(p[2]), f(p[3]), f(p[4]), f(p[5]), f(p[6]));
    text += line;
  };
  // Row 0 is home, above mean sea level, as Mission Planner and ArduPilot write it.
  const GeoPoint home = m.home();
  const double home_row[7] = {
      0, 0, 0, 0, home.latitude_deg, home.longitude_deg, m.options.home_amsl_m};
  row(0, 1, mavlink::kFrameGlobal, mavlink::kCmdNavWaypoint, home_row);
  int index = 1;
  for (const MissionItem& item : missionItems(m))
    row(index++, 0, item.frame, item.command, item.params);
  return text;
}

}  // namespace skyroute
