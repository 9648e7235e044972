#include "results/fleet_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <nlohmann/json.hpp>

#include "common/number_text.h"
#include "planner/fleet_interference.h"
#include "sim_world/flight_energy.h"

namespace skyroute {
namespace {

std::string fixed(double value, int digits) {
  if (!std::isfinite(value)) return "-";
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

double lengthKm(const Scenario& s, const TimedRoute& r) {
  double metres = 0.0;
  for (std::size_t i = 1; i < r.steps.size(); ++i)
    metres += distance(s.grid.center(r.steps[i - 1].cell), s.grid.center(r.steps[i].cell));
  return metres / 1000.0;
}

int waitsOf(const TimedRoute& r) {
  int waits = 0;
  for (std::size_t i = 1; i < r.steps.size(); ++i) waits += r.steps[i].cell == r.steps[i - 1].cell;
  return waits;
}

// Where a prioritised plan's UAVs went on weighted past their exact budget, how many and
// the bound (planner/space_time_search.h); "" when every route was searched exactly.
std::string weightedNote(const std::vector<TimedRoute>& routes) {
  int weighted = 0;
  double weight = 1.0;
  for (const TimedRoute& r : routes) {
    weighted += r.search_weight > 1.0;
    weight = std::max(weight, r.search_weight);
  }
  if (weighted == 0) return "";
  return std::to_string(weighted) + " of " + std::to_string(routes.size()) +
         " UAVs searched weighted past their exact budget: each within " + fixed(weight, 2) +
         " of its cheapest clear route";
}

// Level flight along the cells, the hovers, the climb from the ground and the descent.
double energyKj(const Scenario& s, const TimedRoute& r) {
  if (r.steps.empty()) return 0.0;
  const FlightEnergy energy(s);
  std::vector<Cell> path;
  double hover_s = 0.0;
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    path.push_back(r.steps[i].cell);
    if (i > 0 && r.steps[i].cell == r.steps[i - 1].cell)
      hover_s += r.steps[i].time_s - r.steps[i - 1].time_s;
  }
  const auto height = [&](const Cell& c) { return s.altitudes_m[static_cast<std::size_t>(c.z)]; };
  double joules = energy.ofPath(path).joules + energy.hoverJoules(hover_s) +
                  energy.climbJoules(height(r.steps.front().cell));
  if (r.arrived) joules += energy.descentJoules(height(r.steps.back().cell));
  return joules / 1000.0;
}

void addNetwork(FleetTotals& totals, const FleetNetworkTimeline& network) {
  totals.mean_rise_db = network.mean_rise_db;
  totals.worst_rise_db = network.worst_rise_db;
  double rate_s = 0.0, airborne_s = 0.0;
  for (const UavNetworkStats& u : network.uavs) {
    totals.worst_outage_s = std::max(totals.worst_outage_s, u.outage_s);
    totals.summed_outage_s += u.outage_s;
    rate_s += u.mean_rate_kbps * u.airborne_s;
    airborne_s += u.airborne_s;
  }
  totals.mean_rate_kbps = airborne_s > 0.0 ? rate_s / airborne_s : 0.0;
}

std::string pairName(const FleetTable& t, const ClosestApproach& c) {
  return t.ids[static_cast<std::size_t>(c.a)] + "-" + t.ids[static_cast<std::size_t>(c.b)];
}

}  // namespace

FleetTable fleetTable(const Scenario& scenario, const std::vector<FleetPlan>& plans,
                      const FleetPlan& independent,
                      const std::vector<FleetNetworkTimeline>& networks) {
  FleetTable table;
  table.separation_m = scenario.fleet.separation_m;
  for (const Mission& m : scenario.fleet.missions) table.ids.push_back(m.id);
  for (std::size_t p = 0; p < plans.size(); ++p) {
    const FleetPlan& plan = plans[p];
    FleetTotals totals;
    totals.algorithm = plan.algorithm;
    totals.rounds = plan.rounds;
    double first = std::numeric_limits<double>::infinity(), last = 0.0;
    for (std::size_t i = 0; i < plan.routes.size(); ++i) {
      const TimedRoute& r = plan.routes[i];
      FleetRow row;
      row.algorithm = plan.algorithm;
      row.id = r.id;
      row.arrived = r.arrived;
      row.departure_s = r.departure_s;
      row.arrival_s =
          !r.arrived ? 0.0 : landingMotion(scenario, r.steps.back().cell, r.steps.back().time_s).t1;
      row.length_km = lengthKm(scenario, r);
      row.cost = r.cost;
      row.own_optimum_cost = independent.routes[i].cost;
      row.waits = waitsOf(r);
      row.search_weight = r.search_weight;
      row.energy_kj = energyKj(scenario, r);
      row.network = networks[p].uavs[i];
      totals.summed_energy_kj += row.energy_kj;
      totals.summed_cost += r.cost;
      totals.summed_length_km += row.length_km;
      first = std::min(first, row.departure_s);
      last = std::max(last, row.arrival_s);
      table.rows.push_back(row);
    }
    totals.makespan_s = plan.routes.empty() ? 0.0 : last - first;
    for (const TimedRoute& r : independent.routes) totals.lower_bound += r.cost;
    if (plan.algorithm == kFleetCbsName) {
      totals.lower_bound = std::max(totals.lower_bound, plan.lower_bound);
      // A stopped search's note names its nodes already.
      totals.search = plan.proven_optimal
                          ? plan.note + ", " + std::to_string(plan.search_nodes) + " nodes"
                          : plan.note;
    }
    totals.closest = closestApproach(plan.routes, scenario);
    totals.conflicts = conflicts(plan.routes, scenario);
    // The best responses' notes: planned (fleet_interference) or learned (fleet_learned).
    if (plan.algorithm != kFleetCbsName && !plan.note.empty()) totals.search = plan.note;
    if (plan.algorithm == kFleetPrioritisedName) totals.search = weightedNote(plan.routes);
    addNetwork(totals, networks[p]);
    table.totals.push_back(totals);
  }
  return table;
}

std::string fleetMarkdown(const FleetTable& t, const std::string& scenario_name) {
  std::string md = "# Fleet plans: " + scenario_name + "\n\n";
  md +=
      "| planner | UAV | departs s | arrives s | length km | waits | cost | own optimum | over it "
      "| energy kJ | outage s | C2 kbps |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const FleetRow& r : t.rows) {
    md += "| " + r.algorithm + " | " + r.id + " | " + fixed(r.departure_s, 1) + " | " +
          (r.arrived ? fixed(r.arrival_s, 1) : "not arrived") + " | " + fixed(r.length_km, 2) +
          " | " + std::to_string(r.waits) + " | " + fixed(r.cost, 2) + " | " +
          fixed(r.own_optimum_cost, 2) + " | " + fixed(r.cost - r.own_optimum_cost, 2) + " | " +
          fixed(r.energy_kj, 1) + " | " + fixed(r.network.outage_s, 1) + " | " +
          fixed(r.network.mean_rate_kbps, 1) + " |\n";
  }
  md +=
      "\n| planner | summed cost | lower bound | summed length km | makespan s | closest approach "
      "m | pairs closer than " +
      fixed(t.separation_m, 0) + " m | search |\n|---|---|---|---|---|---|---|---|\n";
  for (const FleetTotals& f : t.totals) {
    std::string pairs;
    for (const ClosestApproach& c : f.conflicts)
      pairs += (pairs.empty() ? "" : ", ") + pairName(t, c) + " at " + fixed(c.time_s, 1) + " s";
    const std::string closest =
        f.closest.a < 0 ? "-"
                        : fixed(f.closest.distance_m, 1) + " (" + pairName(t, f.closest) + ")";
    md += "| " + f.algorithm + " | " + fixed(f.summed_cost, 2) + " | " + fixed(f.lower_bound, 2) +
          " | " + fixed(f.summed_length_km, 2) + " | " + fixed(f.makespan_s, 1) + " | " + closest +
          " | " + std::to_string(f.conflicts.size()) + (pairs.empty() ? "" : ": " + pairs) + " | " +
          (f.search.empty() ? "-" : f.search) + " |\n";
  }
  md +=
      "\n| planner | summed energy kJ | UAV outage s, worst | summed | mean C2 kbps | ground "
      "sites' uplink rise over thermal dB, mean | worst | best-response rounds |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const FleetTotals& f : t.totals) {
    std::string rounds;
    for (const FleetPlan::Round& r : f.rounds)
      rounds += (rounds.empty() ? "" : ", ") + std::to_string(r.changed) + " changed";
    md += "| " + f.algorithm + " | " + fixed(f.summed_energy_kj, 1) + " | " +
          fixed(f.worst_outage_s, 1) + " | " + fixed(f.summed_outage_s, 1) + " | " +
          fixed(f.mean_rate_kbps, 1) + " | " + fixed(f.mean_rise_db, 3) + " | " +
          fixed(f.worst_rise_db, 3) + " | " + (rounds.empty() ? "-" : rounds) + " |\n";
  }
  return md;
}

std::string fleetCsv(const FleetTable& t) {
  std::string csv =
      "algorithm,id,departure_s,arrival_s,arrived,length_km,waits,cost,own_optimum_cost,"
      "energy_kj,airborne_s,outage_s,mean_rate_kbps,mean_sinr_db\n";
  for (const FleetRow& r : t.rows) {
    csv += r.algorithm + "," + r.id + "," + exactNumber(r.departure_s) + "," +
           exactNumber(r.arrival_s) + "," + (r.arrived ? "1" : "0") + "," +
           exactNumber(r.length_km) + "," + std::to_string(r.waits) + "," + exactNumber(r.cost) +
           "," + exactNumber(r.own_optimum_cost) + "," + exactNumber(r.energy_kj) + "," +
           exactNumber(r.network.airborne_s) + "," + exactNumber(r.network.outage_s) + "," +
           exactNumber(r.network.mean_rate_kbps) + "," + exactNumber(r.network.mean_sinr_db) + "\n";
  }
  return csv;
}

std::string fleetJson(const FleetTable& t, const std::string& scenario_name) {
  using Json = nlohmann::ordered_json;
  const auto approach = [&](const ClosestApproach& c) {
    if (c.a < 0) return Json(nullptr);
    return Json{{"a", t.ids[static_cast<std::size_t>(c.a)]},
                {"b", t.ids[static_cast<std::size_t>(c.b)]},
                {"distance_m", c.distance_m},
                {"time_s", c.time_s}};
  };
  Json planners = Json::object();
  for (const FleetTotals& f : t.totals) {
    Json pairs = Json::array(), uavs = Json::array(), rounds = Json::array();
    for (const FleetPlan::Round& r : f.rounds)
      rounds.push_back({{"changed", r.changed}, {"summed_price", r.summed_price}});
    for (const ClosestApproach& c : f.conflicts) pairs.push_back(approach(c));
    for (const FleetRow& r : t.rows) {
      if (r.algorithm != f.algorithm) continue;
      uavs.push_back({{"id", r.id},
                      {"departure_s", r.departure_s},
                      {"landing_s", r.arrived ? Json(r.arrival_s) : Json(nullptr)},
                      {"length_km", r.length_km},
                      {"waits", r.waits},
                      {"cost", r.cost},
                      {"search_weight", r.search_weight},
                      {"own_optimum_cost", r.own_optimum_cost},
                      {"energy_kj", r.energy_kj},
                      {"airborne_s", r.network.airborne_s},
                      {"outage_s", r.network.outage_s},
                      {"mean_rate_kbps", r.network.mean_rate_kbps},
                      {"mean_sinr_db", r.network.mean_sinr_db}});
    }
    planners[f.algorithm] = {{"summed_cost", f.summed_cost},
                             {"lower_bound", f.lower_bound},
                             {"summed_length_km", f.summed_length_km},
                             {"makespan_s", f.makespan_s},
                             {"closest_approach", approach(f.closest)},
                             {"conflicts", pairs},
                             {"search", f.search},
                             {"summed_energy_kj", f.summed_energy_kj},
                             {"worst_outage_s", f.worst_outage_s},
                             {"summed_outage_s", f.summed_outage_s},
                             {"mean_rate_kbps", f.mean_rate_kbps},
                             {"mean_rise_over_thermal_db", f.mean_rise_db},
                             {"worst_rise_over_thermal_db", f.worst_rise_db},
                             {"rounds", rounds},
                             {"uavs", uavs}};
  }
  return Json{{"scenario", scenario_name}, {"separation_m", t.separation_m}, {"planners", planners}}
             .dump(2) +
         "\n";
}

std::string fleetRoutesCsv(const Scenario& s, const std::vector<FleetPlan>& plans) {
  std::string csv = "algorithm,id,step,x,y,layer,x_m,y_m,time_s\n";
  for (const FleetPlan& plan : plans) {
    for (const TimedRoute& r : plan.routes) {
      for (std::size_t i = 0; i < r.steps.size(); ++i) {
        const Cell c = r.steps[i].cell;
        const Point p = s.grid.center(c);
        csv += plan.algorithm + "," + r.id + "," + std::to_string(i) + "," + std::to_string(c.x) +
               "," + std::to_string(c.y) + "," + std::to_string(c.z) + "," + exactNumber(p.x) +
               "," + exactNumber(p.y) + "," + exactNumber(r.steps[i].time_s) + "\n";
      }
    }
  }
  return csv;
}

}  // namespace skyroute
