// How close the UAVs of a fleet come, in continuous time: each UAV is airborne from its
// departure at its take-off cell's centre to its arrival over the destination, flying
// straight between the cell centres of its timed route at its altitude layer (a wait
// hovers in place). Two UAVs are separated at an instant when they are at least
// fleet.separation_m apart horizontally or fleet.vertical_separation_m apart in height;
// during a climb the height is taken as anywhere between its two layers, so a climb
// conflicts with every height it passes (conservative, never missing a conflict).
//
// Between two motions that are each linear over a shared interval, the horizontal
// distance |d0 + v t| is smallest at t* = -(d0 . v) / |v|^2 clamped into the interval.
#pragma once

#include <string>
#include <vector>

#include "common/scenario.h"

namespace skyroute {

// A UAV over `cell`'s centre at `time_s`: the route's vertices, the first its departure.
struct TimedCell {
  Cell cell;
  double time_s = 0.0;
};

// One UAV's route in space and time, and what it cost (minus its return).
struct TimedRoute {
  std::string id;
  std::vector<TimedCell> steps;
  double cost = 0.0;
  bool arrived = false;
};

// The closest two routes come while both are airborne without vertical separation.
struct ClosestApproach {
  double distance_m = 0.0;  // +infinity when no two are ever airborne together unseparated
  double time_s = 0.0;
  int a = -1, b = -1;  // route indices
};

ClosestApproach closestApproach(const std::vector<TimedRoute>& routes, const Scenario& scenario);
// Every pair closer than fleet.separation_m at some instant, with its closest approach.
std::vector<ClosestApproach> conflicts(const std::vector<TimedRoute>& routes,
                                       const Scenario& scenario);

// A straight motion from `from` to `to` over [t0, t1] (t1 >= t0) at heights [z_low, z_high].
struct Motion {
  Point from, to;
  double t0 = 0.0, t1 = 0.0;
  double z_low = 0.0, z_high = 0.0;
  Point at(double t) const;
};

// The motions of a route (one per step after the first).
std::vector<Motion> motionsOf(const TimedRoute& route, const Scenario& scenario);

// The smallest horizontal distance of two motions over the time they share, where their
// height ranges are closer than `vertical_m`; +infinity when they share none.
double closestDistance(const Motion& a, const Motion& b, double vertical_m, double* when = nullptr);

}  // namespace skyroute
