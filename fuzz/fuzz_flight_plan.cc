// libFuzzer target: a mission made elsewhere (`skyroute evaluate`: QGroundControl plan,
// QGC WPL, GeoJSON; mission/flight_plan.h), read and, when it can be flown, placed on
// the map of scenarios/tower_list.yaml's size. Every input is read or refused with an
// InputError naming the item; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/error.h"
#include "mission/flight_plan.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const skyroute::MapProjection projection({2.9, 101.74}, 10000, 4000);
  try {
    const skyroute::FlightPlan plan = skyroute::parseFlightPlan(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz.plan");
    for (const skyroute::GeoPoint& p : plan.points) projection.toMap(p);
  } catch (const skyroute::InputError&) {
    // Refused with a message: as it should be.
  }
  return 0;
}
