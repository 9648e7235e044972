#include "mission/fleet_plans.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "mission/export_formats.h"
#include "mission/flight_schedule.h"

namespace skyroute {
namespace {

using Json = nlohmann::ordered_json;

// A timed route as a path of cells (its hovers folded) and when each cell is reached
// and left.
std::pair<std::vector<Cell>, PathSchedule> pathAndSchedule(const TimedRoute& r) {
  std::vector<Cell> path;
  PathSchedule schedule;
  schedule.departure_s = r.departure_s;
  for (const TimedCell& step : r.steps) {
    if (!path.empty() && path.back() == step.cell) {
      schedule.leave_s.back() = step.time_s;  // a hover: held until now
      continue;
    }
    path.push_back(step.cell);
    schedule.arrive_s.push_back(step.time_s);
    schedule.leave_s.push_back(step.time_s);
  }
  return {path, schedule};
}

// A vertex of a UAV's flight on the earth, from the ground at its departure to the
// ground at its landing.
struct TimedVertex {
  GeoPoint at;
  double altitude_m = 0.0;  // above the take-off
  double time_s = 0.0;
};

std::vector<TimedVertex> timedVertices(const MissionDocument& m) {
  std::vector<TimedVertex> v{{m.waypoints.front(), 0.0, m.departure_s}};
  for (std::size_t i = 0; i < m.waypoints.size(); ++i) {
    v.push_back({m.waypoints[i], m.vertex_altitudes_m[i], m.vertex_arrive_s[i]});
    if (m.vertex_leave_s[i] > m.vertex_arrive_s[i])
      v.push_back({m.waypoints[i], m.vertex_altitudes_m[i], m.vertex_leave_s[i]});
  }
  const TimedVertex& last = v.back();
  v.push_back({last.at, 0.0, last.time_s + last.altitude_m / m.descent_mps});
  return v;
}

std::string fleetGeoJson(const std::vector<MissionDocument>& docs,
                         const std::vector<std::string>& ids, double epoch_s) {
  Json features = Json::array();
  for (std::size_t k = 0; k < docs.size(); ++k) {
    Json coordinates = Json::array(), times = Json::array(), iso = Json::array();
    for (const TimedVertex& v : timedVertices(docs[k])) {
      coordinates.push_back(Json::array(
          {v.at.longitude_deg, v.at.latitude_deg, docs[k].options.home_amsl_m + v.altitude_m}));
      times.push_back(v.time_s);
      iso.push_back(utcTime(epoch_s + v.time_s));
    }
    Json properties = {{"id", ids[k]},
                       {"algorithm", docs[k].labels.algorithm},
                       {"departure_s", times.front()},
                       {"landing_s", times.back()},
                       {"times_s", times},
                       {"coordTimes", iso}};
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "LineString"}, {"coordinates", coordinates}}},
                        {"properties", properties}});
  }
  return Json{{"type", "FeatureCollection"}, {"features", features}}.dump(2) + "\n";
}

std::string fleetKml(const std::vector<MissionDocument>& docs, const std::vector<std::string>& ids,
                     const std::string& title, double epoch_s) {
  std::string text =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<kml xmlns=\"http://www.opengis.net/kml/2.2\" "
      "xmlns:gx=\"http://www.google.com/kml/ext/2.2\">\n<Document>\n<name>" +
      xmlEscaped(title) + "</name>\n";
  char coord[128];
  for (std::size_t k = 0; k < docs.size(); ++k) {
    const std::vector<TimedVertex> vertices = timedVertices(docs[k]);
    std::string when, where;
    for (const TimedVertex& v : vertices) {
      when += "<when>" + utcTime(epoch_s + v.time_s) + "</when>\n";
      std::snprintf(coord, sizeof coord, "<gx:coord>%.9f %.9f %.3f</gx:coord>\n",
                    v.at.longitude_deg, v.at.latitude_deg, v.altitude_m);
      where += coord;
    }
    text += "<Placemark>\n<name>" + xmlEscaped(ids[k]) + "</name>\n<gx:Track>\n" +
            "<altitudeMode>relativeToGround</altitudeMode>\n" + when + where +
            "</gx:Track>\n</Placemark>\n";
  }
  return text + "</Document>\n</kml>\n";
}

}  // namespace

double parseUtcTime(const std::string& iso) {
  std::tm tm{};
  int consumed = 0;
  if (std::sscanf(iso.c_str(), "%4d-%2d-%2dT%2d:%2d:%2dZ%n", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                  &tm.tm_hour, &tm.tm_min, &tm.tm_sec, &consumed) != 6 ||
      consumed != static_cast<int>(iso.size()) || tm.tm_mon < 1 || tm.tm_mon > 12 ||
      tm.tm_mday < 1 || tm.tm_mday > 31 || tm.tm_hour > 23 || tm.tm_min > 59 || tm.tm_sec > 60) {
    throw InputError("'" + iso + "' is not a UTC time as YYYY-MM-DDTHH:MM:SSZ");
  }
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  return static_cast<double>(timegm(&tm));
}

std::string utcTime(double seconds_since_epoch) {
  const double whole = std::floor(seconds_since_epoch);
  long long ms = std::llround((seconds_since_epoch - whole) * 1000.0);
  std::time_t t = static_cast<std::time_t>(whole);
  if (ms == 1000) ++t, ms = 0;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[64];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03lldZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
  return text;
}

std::vector<std::pair<std::string, std::string>> fleetPlanFiles(const Scenario& scenario,
                                                                const ChannelModel& model,
                                                                const FleetPlan& plan,
                                                                const std::string& start_time_utc) {
  const double epoch_s = parseUtcTime(start_time_utc.empty() ? kDefaultFleetStart : start_time_utc);
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<MissionDocument> docs;
  std::vector<std::string> ids;
  MissionOptions options;
  options.end = MissionEnd::kLand;
  for (std::size_t i = 0; i < plan.routes.size(); ++i) {
    const TimedRoute& r = plan.routes[i];
    if (!r.arrived) throw InputError(plan.algorithm + ": mission " + r.id + " does not arrive");
    const Scenario s = missionScenario(scenario, scenario.fleet.missions[i]);
    const auto [path, schedule] = pathAndSchedule(r);
    const MissionLabels labels{plan.algorithm, "fleet", "UAV " + r.id + " of the fleet",
                               scenario.channel.model};
    docs.push_back(missionDocument(s, model, path, labels, options, schedule));
    ids.push_back(r.id);
    files.push_back({r.id + ".plan", writeQgcPlan(docs.back())});
    files.push_back({r.id + ".waypoints", writeQgcWpl(docs.back())});
  }
  files.push_back({"fleet.geojson", fleetGeoJson(docs, ids, epoch_s)});
  files.push_back(
      {"fleet.kml", fleetKml(docs, ids, scenario.name + " " + plan.algorithm, epoch_s)});
  return files;
}

PlanCheck checkPlans(const std::vector<FlightPlan>& plans, const Scenario& scenario) {
  const MapProjection projection = mapProjection(scenario, "a fleet's plans");
  PlanCheck check;
  for (const FlightPlan& plan : plans)
    check.flights.push_back(flownInTime(plan, projection, scenario));
  SeparationCheck separation = checkSeparation(check.flights, scenario.fleet.separation_m,
                                               scenario.fleet.vertical_separation_m);
  check.closest = separation.closest;
  check.conflicts = std::move(separation.conflicts);
  return check;
}

Point positionAt(const std::vector<Motion>& flight, double time_s) {
  for (const Motion& m : flight)
    if (time_s <= m.t1) return m.at(time_s);
  return flight.back().to;
}

}  // namespace skyroute
