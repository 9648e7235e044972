// The fleet table of a fleet scenario's plans (planner/fleet_planner.h): a row per UAV
// and planner (departure from the ground, landing, length, cost, its cost over its own optimum,
// each UAV's lower bound), and per planner the fleet's totals (summed cost, makespan,
// the closest approach, the pairs closer than the separation, the proven lower bound), for the
// terminal and fleet.md, fleet.csv, summary.json; the routes in time as fleet_routes.csv
// (algorithm,id,step,x,y,layer,x_m,y_m,time_s).
#pragma once

#include <string>
#include <vector>

#include "cellular_channel/shared_network.h"
#include "common/scenario.h"
#include "planner/fleet_network.h"
#include "planner/fleet_planner.h"

namespace skyroute {

struct FleetRow {
  std::string algorithm, id;
  double departure_s = 0.0, arrival_s = 0.0, length_km = 0.0;
  double cost = 0.0, own_optimum_cost = 0.0;
  int waits = 0;
  bool arrived = false;
  double search_weight = 1.0;  // TimedRoute::search_weight: 1 where searched exactly
  double energy_kj = 0.0;      // propulsion, take-off climb, hovers and landing included
  UavNetworkStats network;     // under the shared network, the others in the air too
};

struct FleetTotals {
  std::string algorithm;
  double summed_cost = 0.0, makespan_s = 0.0, summed_length_km = 0.0;
  // The best proven lower bound on the fleet's optimum: the UAVs' own optima summed, or
  // conflict-based search's; and how the search ended ("proven optimal", "stopped at ...").
  double lower_bound = 0.0;
  std::string search;
  ClosestApproach closest;
  std::vector<ClosestApproach> conflicts;
  // The shared network (planner/fleet_network.h): summed energy, the UAVs' outage, their
  // mean C2 rate over the time in the air, the ground sites' uplink rise over thermal.
  double summed_energy_kj = 0.0, worst_outage_s = 0.0, summed_outage_s = 0.0;
  double mean_rate_kbps = 0.0, mean_rise_db = 0.0, worst_rise_db = 0.0;
  std::vector<FleetPlan::Round> rounds;  // fleet_interference's best responses
};

struct FleetTable {
  std::vector<FleetRow> rows;
  std::vector<FleetTotals> totals;
  std::vector<std::string> ids;  // mission ids, for the pairs' names
  double separation_m = 0.0;
};

// `plans` of one scenario, and the independent plan as every UAV's own optimum; each
// plan's network over time in `networks` (in the plans' order).
FleetTable fleetTable(const Scenario& scenario, const std::vector<FleetPlan>& plans,
                      const FleetPlan& independent,
                      const std::vector<FleetNetworkTimeline>& networks);

std::string fleetMarkdown(const FleetTable& table, const std::string& scenario_name);
std::string fleetCsv(const FleetTable& table);
// summary.json: per planner its totals (with the closest approach and every conflicting
// pair by name) and its UAVs' rows.
std::string fleetJson(const FleetTable& table, const std::string& scenario_name);
std::string fleetRoutesCsv(const Scenario& scenario, const std::vector<FleetPlan>& plans);

}  // namespace skyroute
