#include "planner/fleet_separation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skyroute {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

Point Motion::at(double t) const {
  if (t1 <= t0) return to;
  const double f = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
  return {from.x + (to.x - from.x) * f, from.y + (to.y - from.y) * f};
}

namespace {
double heightOf(const Scenario& scenario, Cell c) {
  return scenario.altitudes_m[static_cast<std::size_t>(c.z)];
}
}  // namespace

Motion takeOffMotion(const Scenario& scenario, Cell cell, double departure_s) {
  const Point p = scenario.grid.center(cell);
  const double h = heightOf(scenario, cell);
  return {p, p, departure_s, departure_s + h / scenario.vehicle.climb_mps, 0.0, h};
}

Motion landingMotion(const Scenario& scenario, Cell cell, double arrival_s) {
  const Point p = scenario.grid.center(cell);
  const double h = heightOf(scenario, cell);
  return {p, p, arrival_s, arrival_s + h / scenario.vehicle.descent_mps, 0.0, h};
}

Motion cellMotion(const Scenario& scenario, Cell from, Cell to, double t0, double t1) {
  const double za = heightOf(scenario, from), zb = heightOf(scenario, to);
  return {scenario.grid.center(from), scenario.grid.center(to), t0, t1,
          std::min(za, zb),           std::max(za, zb)};
}

std::vector<Motion> motionsOf(const TimedRoute& route, const Scenario& scenario) {
  std::vector<Motion> motions;
  if (route.steps.empty()) return motions;
  motions.push_back(takeOffMotion(scenario, route.steps.front().cell, route.departure_s));
  for (std::size_t i = 1; i < route.steps.size(); ++i) {
    const TimedCell& a = route.steps[i - 1];
    const TimedCell& b = route.steps[i];
    motions.push_back(cellMotion(scenario, a.cell, b.cell, a.time_s, b.time_s));
  }
  if (route.arrived)
    motions.push_back(landingMotion(scenario, route.steps.back().cell, route.steps.back().time_s));
  return motions;
}

double closestDistance(const Motion& a, const Motion& b, double vertical_m, double* when) {
  const double t0 = std::max(a.t0, b.t0), t1 = std::min(a.t1, b.t1);
  if (t1 < t0) return kInfinity;
  // The height ranges' gap: separated when it is at least vertical_m.
  const double gap = std::max(a.z_low, b.z_low) - std::min(a.z_high, b.z_high);
  if (gap >= vertical_m) return kInfinity;
  const Point pa = a.at(t0), pb = b.at(t0), qa = a.at(t1), qb = b.at(t1);
  const double dx = pa.x - pb.x, dy = pa.y - pb.y;
  const double span = t1 - t0;
  const double vx = span > 0.0 ? ((qa.x - qb.x) - dx) / span : 0.0;
  const double vy = span > 0.0 ? ((qa.y - qb.y) - dy) / span : 0.0;
  const double vv = vx * vx + vy * vy;
  const double s = vv > 0.0 ? std::clamp(-(dx * vx + dy * vy) / vv, 0.0, span) : 0.0;
  if (when) *when = t0 + s;
  return std::hypot(dx + vx * s, dy + vy * s);
}

namespace {

// A run of a flight's motions and the box they fly in: horizontal extent and time.
struct MotionBlock {
  double x0, x1, y0, y1, t0, t1;
  std::size_t begin, end;
};

constexpr std::size_t kBlockMotions = 16;

std::vector<MotionBlock> blocksOf(const std::vector<Motion>& flight) {
  std::vector<MotionBlock> blocks;
  for (std::size_t begin = 0; begin < flight.size(); begin += kBlockMotions) {
    MotionBlock b{
        kInfinity,        -kInfinity, kInfinity, -kInfinity,
        flight[begin].t0, 0.0,        begin,     std::min(flight.size(), begin + kBlockMotions)};
    for (std::size_t k = b.begin; k < b.end; ++k) {
      const Motion& m = flight[k];
      b.x0 = std::min({b.x0, m.from.x, m.to.x});
      b.x1 = std::max({b.x1, m.from.x, m.to.x});
      b.y0 = std::min({b.y0, m.from.y, m.to.y});
      b.y1 = std::max({b.y1, m.from.y, m.to.y});
      b.t1 = std::max(b.t1, m.t1);
    }
    blocks.push_back(b);
  }
  return blocks;
}

// The horizontal gap between two blocks' boxes: no two of their points are closer.
double gapBetween(const MotionBlock& a, const MotionBlock& b) {
  return std::hypot(std::max(0.0, std::max(a.x0, b.x0) - std::min(a.x1, b.x1)),
                    std::max(0.0, std::max(a.y0, b.y0) - std::min(a.y1, b.y1)));
}

// Flights i and j (i < j): their closest approach over the motion pairs of blocks nearer
// than `*threshold`, in the order every motion pair would be asked (a motion of i, then
// j's in time), so ties keep the first; `*threshold` is lowered to the fleet's closest.
ClosestApproach closestOfPair(const std::vector<Motion>& fi, const std::vector<MotionBlock>& bi,
                              const std::vector<Motion>& fj, const std::vector<MotionBlock>& bj,
                              double vertical_m, double separation_m, double& fleet_closest) {
  ClosestApproach closest{kInfinity, 0.0, -1, -1};
  std::vector<const MotionBlock*> near;
  std::size_t first = 0;  // j's first block not over before the current block of i
  for (const MotionBlock& a : bi) {
    while (first < bj.size() && bj[first].t1 < a.t0) ++first;
    near.clear();
    // A nanometre over: a motion's interpolated points may round closer than its box.
    const double threshold = std::max(separation_m, fleet_closest) + 1e-9;
    for (std::size_t k = first; k < bj.size() && bj[k].t0 <= a.t1; ++k)
      if (gapBetween(a, bj[k]) <= threshold) near.push_back(&bj[k]);
    for (std::size_t m = a.begin; m < a.end && !near.empty(); ++m) {
      const Motion& ma = fi[m];
      for (const MotionBlock* b : near) {
        if (b->t0 > ma.t1) break;
        for (std::size_t k = b->begin; k < b->end; ++k) {
          const Motion& mb = fj[k];
          if (mb.t0 > ma.t1) break;  // a flight's motions are in time order
          if (mb.t1 < ma.t0) continue;
          double when = 0.0;
          const double d = closestDistance(ma, mb, vertical_m, &when);
          if (d < closest.distance_m) closest.distance_m = d, closest.time_s = when;
        }
      }
    }
    fleet_closest = std::min(fleet_closest, closest.distance_m);
  }
  return closest;
}

}  // namespace

SeparationCheck checkSeparation(const std::vector<std::vector<Motion>>& flights,
                                double separation_m, double vertical_m) {
  SeparationCheck check;
  check.closest = {kInfinity, 0.0, -1, -1};
  std::vector<std::vector<MotionBlock>> blocks;
  for (const auto& flight : flights) blocks.push_back(blocksOf(flight));
  double fleet_closest = kInfinity;
  for (std::size_t i = 0; i < flights.size(); ++i) {
    for (std::size_t j = i + 1; j < flights.size(); ++j) {
      ClosestApproach pair = closestOfPair(flights[i], blocks[i], flights[j], blocks[j], vertical_m,
                                           separation_m, fleet_closest);
      pair.a = static_cast<int>(i);
      pair.b = static_cast<int>(j);
      if (pair.distance_m < separation_m) check.conflicts.push_back(pair);
      if (pair.distance_m < check.closest.distance_m) check.closest = pair;
    }
  }
  return check;
}

const Motion* motionAt(const std::vector<Motion>& flight, double time_s) {
  for (const Motion& m : flight) {
    if (time_s < m.t0) return nullptr;
    if (time_s <= m.t1) return &m;
  }
  return nullptr;
}

double closestAt(const std::vector<std::vector<Motion>>& flights, double time_s,
                 double vertical_m) {
  std::vector<const Motion*> now;
  for (const auto& flight : flights)
    if (const Motion* m = motionAt(flight, time_s)) now.push_back(m);
  double closest = kInfinity;
  for (std::size_t i = 0; i < now.size(); ++i) {
    for (std::size_t j = i + 1; j < now.size(); ++j) {
      const double gap =
          std::max(now[i]->z_low, now[j]->z_low) - std::min(now[i]->z_high, now[j]->z_high);
      if (gap < vertical_m)
        closest = std::min(closest, distance(now[i]->at(time_s), now[j]->at(time_s)));
    }
  }
  return closest;
}

std::vector<std::vector<Motion>> motionsOfAll(const std::vector<TimedRoute>& routes,
                                              const Scenario& scenario) {
  std::vector<std::vector<Motion>> flights;
  for (const TimedRoute& r : routes) flights.push_back(motionsOf(r, scenario));
  return flights;
}

ClosestApproach closestApproach(const std::vector<TimedRoute>& routes, const Scenario& scenario) {
  return checkSeparation(motionsOfAll(routes, scenario), scenario.fleet.separation_m,
                         scenario.fleet.vertical_separation_m)
      .closest;
}

std::vector<ClosestApproach> conflicts(const std::vector<TimedRoute>& routes,
                                       const Scenario& scenario) {
  return checkSeparation(motionsOfAll(routes, scenario), scenario.fleet.separation_m,
                         scenario.fleet.vertical_separation_m)
      .conflicts;
}

}  // namespace skyroute
