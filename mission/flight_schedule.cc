#include "mission/flight_schedule.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace skyroute {
namespace {

// Where the UAV is and when, as the motions are strung together.
class Flight {
 public:
  Flight(Point at, double height_m, double t_s, double climb_mps, double descent_mps)
      : at_(at), height_m_(height_m), t_s_(t_s), climb_mps_(climb_mps), descent_mps_(descent_mps) {}

  void flyTo(Point to, double height_m, double ground_mps) {
    const double horizontal_s = distance(at_, to) / ground_mps;
    const double dz = height_m - height_m_;
    const double vertical_s = dz >= 0.0 ? dz / climb_mps_ : -dz / descent_mps_;
    add(to, height_m, std::max(horizontal_s, vertical_s));
  }
  void hold(double seconds) {
    if (seconds > 0.0) add(at_, height_m_, seconds);
  }
  double heightM() const { return height_m_; }
  std::vector<Motion> motions;

 private:
  void add(Point to, double height_m, double seconds) {
    motions.push_back({at_, to, t_s_, t_s_ + seconds, std::min(height_m_, height_m),
                       std::max(height_m_, height_m)});
    at_ = to, height_m_ = height_m, t_s_ += seconds;
  }
  Point at_;
  double height_m_, t_s_;
  const double climb_mps_, descent_mps_;
};

}  // namespace

std::vector<Motion> flownInTime(const FlightPlan& plan, const MapProjection& projection,
                                const Scenario& scenario) {
  if (!plan.untimed.empty())
    throw InputError(plan.source + ": " + plan.untimed + ": its schedule is not known");
  const double ground = plan.home_amsl_m.value_or(0.0);
  const double cruise = plan.cruise_speed_mps.value_or(scenario.speed_mps);
  const Point take_off = projection.toMap(plan.points.front());
  Flight flight(take_off, ground, plan.departure_s,
                plan.climb_mps.value_or(scenario.vehicle.climb_mps),
                plan.descent_mps.value_or(scenario.vehicle.descent_mps));
  double altitude = scenario.altitude_m;
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    if (!std::isnan(plan.altitudes_m[i])) altitude = plan.altitudes_m[i];
    const double speed = std::isnan(plan.speed_mps[i]) ? cruise : plan.speed_mps[i];
    flight.flyTo(projection.toMap(plan.points[i]), ground + altitude, speed);
    flight.hold(plan.hold_s[i]);
  }
  if (plan.return_to) {
    const double speed = std::isnan(plan.speed_mps.back()) ? cruise : plan.speed_mps.back();
    flight.flyTo(projection.toMap(*plan.return_to), flight.heightM(), speed);
  }
  const Motion& last = flight.motions.back();
  flight.flyTo(last.to, ground, cruise);  // lands where it is
  if (flight.motions.back().t1 == flight.motions.back().t0) flight.motions.pop_back();
  return flight.motions;
}

}  // namespace skyroute
