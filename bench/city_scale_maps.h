// What the city-scale benchmarks share: the median of repeated timings, and the maps of
// issue 13's table: square maps with a hexagonal layout of sites 1.2 km
// apart, kings moves, the empirical model, start and goal in opposite corners. Far
// sites are summed in aggregate beyond `exact_within_m` (0: every site one by one). With
// `layers` > 1 the UAV flies in that many altitude layers 40 m apart from 40 m, taking
// off in the lowest, with kings_3d moves.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/scenario.h"

namespace skyroute::bench {

using Clock = std::chrono::steady_clock;

inline double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The median wall time of `repetitions` runs of body().
template <class Body>
double medianSeconds(int repetitions, Body body) {
  std::vector<double> seconds;
  for (int r = 0; r < repetitions; ++r) {
    const auto start = Clock::now();
    body();
    seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2];
}

// The median of `values` (the upper one of an even count); NaN for none.
inline double median(std::vector<double> values) {
  if (values.empty()) return NAN;
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

inline std::string hexagonalScenario(double side_m, double cell_m, double exact_within_m,
                                     int& sites, int layers = 1);

// A benchmark's map by name: "paper" (scenarios/paper.yaml as it is, from `source_dir`) or
// SIDE_M:CELL_M, the hexagonal map below with `learning` as its learning block; `sites`
// gets its site count. Throws UsageError for another name.
inline Scenario learningMap(const std::string& map, const std::string& learning,
                            const std::string& source_dir, int& sites) {
  if (map == "paper") {
    Scenario s = loadScenario(source_dir + "/scenarios/paper.yaml");
    sites = static_cast<int>(s.sites.size());
    return s;
  }
  const std::size_t colon = map.find(':');
  double side_m = 0.0, cell_m = 0.0;
  try {
    if (colon == std::string::npos) throw std::invalid_argument(map);
    side_m = std::stod(map.substr(0, colon));
    cell_m = std::stod(map.substr(colon + 1));
  } catch (const std::logic_error&) {
    throw UsageError("map '" + map + "': expected paper or SIDE_M:CELL_M");
  }
  const std::string yaml = hexagonalScenario(side_m, cell_m, 0.0, sites, 1);
  return parseScenario(yaml + "learning: " + learning + "\n", "hex.yaml");
}

inline std::string hexagonalScenario(double side_m, double cell_m, double exact_within_m,
                                     int& sites, int layers) {
  std::string yaml = "name: hex\narea: {width_m: " + std::to_string(side_m) +
                     ", height_m: " + std::to_string(side_m) +
                     ", cell_size_m: " + std::to_string(cell_m) + "}\nsites:\n";
  const double spacing = 1200.0, row_step = spacing * std::sqrt(3.0) / 2.0;
  sites = 0;
  for (int row = 0; row * row_step <= side_m; ++row) {
    for (double x = (row % 2) * spacing / 2.0; x <= side_m; x += spacing) {
      yaml += "  - {x_m: " + std::to_string(x) + ", y_m: " + std::to_string(row * row_step) + "}\n";
      ++sites;
    }
  }
  const int cells = static_cast<int>(std::lround(side_m / cell_m));
  yaml += "start: [0, 0]\ngoal: [" + std::to_string(cells - 1) + ", " + std::to_string(cells - 1) +
          "]\nactions: " + (layers > 1 ? "kings_3d" : "kings") +
          "\nepisode: {max_steps: " + std::to_string(8 * cells) + "}\n";
  if (layers > 1) {
    yaml += "flight: {altitudes_m: [";
    for (int layer = 0; layer < layers; ++layer) {
      yaml += (layer ? ", " : "") + std::to_string(40 * (layer + 1));
    }
    yaml += "]}\n";
  }
  if (exact_within_m > 0.0) {
    yaml += "channel: {interference: {exact_within_m: " + std::to_string(exact_within_m) + "}}\n";
  }
  return yaml;
}

// The fleet benchmarks' scenario: the hexagonal map SIDE_M:CELL_M above, 100 m separation,
// `uavs` missions drawn by fleet.generate (seed 1, trips of at least a quarter of the
// side), `heard_sites` as fleet.network.heard_sites (0: every site).
inline std::string fleetScenario(const std::string& map, int uavs, int heard_sites = 0) {
  const double side = std::stod(map.substr(0, map.find(':')));
  const double cell = std::stod(map.substr(map.find(':') + 1));
  int sites = 0;
  return hexagonalScenario(side, cell, 0.0, sites) +
         "fleet: {separation_m: 100, network: {heard_sites: " + std::to_string(heard_sites) +
         "}, generate: {count: " + std::to_string(uavs) +
         ", seed: 1, min_trip_m: " + std::to_string(side / 4.0) + "}}\n";
}

}  // namespace skyroute::bench
