// A route ready to leave skyroute as a flight plan: its waypoints on the earth, the
// route's metrics, the sites, the no-fly areas and the reliable zone, as plain data that
// every export format (export_formats.h) writes. Built from a path of cells (a learner's
// greedy path, or the exact optimum) through the scenario's projection (common/geo.h).
#pragma once

#include <string>
#include <vector>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/link_profile.h"
#include "common/named.h"
#include "common/scenario.h"
#include "mission/route.h"
#include "sim_world/flight_energy.h"

namespace skyroute {

enum class MissionEnd { kReturnToLaunch, kLand };
inline constexpr Named<MissionEnd> kMissionEndNames[] = {{"rtl", MissionEnd::kReturnToLaunch},
                                                         {"land", MissionEnd::kLand}};

// The autopilot the plan is for (MAVLink MAV_AUTOPILOT: PX4 12, ArduPilot 3).
enum class Autopilot { kPx4, kArduPilot };
inline constexpr Named<Autopilot> kAutopilotNames[] = {{"px4", Autopilot::kPx4},
                                                       {"ardupilot", Autopilot::kArduPilot}};

struct MissionOptions {
  MissionEnd end = MissionEnd::kReturnToLaunch;
  Autopilot autopilot = Autopilot::kPx4;
  double home_amsl_m = 0.0;      // the take-off's height above mean sea level, if known
  double hover_speed_mps = 5.0;  // QGroundControl's default for multirotors
};

// Where the route came from, for every format's metadata.
struct MissionLabels {
  std::string algorithm;  // "optimal", "qlearning"
  std::string seed;       // the seed whose path it is ("7"), "all" for the optimum
  std::string route;      // which path: "the greedy path of 25 of 30 seeds"
  std::string channel_model;
};

struct MissionSite {
  std::string name;
  GeoPoint at;
  std::vector<int> pcis;
  double antenna_height_m = 0.0;
  double frequency_mhz = 0.0;
};

// A stretch of the route inside or outside the reliable zone.
struct CoveragePiece {
  std::vector<GeoPoint> line;
  bool reliable = false;
  std::vector<double> altitudes_m;  // above the take-off, one per point of `line`
};

// When a timed route (a fleet's) reaches and leaves each cell of its path: the time
// between is a hold (a hover). Empty for a route flown without a schedule.
struct PathSchedule {
  double departure_s = 0.0;               // leaves the ground, climbing over the take-off
  std::vector<double> arrive_s, leave_s;  // one per cell of the path
};

struct MissionDocument {
  std::string scenario_name;
  std::string scenario_file;
  MissionLabels labels;
  MissionOptions options;
  double altitude_m = 0.0;  // above the take-off
  double speed_mps = 0.0;
  std::vector<Point> vertices;             // on the map: take-off, each turn, destination
  std::vector<GeoPoint> waypoints;         // the same on the earth
  std::vector<double> vertex_altitudes_m;  // above the take-off, one per vertex (its layer)
  RouteMetrics metrics;
  PathEnergy energy;                          // of the path of cells (sim_world/flight_energy.h)
  OutageMetrics outage;                       // along the legs (cellular_channel/link_profile.h)
  std::vector<std::string> leg_serving_site;  // the name of each leg's serving site
  std::vector<CoveragePiece> coverage;
  std::vector<MissionSite> sites;
  std::vector<std::vector<GeoPoint>> no_fly;         // rings, counter-clockwise, not closed
  std::vector<std::vector<GeoPoint>> reliable_zone;  // one ring per disc, the same way
  std::string projection;                            // PROJ definition of the map
  // A timed route's schedule at its vertices (empty when untimed), and the vertical
  // speeds it was planned with (scenario.vehicle).
  double departure_s = 0.0;
  std::vector<double> vertex_arrive_s, vertex_leave_s;
  double climb_mps = 0.0, descent_mps = 0.0;

  GeoPoint home() const { return waypoints.front(); }
  bool timed() const { return !vertex_arrive_s.empty(); }
};

// Throws InputError when the scenario is not placed on the earth or the path is empty.
// With a schedule, every cell held at is a vertex of its own.
MissionDocument missionDocument(const Scenario& scenario, const ChannelModel& model,
                                const std::vector<Cell>& path, const MissionLabels& labels,
                                const MissionOptions& options, const PathSchedule& schedule = {});

// The no-fly cells as few rectangles (runs of a row, stacked while they match), each
// as its four corners on the map, counter-clockwise from the south-west.
std::vector<std::vector<Point>> noFlyRectangles(const Scenario& scenario);

}  // namespace skyroute
