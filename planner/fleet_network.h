// A fleet's routes through the network they share (cellular_channel/shared_network.h),
// on the time grid of fleet.network.sample_s: at each sample every airborne UAV is over
// the centre of one state (its take-off's while it climbs, its destination's while it
// descends, during a move the state it is nearer to in time), and the instant of the
// shared network there is evaluated. What the fleet table, summary.json and the figures
// report of the network, and what the interference-aware planner prices.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "cellular_channel/shared_network.h"
#include "planner/fleet_separation.h"
#include "planner/space_time_search.h"

namespace skyroute {

// The state the UAV of `route` is over at `time_s`, or -1 when it is not in the air.
int stateAt(const TimedRoute& route, const Scenario& scenario, double time_s);
// The state a motion step is over at `time_s` within [step.t0, t1).
int stateDuring(const MotionStep& step, double t1, double time_s);

// The first sample at or after `time_s`: samples are k x sample_s.
long long firstSampleAt(double time_s, double sample_s);

struct UavNetworkStats {
  double airborne_s = 0.0;
  double outage_s = 0.0;        // C2 rate below demand
  double mean_rate_kbps = 0.0;  // over its airborne samples
  double mean_sinr_db = 0.0;
  double worst_sinr_db = 0.0;
};

struct FleetNetworkTimeline {
  double sample_s = 1.0;
  std::vector<double> times_s;
  std::vector<std::vector<double>> site_load;  // [sample][site]
  std::vector<std::vector<double>> rise_db;    // [sample][site]
  std::vector<UavNetworkStats> uavs;           // in route order
  double worst_rise_db = 0.0;                  // over sites and samples
  double mean_rise_db = 0.0;
  std::vector<double> site_mean_rise_db, site_worst_rise_db;
};

FleetNetworkTimeline networkOver(const Scenario& scenario, const NetworkMap& map,
                                 const std::vector<TimedRoute>& routes);
// When the last of the routes lands (or ends, not arrived); 0 for none.
double flightEnd(const Scenario& scenario, const std::vector<TimedRoute>& routes);
// The samples k = 0, 1, ... while k x sample_s < end_s.
std::uint32_t flightSamples(double sample_s, double end_s);

// A timeline built sample by sample: networkOver's, and the fleet launcher's from the
// channel process's samples (launcher/fleet_launch.h), so both give the same bits.
class NetworkTimelineBuilder {
 public:
  NetworkTimelineBuilder(double sample_s, std::size_t uavs);
  // The instant at `time_s`; its per-UAV entries are of the UAVs `who`, in order. Reads
  // its site_load, rise_db, outage, rate_kbps and sinr_db.
  void add(double time_s, const std::vector<int>& who, const NetworkInstant& n);
  FleetNetworkTimeline finish(int sites) &&;

 private:
  FleetNetworkTimeline t_;
};
// The same for `uavs` flights of any shape: `stateOf(u, t)` is the state UAV u is over at
// t (-1: not in the air, or off the map), sampled from 0 while t < `end_s`.
FleetNetworkTimeline networkOver(const NetworkMap& map, double sample_s, double end_s,
                                 std::size_t uavs,
                                 const std::function<int(std::size_t, double)>& stateOf);

// The states of the routes other than `skip` (-1: none) in the air at `time_s`.
std::vector<int> airborneStates(const std::vector<TimedRoute>& routes, const Scenario& scenario,
                                double time_s, int skip = -1);

}  // namespace skyroute
