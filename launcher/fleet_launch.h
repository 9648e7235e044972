// A fleet's plan flown by processes (`skyroute fleet --worlds K`, docs/fleet.md
// "Distributed"): starts skyroute-channel --fleet and K skyroute-world --fleet on a DDS
// domain of their own, publishes the plan on the fleet plan topic, supervises them as
// `launch` does (launcher/run_watch.h: exit statuses, leases, heartbeats, each process
// named) and gathers the channel's samples into the timeline the in-process flight
// gives (planner/fleet_network.h's networkOver), bit for bit.
#pragma once

#include <iosfwd>
#include <string>

#include "cellular_channel/shared_network.h"
#include "common/scenario.h"
#include "planner/fleet_network.h"
#include "planner/fleet_planner.h"

namespace skyroute {

struct FleetLaunchOptions {
  std::string scenario;         // the scenario YAML's path, as the processes read it
  int worlds = 1;               // world processes; UAV u flies in world u mod worlds
  std::string log_dir;          // the processes' logs; empty: a temporary folder
  double timeout_s = 30.0;      // longest wait for a peer
  double peer_timeout_s = 0.0;  // each participant's lease; 0: kDefaultPeerTimeout
  bool progress = false;        // a progress line on the terminal
  // The run file the flight is recorded into (skyroute-recorder, every topic of the
  // fleet); empty: not recorded. Its folder must exist.
  std::string record;
};

// UsageError unless 1 <= worlds <= uavs.
void checkFleetWorlds(int worlds, std::size_t uavs);

// Throws UsageError for a bad --worlds, RunFailed (already printed on `progress_out`) when
// a process fails.
FleetNetworkTimeline flyFleet(const FleetLaunchOptions& options, const Scenario& scenario,
                              const NetworkMap& map, const FleetPlan& plan,
                              std::ostream& progress_out);

}  // namespace skyroute
