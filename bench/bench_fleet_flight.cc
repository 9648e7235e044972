// A fleet's flight through the shared network, in this process against by processes
// (issue 35's last figure): a fleet drawn by fleet.generate (city_scale_maps.h's
// fleetScenario) planned prioritised once, then its flight sampled every
// fleet.network.sample_s: networkOver in process, and flyFleet (launcher/fleet_launch.h:
// skyroute-channel --fleet and K skyroute-world --fleet processes, started, supervised and
// stopped, as `skyroute fleet --worlds K` does) for each K of --worlds, alternately,
// --repetitions times; the medians, their ratio, and whether every timeline has the
// in-process one's bits. The planning, which both ways share, is timed once: the last
// column is the ratio with it (what `skyroute fleet --worlds K` against `skyroute fleet`
// can at most be, which plans the independent optima too).
// Usage: bench_fleet_flight [--map SIDE_M:CELL_M] [--uavs N] [--worlds 1,2]
//        [--repetitions R] [--heard-sites N] [--header]
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/city_scale_maps.h"
#include "cellular_channel/channel_model.h"
#include "launcher/fleet_launch.h"
#include "planner/fleet_network.h"
#include "planner/fleet_planner.h"

namespace {

using skyroute::bench::Clock;
using skyroute::bench::secondsSince;

bool sameStats(const skyroute::UavNetworkStats& a, const skyroute::UavNetworkStats& b) {
  return a.airborne_s == b.airborne_s && a.outage_s == b.outage_s &&
         a.mean_rate_kbps == b.mean_rate_kbps && a.mean_sinr_db == b.mean_sinr_db &&
         a.worst_sinr_db == b.worst_sinr_db;
}

// Every number of the two timelines equal, bit for bit.
bool sameTimeline(const skyroute::FleetNetworkTimeline& a,
                  const skyroute::FleetNetworkTimeline& b) {
  if (a.uavs.size() != b.uavs.size()) return false;
  for (std::size_t u = 0; u < a.uavs.size(); ++u)
    if (!sameStats(a.uavs[u], b.uavs[u])) return false;
  return a.sample_s == b.sample_s && a.times_s == b.times_s && a.site_load == b.site_load &&
         a.rise_db == b.rise_db && a.worst_rise_db == b.worst_rise_db &&
         a.mean_rise_db == b.mean_rise_db && a.site_mean_rise_db == b.site_mean_rise_db &&
         a.site_worst_rise_db == b.site_worst_rise_db;
}

int benchmark(int argc, char** argv) {
  CLI::App app{"A fleet's flight through the shared network: in process against by processes"};
  std::string map = "20000:100";
  std::vector<int> counts = {1, 2};
  int uavs = 100, repetitions = 3, heard_sites = 0;
  bool header = false;
  app.add_option("--map", map, "The map as SIDE_M:CELL_M (20000:100: 40,000 cells)")
      ->capture_default_str();
  app.add_option("--uavs", uavs, "Fleet size")->capture_default_str()->check(CLI::Range(1, 100000));
  app.add_option("--worlds", counts, "Comma-separated world process counts")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  app.add_option("--repetitions", repetitions, "Runs of each way, alternately (medians)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  app.add_option("--heard-sites", heard_sites,
                 "fleet.network.heard_sites (0: every site; a network map of 640,000 cells and "
                 "1,300 sites all heard is 16 GB, and the channel process holds one too)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1'000'000));
  app.add_flag("--header", header, "Print the table's header first");
  CLI11_PARSE(app, argc, argv);
  const std::string yaml = skyroute::bench::fleetScenario(map, uavs, heard_sites);
  // The world and channel processes read the scenario from a file, as under `skyroute fleet`.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("bench_fleet_flight." + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string scenario_file = (dir / "fleet.yaml").string();
  std::ofstream(scenario_file) << yaml;
  const skyroute::Scenario scenario = skyroute::loadScenario(scenario_file);
  const auto model = skyroute::makeChannelModel(scenario);
  const skyroute::RadioMap radio = skyroute::buildRadioMap(scenario, *model);
  const skyroute::NetworkMap network = skyroute::buildNetworkMap(scenario, *model);
  auto start = Clock::now();
  const skyroute::FleetPlan plan = skyroute::planFleetPrioritised(scenario, radio);
  const double planning_s = secondsSince(start);
  const std::uint32_t samples = skyroute::flightSamples(scenario.fleet.network.sample_s,
                                                        skyroute::flightEnd(scenario, plan.routes));

  std::vector<double> in_process;
  std::vector<std::vector<double>> by_processes(counts.size());
  skyroute::FleetNetworkTimeline reference;
  bool same = true;
  for (int r = 0; r < repetitions; ++r) {
    start = Clock::now();
    reference = skyroute::networkOver(scenario, network, plan.routes);
    in_process.push_back(secondsSince(start));
    for (std::size_t i = 0; i < counts.size(); ++i) {
      skyroute::FleetLaunchOptions options;
      options.scenario = scenario_file;
      options.worlds = counts[i];
      options.log_dir = (dir / ("logs" + std::to_string(counts[i]))).string();
      options.timeout_s = 120.0;
      std::ostringstream progress;
      start = Clock::now();
      const skyroute::FleetNetworkTimeline flown =
          skyroute::flyFleet(options, scenario, network, plan, progress);
      by_processes[i].push_back(secondsSince(start));
      same = same && sameTimeline(flown, reference);
    }
  }
  std::filesystem::remove_all(dir);
  if (header) {
    std::printf(
        "| map | cells | UAVs | samples | flight in process | world processes | by processes | "
        "against in process | with the prioritised planning | the same bits |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n");
  }
  const double base = skyroute::bench::median(in_process);
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const double flown = skyroute::bench::median(by_processes[i]);
    std::printf(
        "| %s | %d | %d | %u | %.2f s | %d | %.2f s | %.1f x | %.1f + %.2f s against "
        "%.1f + %.2f s: %.2f x | %s |\n",
        map.c_str(), scenario.grid.cellCount(), uavs, samples, base, counts[i], flown, flown / base,
        planning_s, flown, planning_s, base, (planning_s + flown) / (planning_s + base),
        same ? "yes" : "no");
  }
  return same ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return benchmark(argc, argv);
  } catch (const std::exception& e) {
    // Caught, so the stack unwinds and flyFleet stops the fleet's processes: uncaught, a
    // failed flight left its channel and worlds running.
    std::fprintf(stderr, "bench_fleet_flight: %s\n", e.what());
    return 1;
  }
}
