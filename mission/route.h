// A route as a ground station flies it: straight legs between waypoints, and what the
// scenario's channel says along them. The metrics are Table II's, measured the same way
// along any polyline, so a learned path and a mission drawn by hand compare alike:
// length, coverage reliability (eq. 4, exact along each leg from the reliable zone's
// discs), the UE's handovers and link failures (cellular_channel/handover.h along the
// legs), and the longest continuous stretch outside reliable coverage.
#pragma once

#include <string>
#include <vector>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/mobility.h"
#include "common/scenario.h"

namespace skyroute {

struct LegMetrics {
  double length_m = 0.0;
  double reliable_m = 0.0;    // inside the reliable zone
  int serving_site = -1;      // the strongest site over most of the leg's samples
  double min_rsrp_dbm = 0.0;  // of the strongest site, over the leg's samples
  double min_sinr_db = 0.0;   // of the strongest site, over the leg's samples
  bool crosses_no_fly = false;
  int handovers = 0;  // the mobility events whose flown distance falls on this leg
  int handover_failures = 0;
  int radio_link_failures = 0;

  double coverageReliability() const { return length_m > 0.0 ? reliable_m / length_m : 0.0; }
};

struct RouteMetrics {
  double length_m = 0.0;
  double reliable_length_m = 0.0;
  MobilityMetrics mobility;        // handovers and link failures along the legs
  double longest_outside_m = 0.0;  // the longest continuous stretch outside the zone
  std::vector<LegMetrics> legs;

  double coverageReliability() const { return length_m > 0.0 ? reliable_length_m / length_m : 0.0; }
};

// The cell centres of `path` (take-off first) where the heading changes, with the
// first and the last: straight runs become one leg. A climb or descent between layers
// is a change of heading: its cell appears twice, once per layer. `kept` receives the
// index into `path` of each point; `must_keep` (one flag per cell of the path) marks
// cells kept whatever the heading (a hold of a timed route).
std::vector<Point> turnPoints(const Grid& grid, const std::vector<Cell>& path,
                              std::vector<std::size_t>* kept = nullptr,
                              const std::vector<char>* must_keep = nullptr);

// The metrics of flying straight between `vertices` at the scenario's altitude, or at
// `altitudes_m[i - 1]` for the leg from vertex i - 1 to i when given (one per vertex; a
// leg between two altitudes is a climb, of no horizontal length). The mobility flies each
// leg at its altitude.
RouteMetrics measureRoute(const Scenario& scenario, const ChannelModel& model,
                          const std::vector<Point>& vertices,
                          const std::vector<double>& altitudes_m = {});

// True when the segment a-b passes through the inside of a no-fly cell (touching its
// edge or corner is not crossing, as a diagonal move past a corner is not).
bool crossesNoFly(const Scenario& scenario, const std::vector<char>& no_fly, Point a, Point b);
// One flag per cell of the grid: no-fly or not.
std::vector<char> noFlyFlags(const Scenario& scenario);

}  // namespace skyroute
