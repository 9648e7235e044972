// How close the UAVs of a fleet come, in continuous time: each UAV leaves the ground at
// its departure and climbs over its take-off cell's centre to its altitude layer (at
// vehicle.climb_mps), flies straight between the cell centres of its timed route (a wait
// hovers in place), and descends over its destination to the ground (at
// vehicle.descent_mps); before its departure and after its landing it is not in the
// airspace. Two UAVs are separated at an instant when they are at least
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
#include "common/timed_route.h"

namespace skyroute {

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

// Every route's motions (motionsOf), in the routes' order.
std::vector<std::vector<Motion>> motionsOfAll(const std::vector<TimedRoute>& routes,
                                              const Scenario& scenario);
// The motions of a route: the take-off climb, one per step after the first, and the
// landing of an arrived route.
std::vector<Motion> motionsOf(const TimedRoute& route, const Scenario& scenario);
// The take-off climb and the landing over `cell`: from the ground to its layer's height
// and back, at the vehicle's vertical speeds.
Motion takeOffMotion(const Scenario& scenario, Cell cell, double departure_s);
// The straight motion between two cells' centres (at their layers' heights) over [t0, t1]:
// a route's step, or a hover when from == to.
Motion cellMotion(const Scenario& scenario, Cell from, Cell to, double t0, double t1);
Motion landingMotion(const Scenario& scenario, Cell cell, double arrival_s);

// Flights (each its motions in time order): the closest approach of the fleet (the first
// pair, a < b in pair order, at its smallest distance; a = -1 when no two are ever in the
// air together unseparated), and every pair closer than `separation_m` with its own
// closest approach. Exact, as asking every pair of motions: runs of 16 motions whose
// boxes are farther apart than both the separation and the closest found so far are not
// asked (a thousand flights of hundreds of motions in a second, not minutes).
struct SeparationCheck {
  ClosestApproach closest;
  std::vector<ClosestApproach> conflicts;
};
SeparationCheck checkSeparation(const std::vector<std::vector<Motion>>& flights,
                                double separation_m, double vertical_m);

// The motion of `flight` (in time order) under way at `time_s`, or null when it is not in
// the air then.
const Motion* motionAt(const std::vector<Motion>& flight, double time_s);
// The smallest horizontal distance at `time_s` between two flights in the air and not
// separated in height (their motions' height ranges closer than `vertical_m`); +infinity
// when there are no such two.
double closestAt(const std::vector<std::vector<Motion>>& flights, double time_s, double vertical_m);

// The smallest horizontal distance of two motions over the time they share, where their
// height ranges are closer than `vertical_m`; +infinity when they share none.
double closestDistance(const Motion& a, const Motion& b, double vertical_m, double* when = nullptr);

}  // namespace skyroute
