// `fleet:` — many UAVs in one sky, each with a mission over the scenario's map, sharing
// its cells and airspace (the fleet planners, planner/fleet_planner.h):
//
//   fleet:
//     separation_m: 100           horizontal separation two UAVs must keep (ours: below
//                                 the paper's 250 m cells, the order of the buffers of
//                                 strategic deconfliction volumes)
//     vertical_separation_m: 30   between altitude layers: two UAVs at least this far
//                                 apart in height are separated whatever the distance
//     c2_rate_kbps: 100           each UAV's command-and-control demand (TR 36.777
//                                 5.1: 60-100 kbps for C2; the upper end)
//     missions:                   a list of {id, start, goal, departure_s}, places as
//       - {id: U1, start: [1, 2], goal: [38, 13], departure_s: 0}      for start / goal
//     missions_from: m.csv        or a CSV: id,start_x_m,start_y_m,goal_x_m,goal_y_m,
//                                 departure_s (or _latitude_deg / _longitude_deg for
//                                 the _x_m / _y_m columns, with area.origin)
//     generate: {count: 8, seed: 1, min_trip_m: 3000}   or drawn (benchmarks)
//     ground_hold_cost: 0.3       the cost of holding on the ground, before the take-off,
//                                 for one straight move's time (default: -rewards.
//                                 reliable_move, the cheapest the table prices a move's
//                                 time; 0: ground holds are free)
//
// Time is the flight's: each UAV flies at flight.speed_mps, a move takes its length over
// the speed, and a UAV may wait (hover) in its cell for one straight move's time, paid as
// a move into that cell (rewards.move or reliable_move) plus its hover energy
// (rewards.energy_per_kj) and its outage time (rewards.outage_per_s).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/geometry.h"

namespace skyroute {

struct Mission {
  std::string id;
  Cell start;  // z: the take-off layer
  Cell goal;
  double departure_s = 0.0;
};

struct FleetSpec {
  std::vector<Mission> missions;
  double separation_m = 100.0;
  double vertical_separation_m = 30.0;
  double c2_rate_kbps = 100.0;
  std::optional<double> ground_hold_cost;  // unset: -rewards.reliable_move
  bool empty() const { return missions.empty(); }
};

}  // namespace skyroute
