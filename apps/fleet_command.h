// `skyroute fleet SCENARIO --out DIR [--algo fleet_independent,fleet_prioritised,fleet_cbs]`: the
// fleet planners of a scenario's `fleet:` block (planner/fleet_planner.h), the fleet
// table (results/fleet_table.h) on the terminal and in DIR (fleet.md, fleet.csv,
// fleet_routes.csv, separation.png: results/fleet_figures.h), and each planner's
// routes.png and flight plans in DIR/<planner>/ (<id>.plan,
// <id>.waypoints, fleet.geojson, fleet.kml: mission/fleet_plans.h) when the scenario is
// placed on the earth.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

namespace CLI {
class App;
}

namespace skyroute {

struct FleetOptions {
  std::string scenario;
  std::string algorithms = "fleet_independent,fleet_prioritised";
  std::string out;
  std::string start_time;  // the fleet's time 0, ISO 8601 UTC
  long long cbs_max_nodes = 100'000;
  double cbs_time_limit_s = 60.0;
  // fleet_learned (fleet_learning/fleet_learning.h): every UAV's learner, its seed, and
  // the episodes of each turn (0: the scenario's learning.episodes).
  std::string learner = "qlearning";
  std::uint64_t learner_seed = 1;
  int episodes_per_turn = 0;
  // 0: every plan flown through the shared network in this process; K: by processes,
  // skyroute-channel and K skyroute-world (launcher/fleet_launch.h), the same bits.
  int worlds = 0;
  double timeout_s = 30.0;  // with worlds: the longest wait for a process
  bool record = false;      // with worlds: each flight recorded into OUT/<planner>/run.db
  bool quiet = false;
};

CLI::App* addFleetCommand(CLI::App& app, FleetOptions& options);

// 0; 2 for bad input (no fleet block, an unknown planner, a UAV with no clear route), 1
// when a file cannot be written.
int runFleetCommand(const FleetOptions& options, std::ostream& out, std::ostream& err);

}  // namespace skyroute
