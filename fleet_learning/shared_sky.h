// One UAV's mission in the sky the other UAVs of a fleet fly (fleet_learning/): its
// single-UAV world (sim_world/grid_world.h) flown in time from its departure, each step
// asked of the others' airspace (planner/space_time_search.h's Airspace) as the space-time
// planner asks it:
//
//   the take-off climb   held on the ground one straight move's time while it is
//                        blocked, at fleet.ground_hold_cost each hold
//   a move               refused while the motion is blocked: the UAV stays and pays as
//                        for a move into a no-fly cell (GridWorld::refuse), hovering one
//                        straight move's time; a move into a no-fly cell hovers too
//   the landing          hovered over the destination while the descent is blocked
//
// A hover the others' routes fly into cannot be refused: it is counted (`conflicted`),
// and a route with one is never taken. The learner's reward is the world's minus the
// network's price of the step (`rates`: per state, per second in the air, from
// networkPriceRates); the route's cost is its MDP cost as the planner counts it (moves'
// rewards, hovers at hoverCost, holds) so learned and planned fleets compare.
#pragma once

#include <vector>

#include "common/timed_route.h"
#include "planner/space_time_search.h"
#include "sim_world/grid_world.h"

namespace skyroute {

class SharedSky {
 public:
  // `world` is mission `m`'s (missionWorld), `s` its scenario (missionScenario).
  SharedSky(const Scenario& s, GridWorld& world, const Mission& m, const Airspace& others,
            const std::vector<double>& rates);

  Observation begin(std::uint64_t seed);
  StepResult step(int action);
  // The route flown since begin(): arrived once it landed.
  const TimedRoute& route() const { return route_; }
  // Its motions flown since begin() (planner/fleet_separation.h's motionsOf of route()),
  // and the time it has reached (its next step begins then).
  const std::vector<Motion>& motions() const { return motions_; }
  double time() const { return t_; }
  bool conflicted() const { return conflicted_; }
  int refusals() const { return refusals_; }

 private:
  // Stays in place one straight move's time (a refused or invalid move, a wait to land).
  void hover(int state);
  void land();
  double rate(int state) const { return rates_[static_cast<std::size_t>(state)]; }

  const Scenario& s_;
  GridWorld& world_;
  const Mission& m_;
  const Airspace& others_;
  const std::vector<double>& rates_;
  const double wait_s_;
  int state_ = 0;
  double t_ = 0.0;
  TimedRoute route_;
  std::vector<Motion> motions_;
  bool conflicted_ = false;
  int refusals_ = 0;
};

}  // namespace skyroute
