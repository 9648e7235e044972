// Conversions between a fleet's plain data (the timed routes, the shared network's
// instants) and the fleet topics (idl/skyroute_fleet.idl). Decoding checks every size,
// index and number and throws BadMessage, so a malformed sample is counted and dropped.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/timed_route.h"
#include "idl/skyroute_fleet.h"
#include "transport/messages.h"

namespace skyroute {

// What the world processes fly: every UAV's route and the flight's time grid.
struct FleetFlight {
  std::string planner;
  double sample_s = 1.0;
  std::uint32_t samples = 0;  // k = 0 .. samples - 1, at k x sample_s
  std::vector<TimedRoute> routes;
};

// The longest flight a plan may announce, and the most UAVs: a bound for a bad sample,
// far above any scenario's (a day at 1 ms samples; the scale benchmarks' 1,000 UAVs).
inline constexpr std::uint32_t kMaxFleetSamples = 100'000'000;
inline constexpr std::size_t kMaxFleetUavs = 100'000;

msg::FleetPlan toMsg(const std::string& run_id, const FleetFlight& flight);
// Checks the cells against `grid` (its columns, rows and layers).
FleetFlight fromMsg(const msg::FleetPlan& m, const Grid& grid, int layers);

// One UAV at one sample (state -1: not in the air).
struct FleetUavState {
  std::int32_t uav = 0;
  std::uint32_t tick = 0;
  std::int32_t state = -1;
};
msg::FleetState toMsg(const std::string& run_id, const FleetUavState& s);
// Checks the UAV against `uavs` and the state against `states`.
FleetUavState fromMsg(const msg::FleetState& m, std::size_t uavs, std::size_t states);

// World process `world`'s states of sample `tick` are out: `changed` of them (UAV u flies
// in world u mod K; a state is sent only at the samples where it changes).
struct FleetStatesSent {
  std::int32_t world = 0;
  std::uint32_t tick = 0;
  std::uint32_t changed = 0;
};
msg::FleetStatesSent toMsg(const std::string& run_id, const FleetStatesSent& s);
// Checks the world against `worlds` and the count against that world's share of `uavs`.
FleetStatesSent fromMsg(const msg::FleetStatesSent& m, std::size_t worlds, std::size_t uavs);
// The UAVs of world process `world` among `worlds`: u = world, world + worlds, ...
std::size_t uavsOfWorld(std::size_t world, std::size_t worlds, std::size_t uavs);

// What the network gives one airborne UAV at one sample.
struct FleetUavLink {
  std::int32_t uav = 0;
  std::uint32_t tick = 0;
  std::int32_t serving_site = 0;
  double sinr_db = 0.0;
  double share = 0.0;
  double rate_kbps = 0.0;
  bool outage = false;
  double rb_power_dbm = 0.0;
};
msg::FleetLink toMsg(const std::string& run_id, const FleetUavLink& link);
FleetUavLink fromMsg(const msg::FleetLink& m, std::size_t uavs, std::size_t sites);

// The sites at one sample.
struct FleetSiteSample {
  std::uint32_t tick = 0;
  std::vector<double> load;
  std::vector<double> rise_db;
};
msg::FleetSites toMsg(const std::string& run_id, const FleetSiteSample& sites);
FleetSiteSample fromMsg(const msg::FleetSites& m, std::size_t sites);

}  // namespace skyroute
