// The exact optimum at city scale: square maps with a hexagonal layout of sites 1.2 km
// apart (the maps of issue 13's table, generated here), kings moves, the empirical model.
// For each map: the radio map, value iteration, and Dijkstra (planner/shortest_path.h),
// medians of --repetitions runs, and whether the two agree on the route.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/city_scale_maps.h"
#include "cellular_channel/channel_model.h"
#include "planner/optimal_planner.h"
#include "planner/shortest_path.h"

namespace {

using skyroute::bench::Clock;
using skyroute::bench::medianSeconds;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The exact optimum by value iteration and by Dijkstra on generated city-scale maps"};
  int repetitions = 3;
  std::vector<std::string> maps = {"10000:250", "20000:100", "40000:100"};
  app.add_option("--repetitions", repetitions, "Runs per measurement")->capture_default_str();
  app.add_option("--maps", maps, "Maps as SIDE_M:CELL_M (40000:50 is the 640,000-cell map)");
  std::string write_to;
  app.add_option("--write-scenario", write_to,
                 "Write the first map's scenario to this YAML file and stop (for skyroute train)");
  CLI11_PARSE(app, argc, argv);
  if (!write_to.empty()) {
    const std::string& m = maps.front();
    int sites = 0;
    std::ofstream(write_to) << skyroute::bench::hexagonalScenario(
        std::stod(m.substr(0, m.find(':'))), std::stod(m.substr(m.find(':') + 1)), 0.0, sites);
    std::printf("%s: %d sites\n", write_to.c_str(), sites);
    return 0;
  }
  std::printf(
      "| map | cells | sites | radio map | value iteration | Dijkstra | ratio | same route "
      "|\n|---|---|---|---|---|---|---|---|\n");
  for (const std::string& m : maps) {
    const double side = std::stod(m.substr(0, m.find(':'))),
                 cell = std::stod(m.substr(m.find(':') + 1));
    int sites = 0;
    const skyroute::Scenario scenario = skyroute::parseScenario(
        skyroute::bench::hexagonalScenario(side, cell, 0.0, sites), "hex.yaml");
    const auto model = skyroute::makeChannelModel(scenario);
    skyroute::RadioMap radio;
    const auto start = Clock::now();
    radio = skyroute::buildRadioMap(scenario, *model);
    const double radio_s = std::chrono::duration<double>(Clock::now() - start).count();
    const skyroute::GridWorld world(scenario, radio);
    skyroute::OptimalPlan iterated, shortest;
    const double vi_s =
        medianSeconds(repetitions, [&] { iterated = skyroute::solveOptimal(world, 1.0); });
    const double dijkstra_s =
        medianSeconds(repetitions, [&] { shortest = *skyroute::solveShortestPath(world, 1.0); });
    int cell_index = world.startCell();
    bool same = true;
    for (int step = 0; !world.isGoal(cell_index) && step < world.maxSteps(); ++step) {
      same = same && iterated.policy[static_cast<std::size_t>(cell_index)] ==
                         shortest.policy[static_cast<std::size_t>(cell_index)];
      cell_index =
          world.transition(cell_index, iterated.policy[static_cast<std::size_t>(cell_index)]).next;
    }
    std::printf(
        "| %.0f km, %.0f m cells | %d | %d | %.2f s | %.3f s (%d sweeps) | %.4f s | %.0f x | %s "
        "|\n",
        side / 1000.0, cell, scenario.grid.cellCount(), sites, radio_s, vi_s, iterated.sweeps,
        dijkstra_s, vi_s / dijkstra_s, same ? "yes" : "NO");
    std::fflush(stdout);
  }
  return 0;
}
