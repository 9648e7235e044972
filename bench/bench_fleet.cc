// The fleet planners at scale: a fleet drawn by fleet.generate (seed 1, trips of at
// least a quarter of the map's side) on the city-scale maps of issue 13 (city_scale_maps.h,
// 100 m separation), planned independently and prioritised, and with --interference
// interference-aware too (fleet_interference: the network map, then best responses from
// the prioritised plan); per configuration the wall time, the A* expansions, the peak
// resident memory of the process and the check that the plans have no pair closer than
// the separation, and how many UAVs were searched weighted past their exact budget. One
// configuration per process, so that the peak memory is its own.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "bench/city_scale_maps.h"
#include "cellular_channel/channel_model.h"
#include "common/error.h"
#include "planner/fleet_interference.h"
#include "planner/fleet_network.h"
#include "planner/fleet_planner.h"
#include "planner/resumable_values.h"

namespace {

using skyroute::bench::Clock;
using skyroute::bench::secondsSince;

std::string secondsText(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", seconds);
  return text;
}

double peakMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // KiB on Linux
}

// The interference-aware row: the network map's time, the planner's (the prioritised plan
// it starts from included), its rounds, and the mean rise over thermal against the
// independent plan's.
int interferenceRow(const skyroute::Scenario& scenario, const skyroute::RadioMap& radio,
                    const skyroute::FleetPlan& independent, const std::string& map, int uavs,
                    bool header) {
  auto start = Clock::now();
  const auto model = skyroute::makeChannelModel(scenario);
  const skyroute::NetworkMap network = skyroute::buildNetworkMap(scenario, *model);
  const double network_s = secondsSince(start);
  start = Clock::now();
  const skyroute::FleetPlan plan = skyroute::planFleetInterference(scenario, radio, network);
  const double plan_s = secondsSince(start);
  const std::size_t clear = skyroute::conflicts(plan.routes, scenario).size();
  const double rise = skyroute::networkOver(scenario, network, plan.routes).mean_rise_db;
  const double rise_independent =
      skyroute::networkOver(scenario, network, independent.routes).mean_rise_db;
  std::string rounds;
  for (const skyroute::FleetPlan::Round& r : plan.rounds)
    rounds += (rounds.empty() ? "" : ", ") + std::to_string(r.changed);
  if (header) {
    std::printf(
        "| map | cells | UAVs | network map | interference-aware | routes changed per round | "
        "A* expansions | peak memory | mean rise over thermal: independent / "
        "interference-aware | pairs in conflict |\n|---|---|---|---|---|---|---|---|---|---|\n");
  }
  std::printf("| %s | %d | %d | %.2f s | %.2f s | %s | %lld | %.0f MB | %.3f / %.3f dB | %zu |\n",
              map.c_str(), scenario.grid.cellCount(), uavs, network_s, plan_s, rounds.c_str(),
              plan.expansions, peakMegabytes(), rise_independent, rise, clear);
  return clear == 0 ? 0 : 1;
}

// The UAVs searched weighted past their exact budget (planner/space_time_search.h), and
// what the weight cost them: each route's cost against its own optimum (minus the exact
// value of its take-off, which no route beats), both without the goal's reward as the
// bound has them: the mean and the worst ratio.
std::string weightedText(const skyroute::Scenario& scenario, const skyroute::RadioMap& radio,
                         const skyroute::FleetPlan& plan) {
  const std::vector<skyroute::Mission>& missions = scenario.fleet.missions;
  skyroute::GridWorld world(skyroute::missionScenario(scenario, missions.front()), radio);
  skyroute::ResumableValues values(world);
  const double goal = scenario.rewards.goal;
  int weighted = 0;
  double summed = 0.0, worst = 1.0;
  for (std::size_t i = 0; i < plan.routes.size(); ++i) {
    if (plan.routes[i].search_weight == 1.0) continue;
    skyroute::aimWorld(world, missions[i]);
    if (!values.aim()) continue;
    const double own = -values.value(world.startCell());
    const double ratio = (plan.routes[i].cost + goal) / (own + goal);
    ++weighted;
    summed += ratio;
    worst = std::max(worst, ratio);
  }
  if (weighted == 0) return "0";
  char text[96];
  std::snprintf(text, sizeof text, "%d (cost x %.3f on average, worst x %.3f)", weighted,
                summed / weighted, worst);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fleet planning time and memory against fleet size and map size"};
  std::string map = "20000:100";
  int uavs = 100;
  bool header = false, interference = false, skip_independent = false;
  app.add_option("--map", map, "The map as SIDE_M:CELL_M (20000:100: 40,000 cells)")
      ->capture_default_str();
  app.add_option("--uavs", uavs, "UAVs in the fleet")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_flag("--header", header, "Print the table's header first");
  auto* with_interference =
      app.add_flag("--interference", interference,
                   "Plan interference-aware too (its own table: --header prints that one's)");
  app.add_flag("--skip-independent", skip_independent,
               "Leave out the independent plan (its time and conflicts print as -): on the "
               "biggest fleets it takes longer than the prioritised one")
      ->excludes(with_interference);
  CLI11_PARSE(app, argc, argv);
  const skyroute::Scenario scenario =
      skyroute::parseScenario(skyroute::bench::fleetScenario(map, uavs), "fleet.yaml");
  const auto model = skyroute::makeChannelModel(scenario);
  auto start = Clock::now();
  const skyroute::RadioMap radio = skyroute::buildRadioMap(scenario, *model);
  const double radio_s = secondsSince(start);
  start = Clock::now();
  const skyroute::FleetPlan independent =
      skip_independent ? skyroute::FleetPlan{} : skyroute::planFleetIndependent(scenario, radio);
  const double independent_s = secondsSince(start);
  const std::string independent_time = skip_independent ? "-" : secondsText(independent_s);
  start = Clock::now();
  skyroute::FleetPlan prioritised;
  try {
    prioritised = skyroute::planFleetPrioritised(scenario, radio);
  } catch (const skyroute::InputError& e) {  // a UAV with no clear route: the row says so
    std::printf("| %s | %d | %d | %.2f s | %s | failed after %.2f s: %s |\n", map.c_str(),
                scenario.grid.cellCount(), uavs, radio_s, independent_time.c_str(),
                secondsSince(start), e.what());
    return 1;
  }
  const double prioritised_s = secondsSince(start);
  const std::size_t clear = skyroute::conflicts(prioritised.routes, scenario).size();
  const std::string crossing =
      skip_independent ? "-"
                       : std::to_string(skyroute::conflicts(independent.routes, scenario).size());
  if (interference) return interferenceRow(scenario, radio, independent, map, uavs, header);
  if (header) {
    std::printf(
        "| map | cells | UAVs | radio map | independent | prioritised | per UAV | A* "
        "expansions | searched weighted | peak memory | pairs in conflict: independent / "
        "prioritised |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  }
  const std::string weighted = weightedText(scenario, radio, prioritised);
  std::printf(
      "| %s | %d | %d | %.2f s | %s | %.2f s | %.1f ms | %lld | %s | %.0f MB | %s / %zu |\n",
      map.c_str(), scenario.grid.cellCount(), uavs, radio_s, independent_time.c_str(),
      prioritised_s, 1000.0 * prioritised_s / uavs, prioritised.expansions, weighted.c_str(),
      peakMegabytes(), crossing.c_str(), clear);
  return clear == 0 ? 0 : 1;
}
