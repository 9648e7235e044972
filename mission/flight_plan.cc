#include "mission/flight_plan.h"

#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/file_io.h"
#include "mission/export_formats.h"
#include "results/json_input.h"

namespace skyroute {
namespace {

using Json = nlohmann::json;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// MAVLink commands that move nothing and sense nothing of the link: listed, skipped.
// DO_ (176-252, not DO_JUMP), CONDITION_ (112-159), NAV_DELAY, camera and video
// (2000-2600, 530-531), gimbal (1000-1001).
bool changesNothingForCoverage(int command) {
  return (command >= 176 && command <= 252 && command != 177) ||
         (command >= 112 && command <= 159) || (command >= 2000 && command <= 2600) ||
         command == 93 || command == 530 || command == 531 || command == 1000 || command == 1001;
}

// The names of the commonest of them (MAVLink common.xml), for the list of skipped items.
std::string commandName(int command) {
  static const std::map<int, const char*> names = {{93, "MAV_CMD_NAV_DELAY"},
                                                   {112, "MAV_CMD_CONDITION_DELAY"},
                                                   {178, "MAV_CMD_DO_CHANGE_SPEED"},
                                                   {183, "MAV_CMD_DO_SET_SERVO"},
                                                   {203, "MAV_CMD_DO_DIGICAM_CONTROL"},
                                                   {205, "MAV_CMD_DO_MOUNT_CONTROL"},
                                                   {206, "MAV_CMD_DO_SET_CAM_TRIGG_DIST"},
                                                   {214, "MAV_CMD_DO_SET_CAM_TRIGG_INTERVAL"},
                                                   {530, "MAV_CMD_SET_CAMERA_MODE"},
                                                   {1000, "MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW"},
                                                   {2000, "MAV_CMD_IMAGE_START_CAPTURE"},
                                                   {2001, "MAV_CMD_IMAGE_STOP_CAPTURE"},
                                                   {2500, "MAV_CMD_VIDEO_START_CAPTURE"},
                                                   {2501, "MAV_CMD_VIDEO_STOP_CAPTURE"}};
  const auto it = names.find(command);
  return (it == names.end() ? std::string("MAVLink command") : std::string(it->second)) + " (" +
         std::to_string(command) + ")";
}

struct Flyer {
  FlightPlan plan;
  std::optional<GeoPoint> home;
  double speed_mps = kNan;  // the last commanded ground speed

  [[noreturn]] void fail(const std::string& item, const std::string& why) const {
    throw InputError(plan.source + ": " + item + ": " + why);
  }
  void fly(GeoPoint p, double altitude, const std::string& item) {
    if (plan.return_to) fail(item, "an item after the return to launch is never flown");
    checkPosition(p, item);
    // NaN: not given. Above home, as far as a UAV of the cellular network flies (-500 m:
    // a take-off on a hill above the valley it surveys).
    if (!std::isnan(altitude) && !(altitude >= -500.0 && altitude <= 9000.0))
      fail(item, "altitude must be in -500..9000 m above home");
    plan.points.push_back(p);
    plan.altitudes_m.push_back(altitude);
    plan.point_items.push_back(item);
    plan.hold_s.push_back(0.0);
    plan.speed_mps.push_back(speed_mps);
  }
  void hold(double seconds, const std::string& item) {
    if (!(seconds >= 0.0 && seconds <= 86400.0)) fail(item, "a hold must be 0..86400 s");
    if (plan.points.empty()) {
      plan.departure_s += seconds;
    } else {
      plan.hold_s.back() += seconds;
    }
  }
  // DO_CHANGE_SPEED: params[1] of speed type params[0]; -1 (or 0) changes nothing.
  void changeSpeed(const double params[7], const std::string& item) {
    const double speed = params[1];
    if (!(speed > 0.0)) return;
    if (!(speed <= 500.0)) fail(item, "a speed must be at most 500 m/s");
    const int type = static_cast<int>(params[0]);
    if (type == mavlink::kSpeedClimb) {
      plan.climb_mps = speed;
    } else if (type == mavlink::kSpeedDescent) {
      plan.descent_mps = speed;
    } else {
      speed_mps = speed;
    }
  }
  // The schedule's part of an item that moves nothing.
  void schedule(int command, const double params[7], const std::string& name) {
    if (command == mavlink::kCmdNavDelay) {
      if (params[0] >= 0.0) return hold(params[0], name);
      if (plan.untimed.empty()) plan.untimed = name + ": MAV_CMD_NAV_DELAY until a time of day";
    }
    if (command == mavlink::kCmdDoChangeSpeed) changeSpeed(params, name);
  }
  void checkPosition(GeoPoint p, const std::string& item) const {
    if (!(std::fabs(p.latitude_deg) <= 90.0 && std::fabs(p.longitude_deg) <= 180.0))
      fail(item, "latitude / longitude out of range (-90..90, -180..180)");
  }
  void setHome(GeoPoint p, const std::string& item) {
    checkPosition(p, item);
    home = p;
  }
  // One MAVLink mission item.
  void item(int command, int frame, const double params[7], const std::string& name) {
    const GeoPoint at{params[4], params[5]};
    const bool positioned = !(params[4] == 0.0 && params[5] == 0.0);
    double altitude = params[6];
    if (frame == mavlink::kFrameGlobal) altitude = kNan;  // above sea level: home's is unknown
    if (frame != mavlink::kFrameGlobal && frame != mavlink::kFrameGlobalRelativeAlt &&
        frame != mavlink::kFrameMission && frame != 5 && frame != 6) {
      fail(name, "frame " + std::to_string(frame) + " is not a global frame skyroute can place");
    }
    switch (command) {
      case mavlink::kCmdNavTakeoff:
        if (positioned) return fly(at, altitude, name);
        if (!home) fail(name, "a take-off without a position needs the plan's home");
        return fly(*home, altitude, name);
      case mavlink::kCmdNavWaypoint:
      case 82:  // NAV_SPLINE_WAYPOINT: flown as a straight leg
      case mavlink::kCmdNavLand:
        if (!positioned) {
          if (command == mavlink::kCmdNavLand) return;  // lands where it is
          fail(name, "a waypoint without a position");
        }
        fly(at, altitude, name);
        if (command != mavlink::kCmdNavLand) hold(params[0], name);  // param1: hold (s)
        return;
      case mavlink::kCmdNavReturnToLaunch:
        if (plan.points.empty()) fail(name, "return to launch before any position");
        plan.return_to = home ? *home : plan.points.front();
        return;
      default:
        if (changesNothingForCoverage(command)) {
          plan.skipped.push_back(name + ": " + commandName(command));
          return schedule(command, params, name);
        }
        fail(name, "MAVLink command " + std::to_string(command) +
                       " is not one skyroute can fly (take-off, waypoint, spline waypoint, "
                       "land, return to launch)");
    }
  }
};

// o[key], or null when o is not an object or has no such key: the reader never indexes
// what is not there (found by fuzz/fuzz_flight_plan.cc: a LineString without
// coordinates was indexed past its end).
const Json& field(const Json& o, const char* key) {
  static const Json null;
  if (!o.is_object()) return null;
  const auto it = o.find(key);
  return it == o.end() ? null : *it;
}

std::string textOf(const Json& v) {
  return v.is_string() ? v.get<std::string>() : "";
}

double paramOf(const Json& params, std::size_t i) {
  return params.size() > i && params[i].is_number() ? params[i].get<double>()
                                                    : (i == 3 ? kNan : 0.0);
}

FlightPlan parseQgcPlan(const Json& root, Flyer flyer) {
  const Json& mission = field(root, "mission");
  if (!mission.is_object()) flyer.fail("mission", "a plan needs a mission object");
  if (field(mission, "version") != 2) flyer.fail("mission", "version must be 2");
  if (const Json& speed = field(mission, "cruiseSpeed"); speed.is_number()) {
    // The range of evaluate --speed: a multicopter's to a fixed wing's.
    if (!(speed.get<double>() >= 0.1 && speed.get<double>() <= 500.0))
      flyer.fail("mission", "cruiseSpeed must be in 0.1..500 m/s, got " + describeJson(speed));
    flyer.plan.cruise_speed_mps = speed.get<double>();
  }
  const Json& home = field(mission, "plannedHomePosition");
  if (home.is_array() && home.size() >= 2 && home[0].is_number() && home[1].is_number()) {
    flyer.setHome({home[0].get<double>(), home[1].get<double>()}, "mission: plannedHomePosition");
    if (home.size() >= 3 && home[2].is_number()) flyer.plan.home_amsl_m = home[2].get<double>();
  }
  if (!field(mission, "items").is_array()) flyer.fail("mission", "no items");
  int index = 0;
  for (const Json& item : field(mission, "items")) {
    const std::string name = "item " + std::to_string(++index);
    const std::string type = textOf(field(item, "type"));
    if (type != "SimpleItem") {
      const Json& complex = field(item, "complexItemType");
      const std::string shown = type.size() > 80 ? quotedExcerpt(type) : type;
      flyer.fail(name, (type.empty() ? std::string("an item without a type") : "a " + shown) +
                           (complex.is_null() ? "" : " (" + describeJson(complex) + ")") +
                           " cannot be flown by skyroute: draw it as waypoints");
    }
    if (field(item, "command").is_null() || !field(item, "params").is_array()) {
      flyer.fail(name, "a SimpleItem needs command and params");
    }
    double params[7];
    for (std::size_t i = 0; i < 7; ++i) params[i] = paramOf(field(item, "params"), i);
    const auto whole = [&](const char* key, long long fallback) {
      const Json& v = field(item, key);
      if (v.is_null()) return static_cast<int>(fallback);
      if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 65535) {
        flyer.fail(name, std::string(key) + " must be a whole number in 0..65535");
      }
      return static_cast<int>(v.get<long long>());
    };
    flyer.item(whole("command", 0), whole("frame", mavlink::kFrameGlobalRelativeAlt), params, name);
  }
  return flyer.plan;
}

FlightPlan parseQgcWpl(const std::string& text, Flyer flyer) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  for (int number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::istringstream fields(line);
    double f[12];
    int n = 0;
    while (n < 12 && fields >> f[n]) ++n;
    std::string rest;
    if (n != 12 || (fields >> rest)) {
      flyer.fail("line " + std::to_string(number), "a QGC WPL row has 12 tab-separated numbers");
    }
    // Index, current, frame, command and autocontinue are whole numbers (found by
    // fuzz/fuzz_flight_plan.cc: 1e11 does not fit an int).
    const std::string where = "line " + std::to_string(number);
    for (const int column : {0, 1, 2, 3, 11}) {
      if (!(f[column] >= 0.0 && f[column] <= 65535.0 && f[column] == std::floor(f[column]))) {
        flyer.fail(where,
                   "column " + std::to_string(column + 1) + " must be a whole number in 0..65535");
      }
    }
    const int index = static_cast<int>(f[0]);
    const double params[7] = {f[4], f[5], f[6], f[7], f[8], f[9], f[10]};
    if (index == 0 && flyer.plan.points.empty() && !flyer.home) {
      flyer.setHome({f[8], f[9]}, "line " + std::to_string(number) + " (home)");  // row 0
      flyer.plan.home_amsl_m = f[10];
      continue;
    }
    flyer.item(static_cast<int>(f[3]), static_cast<int>(f[2]), params,
               "item " + std::to_string(index) + " (line " + std::to_string(number) + ")");
  }
  return flyer.plan;
}

// The first LineString with coordinates, depth first, at most 8 levels down (a
// collection of features of geometries is 3): deeper nesting is no flight plan.
const Json* firstLineString(const Json& node, int depth = 0) {
  if (depth > 8) return nullptr;
  const std::string type = textOf(field(node, "type"));
  if (type == "LineString" && field(node, "coordinates").is_array()) return &node;
  if (type == "Feature") return firstLineString(field(node, "geometry"), depth + 1);
  if (type == "FeatureCollection" && field(node, "features").is_array()) {
    for (const Json& f : field(node, "features"))
      if (const Json* line = firstLineString(f, depth + 1)) return line;
  }
  return nullptr;
}

FlightPlan parseGeoJson(const Json& root, Flyer flyer) {
  const Json* line = firstLineString(root);
  if (!line) flyer.fail("GeoJSON", "holds no LineString");
  int index = 0;
  for (const Json& p : field(*line, "coordinates")) {
    const std::string name = "position " + std::to_string(++index);
    if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number())
      flyer.fail(name, "a position is [longitude, latitude] or [longitude, latitude, altitude]");
    flyer.fly({p[1].get<double>(), p[0].get<double>()},
              p.size() > 2 && p[2].is_number() ? p[2].get<double>() : kNan, name);
  }
  return flyer.plan;
}

}  // namespace

FlightPlan parseFlightPlan(const std::string& text, const std::string& source) {
  Flyer flyer;
  flyer.plan.source = source;
  FlightPlan plan;
  const Json root = text.rfind("QGC WPL", 0) == 0 ? Json() : parseBoundedJson(text, source);
  if (text.rfind("QGC WPL", 0) == 0) {
    flyer.plan.format = "waypoints";
    plan = parseQgcWpl(text, flyer);
  } else if (root.is_discarded() || !root.is_object()) {
    throw InputError(source + ": neither a QGroundControl plan, a QGC WPL file nor GeoJSON");
  } else if (textOf(field(root, "fileType")) == "Plan") {
    flyer.plan.format = "plan";
    plan = parseQgcPlan(root, flyer);
  } else {
    flyer.plan.format = "geojson";
    plan = parseGeoJson(root, flyer);
  }
  if (plan.points.size() < 2)
    throw InputError(source + ": the mission flies fewer than two positions");
  return plan;
}

FlightPlan readFlightPlan(const std::string& path) {
  if (const auto why = unreadableDataFile(path, 64'000'000)) throw InputError(path + " " + *why);
  const std::optional<std::string> text = readFile(path);
  if (!text) throw InputError(path + ": cannot read the mission");
  return parseFlightPlan(*text, path);
}

}  // namespace skyroute
