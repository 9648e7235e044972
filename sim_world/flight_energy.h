// The propulsion energy of flying a path of the grid, from the rotary-wing power model
// (sim_world/propulsion.h) at the scenario's speed V:
//   level flight   P(V) / V joules per metre, over every planar move's length;
//   a climb of h   (P(0) + W v_c) h / v_c: hover power plus the work against gravity,
//                  at the climb rate v_c (vehicle.climb_mps);
//   a descent of h P(0) h / v_d at the descent rate v_d: no energy is recovered;
//   a stop         at every change of direction (a turn, or a level leg meeting a climb
//                  or descent) the UAV brakes to hover, hovers vehicle.turn_hover_s at
//                  P(0), and flies on;
//   an acceleration from hover to V before every level leg (the first one too): the
//                  kinetic energy 1/2 (W / g) V^2 the rotors must add; braking recovers
//                  nothing and costs nothing beyond level flight.
// A move's own energy (level or vertical) is Markov in the cell and enters the reward
// with rewards.energy_per_kj; stops and accelerations depend on the move before, which
// the MDP's state does not hold, so they are in the path's energy, not in the reward.
#pragma once

#include <vector>

#include "common/geometry.h"
#include "common/scenario.h"
#include "sim_world/propulsion.h"

namespace skyroute {

inline constexpr double kStandardGravity = 9.80665;  // m/s^2
inline constexpr double kJoulesPerWh = 3600.0;

struct PathEnergy {
  double joules = 0.0;
  double length_m = 0.0;  // level and vertical, as Table II's length
  int stops = 0;
  int accelerations = 0;

  double wattHours() const { return joules / kJoulesPerWh; }
  double joulesPerKm() const { return length_m > 0.0 ? joules / (length_m / 1000.0) : 0.0; }
};

class FlightEnergy {
 public:
  explicit FlightEnergy(const Scenario& scenario);

  double levelJoules(double length_m) const { return level_j_per_m_ * length_m; }
  double climbJoules(double height_m) const { return climb_j_per_m_ * height_m; }
  double descentJoules(double height_m) const { return descent_j_per_m_ * height_m; }
  double stopJoules() const { return stop_j_; }
  double hoverJoules(double seconds) const { return hover_w_ * seconds; }
  double accelerationJoules() const { return acceleration_j_; }

  // `path` as Rollout::path: the take-off cell, then one cell per step (z the layer); a
  // step that stays in its cell (a refused move) flies nothing.
  PathEnergy ofPath(const std::vector<Cell>& path) const;
  // Level flight along straight legs between `vertices` (a mission's waypoints): an
  // acceleration before every straight run and a stop where the heading changes, as
  // ofPath flies a grid path, so a route and its exported mission need the same energy.
  PathEnergy ofPolyline(const std::vector<Point>& vertices) const;

  // The usable battery energy (1 - reserve) in J, when the scenario gives a battery.
  std::optional<double> usableJoules() const { return usable_j_; }
  bool overBattery(const PathEnergy& e) const { return usable_j_ && e.joules > *usable_j_; }

 private:
  // A step in a new direction: a stop, if the UAV was flying, then an acceleration to
  // V if the step is level (the rule of the header's table, for cells and waypoints).
  void startLeg(PathEnergy& e, bool flown, bool same_direction, bool level) const;

  double cell_size_m_;
  std::vector<double> altitudes_m_;
  double hover_w_;
  double level_j_per_m_, climb_j_per_m_, descent_j_per_m_, stop_j_, acceleration_j_;
  std::optional<double> usable_j_;
};

}  // namespace skyroute
