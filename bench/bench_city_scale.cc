// City scale (issue 13): on the generated maps of city_scale_maps.h, the time of each part
// of a run, medians of --repetitions, and the whole `skyroute train --algo optimal`
// (with and without --figures) as a child process, with its peak memory from wait4.
// The last rows give each part's growth exponent: the slope of log time over log cells
// (over the one-layer maps). The "cells" column counts states: cells times layers.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/city_scale_maps.h"
#include "cellular_channel/channel_model.h"
#include "cellular_channel/coverage_sampler.h"
#include "learner/training.h"
#include "planner/exact_optimum.h"
#include "planner/shortest_path.h"
#include "results/run_figures.h"
#include "viz_render/render.h"

namespace {

using skyroute::bench::Clock;
using skyroute::bench::medianSeconds;
namespace fs = std::filesystem;

struct ChildRun {
  double seconds = 0.0;
  double peak_mb = 0.0;
  int status = -1;
};

// Runs `argv` with output to /dev/null; wall time and the child's peak resident memory.
ChildRun runChild(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  const auto start = Clock::now();
  pid_t pid = 0;
  ChildRun run;
  if (posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ) != 0) return run;
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  run.peak_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  posix_spawn_file_actions_destroy(&actions);
  return run;
}

ChildRun medianChild(int repetitions, const std::vector<std::string>& argv) {
  std::vector<ChildRun> runs;
  for (int r = 0; r < repetitions; ++r) runs.push_back(runChild(argv));
  std::sort(runs.begin(), runs.end(),
            [](const ChildRun& a, const ChildRun& b) { return a.seconds < b.seconds; });
  return runs[runs.size() / 2];
}

struct MapSpec {
  double side_m = 0.0, cell_m = 0.0;
  int layers = 1;
};

// SIDE_M:CELL_M[:LAYERS]
MapSpec parseMap(const std::string& text) {
  MapSpec spec;
  const std::size_t first = text.find(':'), second = text.find(':', first + 1);
  spec.side_m = std::stod(text.substr(0, first));
  spec.cell_m = std::stod(text.substr(first + 1, second - first - 1));
  if (second != std::string::npos) spec.layers = std::stoi(text.substr(second + 1));
  return spec;
}

// Slope of log(y) over log(x) by least squares.
double growthExponent(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += std::log(x[i]), my += std::log(y[i]);
  mx /= static_cast<double>(x.size()), my /= static_cast<double>(x.size());
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (std::log(x[i]) - mx) * (std::log(y[i]) - my);
    sxx += (std::log(x[i]) - mx) * (std::log(x[i]) - mx);
  }
  return sxx > 0 ? sxy / sxx : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Each part of a run, and the whole run, on generated city-scale maps"};
  int repetitions = 3;
  std::vector<std::string> maps = {"10000:250", "20000:100", "40000:100", "40000:50",
                                   "40000:100:3"};
  double exact_within_m = 3000.0;
  std::string skyroute = (fs::path(argv[0]).parent_path() / "skyroute").string();
  app.add_option("--repetitions", repetitions, "Runs per measurement")->capture_default_str();
  app.add_option("--maps", maps, "Maps as SIDE_M:CELL_M[:LAYERS]")->capture_default_str();
  app.add_option("--exact-within", exact_within_m,
                 "channel.interference.exact_within_m of the maps (0: every site one by one)")
      ->capture_default_str();
  app.add_option("--skyroute", skyroute, "The skyroute executable")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const fs::path work =
      fs::temp_directory_path() / ("bench_city_scale_" + std::to_string(getpid()));
  fs::create_directories(work);
  std::map<std::string, std::vector<double>> series;
  std::vector<double> cell_counts;
  std::printf(
      "| map | cells | sites | radio map | transitions | optimum | one Q-learning episode | "
      "coverage field | drawing | `train --algo optimal` | peak | with `--figures` | peak | "
      "bound |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  // The whole runs first, while this process is small: a spawned child's peak memory
  // (ru_maxrss) starts from its parent's resident size at the exec.
  std::vector<std::pair<ChildRun, ChildRun>> children;
  for (const std::string& m : maps) {
    int sites = 0;
    const MapSpec spec = parseMap(m);
    const fs::path file = work / ("hex_" + std::to_string(children.size()) + ".yaml");
    std::ofstream(file) << skyroute::bench::hexagonalScenario(spec.side_m, spec.cell_m,
                                                              exact_within_m, sites, spec.layers);
    children.emplace_back(
        medianChild(repetitions, {skyroute, "train", file.string(), "--algo", "optimal", "--inproc",
                                  "--quiet", "--out", (work / "out").string()}),
        medianChild(repetitions, {skyroute, "train", file.string(), "--algo", "optimal", "--inproc",
                                  "--quiet", "--out", (work / "out_f").string(), "--figures",
                                  (work / "figures_f").string()}));
    fs::remove_all(work / "out"), fs::remove_all(work / "out_f");
    fs::remove_all(work / "figures_f");
  }
  for (std::size_t map_index = 0; map_index < maps.size(); ++map_index) {
    const MapSpec spec = parseMap(maps[map_index]);
    const double side = spec.side_m, cell = spec.cell_m;
    int sites = 0;
    const std::string yaml =
        skyroute::bench::hexagonalScenario(side, cell, exact_within_m, sites, spec.layers);
    const fs::path file = work / ("hex_" + std::to_string(map_index) + ".yaml");
    skyroute::Scenario scenario = skyroute::parseScenario(yaml, file.string());
    const auto model = skyroute::makeChannelModel(scenario);
    skyroute::RadioMap radio;
    const double radio_s =
        medianSeconds(repetitions, [&] { radio = skyroute::buildRadioMap(scenario, *model); });
    std::optional<skyroute::GridWorld> world;
    const double world_s = medianSeconds(repetitions, [&] { world.emplace(scenario, radio); });
    const double optimum_s =
        medianSeconds(repetitions, [&] { skyroute::solveExactOptimum(*world, 1.0); });
    scenario.learning.episodes = 1;
    const double episode_s = medianSeconds(
        repetitions, [&] { skyroute::trainLearner("qlearning", scenario, *world, 1); });
    skyroute::RenderInput input;
    input.scenario = scenario;
    input.channel_model = model->name();
    const double coverage_s = medianSeconds(repetitions, [&] {
      input.coverage =
          skyroute::sampleCoverage(scenario, *model, skyroute::coverageSpacing(scenario, 0.0));
    });
    const skyroute::RunResult optimum = skyroute::planOptimal(scenario, *world, 0);
    skyroute::PathToDraw path;
    path.label = "exact optimum";
    path.colour_index = -1;
    path.cells = optimum.greedy.path;
    path.seeds_total = 1;
    input.paths.push_back(path);
    skyroute::RenderOptions options;
    const fs::path figures = work / "figures";
    const double drawing_s = medianSeconds(repetitions, [&] {
      fs::remove_all(figures);
      skyroute::renderFigures(input, options, figures.string());
    });
    const auto& [whole, drawn] = children[map_index];
    std::printf(
        "| %.0f km, %.0f m cells%s | %d | %d | %.3f s | %.3f s | %.3f s | %.3f s | %.3f s | %.3f s "
        "| "
        "%.2f s%s | %.0f MB | %.2f s | %.0f MB | %.2f dB |\n",
        side / 1000.0, cell,
        spec.layers > 1 ? (", " + std::to_string(spec.layers) + " layers").c_str() : "",
        scenario.grid.cellCount() * spec.layers, sites, radio_s, world_s, optimum_s, episode_s,
        coverage_s, drawing_s, whole.seconds, whole.status == 0 ? "" : " (failed)", whole.peak_mb,
        drawn.seconds, drawn.peak_mb, input.coverage.interference_error_db);
    std::fflush(stdout);
    if (spec.layers > 1) continue;  // the growth exponents are over the one-layer maps
    cell_counts.push_back(scenario.grid.cellCount());
    for (const auto& [name, value] : {std::pair{"radio map", radio_s},
                                      {"transitions", world_s},
                                      {"optimum", optimum_s},
                                      {"one episode", episode_s},
                                      {"coverage field", coverage_s},
                                      {"drawing", drawing_s},
                                      {"train --algo optimal", whole.seconds},
                                      {"with --figures", drawn.seconds}}) {
      series[name].push_back(value);
    }
  }
  fs::remove_all(work);
  if (cell_counts.size() < 2) return 0;
  std::printf("\n| part | growth exponent (time ~ cells^k) |\n|---|---|\n");
  for (const auto& [name, values] : series) {
    std::printf("| %s | %.2f |\n", name.c_str(), growthExponent(cell_counts, values));
  }
  return 0;
}
