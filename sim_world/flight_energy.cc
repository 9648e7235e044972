#include "sim_world/flight_energy.h"

#include <cmath>
#include <cstdlib>

namespace skyroute {

FlightEnergy::FlightEnergy(const Scenario& scenario)
    : cell_size_m_(scenario.grid.cellSize()), altitudes_m_(scenario.altitudes_m) {
  const VehicleSpec& v = scenario.vehicle;
  const RotaryWingPower power(v);
  const double hover_w = power.power(0.0);
  hover_w_ = hover_w;
  level_j_per_m_ = power.energyPerMetre(scenario.speed_mps);
  climb_j_per_m_ = (hover_w + v.weight_n * v.climb_mps) / v.climb_mps;
  descent_j_per_m_ = hover_w / v.descent_mps;
  stop_j_ = hover_w * v.turn_hover_s;
  acceleration_j_ = 0.5 * (v.weight_n / kStandardGravity) * scenario.speed_mps * scenario.speed_mps;
  if (v.battery_wh) usable_j_ = *v.battery_wh * kJoulesPerWh * (1.0 - v.battery_reserve);
}

void FlightEnergy::startLeg(PathEnergy& e, bool flown, bool same_direction, bool level) const {
  if (same_direction) return;
  if (flown) {
    ++e.stops;
    e.joules += stop_j_;
  }
  if (level) {
    ++e.accelerations;
    e.joules += acceleration_j_;
  }
}

PathEnergy FlightEnergy::ofPath(const std::vector<Cell>& path) const {
  PathEnergy e;
  // The direction of the last flown step: (dx, dy, dz), dz = 0 for level flight.
  int last_dx = 0, last_dy = 0, last_dz = 0;
  bool flown = false;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Cell a = path[i - 1], b = path[i];
    const int dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z;
    if (dx == 0 && dy == 0 && dz == 0) continue;
    const bool same_direction = flown && dx == last_dx && dy == last_dy && dz == last_dz;
    startLeg(e, flown, same_direction, dz == 0);
    if (dz == 0) {
      const double length_m = (dx != 0 && dy != 0 ? kSqrt2 : 1.0) * cell_size_m_;
      e.length_m += length_m;
      e.joules += levelJoules(length_m);
    } else {
      const double height_m = std::abs(altitudes_m_[static_cast<std::size_t>(b.z)] -
                                       altitudes_m_[static_cast<std::size_t>(a.z)]);
      e.length_m += height_m;
      e.joules += dz > 0 ? climbJoules(height_m) : descentJoules(height_m);
    }
    last_dx = dx, last_dy = dy, last_dz = dz;
    flown = true;
  }
  return e;
}

PathEnergy FlightEnergy::ofPolyline(const std::vector<Point>& vertices) const {
  PathEnergy e;
  double last_ux = 0.0, last_uy = 0.0;  // the unit heading of the last flown leg
  bool flown = false;
  for (std::size_t i = 1; i < vertices.size(); ++i) {
    const double dx = vertices[i].x - vertices[i - 1].x, dy = vertices[i].y - vertices[i - 1].y;
    const double length_m = std::hypot(dx, dy);
    if (length_m == 0.0) continue;
    const double ux = dx / length_m, uy = dy / length_m;
    // Within a millionth of a radian the heading is the same: waypoints projected to
    // the earth and back keep a straight run straight.
    const bool same_heading = flown && ux * last_ux + uy * last_uy > 1.0 - 5e-13;
    startLeg(e, flown, same_heading, true);
    e.length_m += length_m;
    e.joules += levelJoules(length_m);
    last_ux = ux, last_uy = uy;
    flown = true;
  }
  return e;
}

}  // namespace skyroute
