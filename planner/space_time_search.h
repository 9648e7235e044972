// One UAV's route in space and time among others (the fleet planners' low level): A*
// over (state, time) from the ground at its departure to the ground at its destination,
// with the exact single-UAV cost-to-go as its heuristic (consistent, so the first
// landing popped is the cheapest route the airspace allows; among equal estimates the
// deepest node first). Each motion is asked of an `Airspace` before it is taken:
//
//   the take-off climb      from the ground (kOnTheGround) over the take-off cell
//   a move                  from its state to the next, in the world's flight time
//   a hover                 in its cell for one straight move's time, paid as a move into
//                           that cell plus its hover energy and outage time
//   a hold on the ground    before the take-off, one straight move's time, at
//                           fleet.ground_hold_cost (no motion: it is not in the air)
//   the landing             the descent over the destination (to kLanded); while it is
//                           refused, the UAV hovers there
//
// The search gives up past the episode's step limit in time (max_steps diagonal moves)
// or 2,000,000 expansions (about 200 MB), returning a route that has not arrived.
#pragma once

#include <unordered_map>
#include <vector>

#include "common/radio_map.h"
#include "common/scenario.h"
#include "planner/fleet_separation.h"
#include "sim_world/grid_world.h"

namespace skyroute {

class ResumableValues;  // planner/resumable_values.h
class PricedValues;     // planner/priced_values.h

inline constexpr long long kMaxSpaceTimeExpansions = 2'000'000;
inline constexpr int kOnTheGround = -1;  // a motion's `from` before the take-off
inline constexpr int kLanded = -2;       // a motion's `to` after the landing

// Which motion of a route a Motion is: from and to states, and when it begins.
struct MotionStep {
  int from = kOnTheGround, to = kLanded;
  double t0 = 0.0;
};

// What the other UAVs leave of the airspace to the one being planned.
class Airspace {
 public:
  virtual ~Airspace() = default;
  virtual bool blocked(const MotionStep& step, const Motion& motion) const = 0;
};

// The motions of the UAVs planned before (prioritised planning), bucketed by time and by
// tile of the map, so a motion asks only those it overlaps in time near where it flies:
// a reserved motion is filed under every tile its extent, widened by the separation,
// touches (two motions closer than the separation have points that close, and the
// closest distance is horizontal, planner/fleet_separation.h), the asking motion looks in
// the tiles its own extent touches. The answers are those of asking every motion.
class Reservations : public Airspace {
 public:
  Reservations(const Scenario& s, double bucket_s);
  void add(const TimedRoute& route, int owner = -1);
  // One motion of UAV `owner` (a fleet learning at once reserves each as it is flown).
  void add(const Motion& motion, int owner);
  // Takes UAV `owner`'s motions out (its route planned again): they block nothing after.
  void remove(int owner);
  bool blocked(const MotionStep& step, const Motion& motion) const override;
  // Whether a motion of another UAV than `owner` blocks `motion`.
  bool blockedExcept(int owner, const Motion& motion) const;

 private:
  long long bucket(double t) const;
  // Visits the (time bucket, tile) keys of a motion's extent widened by `margin_m`
  // until `visit(key)` returns true.
  template <class Visit>
  void forEachKey(const Motion& m, double margin_m, Visit&& visit) const;
  const Scenario& scenario_;
  double bucket_s_, tile_m_;
  std::vector<Motion> motions_;
  std::vector<int> owners_;  // by motion; -1 for a whole route's
  std::unordered_map<long long, std::vector<std::size_t>> buckets_;
};

// A price on a motion beyond the MDP's reward (the shared network's, planner/
// fleet_interference.h): >= 0, so the heuristic stays consistent. `t1` is the motion's end.
class MotionCost {
 public:
  virtual ~MotionCost() = default;
  virtual double cost(const MotionStep& step, double t1) const = 0;
};

// Mission `m` over `world` (its own scenario `s`), `values` its exact single-UAV values
// (planner/exact_optimum.h); `expansions` counts the A* nodes expanded. With `extra`, each
// airborne motion pays its price too, and the route's cost includes them.
TimedRoute planInSpaceTime(const Scenario& s, const GridWorld& world, const RadioMap& radio,
                           const std::vector<double>& values, const Mission& m,
                           const Airspace& airspace, long long& expansions,
                           const MotionCost* extra = nullptr);
// How far the search stays exact: past `exact_expansions` it goes on as weighted A*
// (Pohl 1970) with the heuristic times `then_weight` on the costs without the goal's
// reward, the open nodes ordered again, nothing searched lost; the route it then finds
// costs at most then_weight times the cheapest clear one (goal reward aside), and says so
// in TimedRoute::search_weight. Where many routes of equal cost arrive at many times
// (kings moves: a diagonal costs a straight move's reward and takes sqrt 2 its time), an
// exact search must try each before it may pay one more hover; the weighted one need not.
struct SpaceTimeBudget {
  long long exact_expansions = kMaxSpaceTimeExpansions;
  double then_weight = 1.0;
};

// The same with the values computed as the search asks for them (the same route).
TimedRoute planInSpaceTime(const Scenario& s, const GridWorld& world, const RadioMap& radio,
                           ResumableValues& values, const Mission& m, const Airspace& airspace,
                           long long& expansions, SpaceTimeBudget budget = {});

// The same with the priced values computed as the search asks for them (the
// interference-aware planner's; `extra` the exact price).
TimedRoute planInSpaceTime(const Scenario& s, const GridWorld& world, const RadioMap& radio,
                           PricedValues& values, const Mission& m, const Airspace& airspace,
                           long long& expansions, const MotionCost* extra);
// The MDP cost of a hover of one straight move's time in `state`'s cell, as the search
// prices a wait: a move into the cell, its hover energy and its outage time.
double hoverCost(const Scenario& s, const RadioMap& radio, int state);
// What a hold on the ground before the take-off costs (fleet.ground_hold_cost).
double groundHoldCost(const Scenario& s);

// The steps of a route, one per motion of motionsOf(route).
std::vector<MotionStep> motionStepsOf(const TimedRoute& route, const Scenario& scenario);

}  // namespace skyroute
