// Learners against the exact optimum (issue 14): for every learner on every map, over
// --seeds seeds run one after another in this process (one thread, so the times are a
// single learner's), the share of seeds whose greedy route reaches the goal, the gap of
// its return to the optimum's (mean and 95 % interval, in % of |optimum|), the learner
// steps and wall time until an episode's own return first comes within 5 % and 10 % of
// the optimum (medians over the seeds that got there, with their count), the whole
// training's time (median) and the learner's memory at its end (median). The maps:
// "paper" (scenarios/paper.yaml as it is) and SIDE_M:CELL_M, the generated maps of
// city_scale_maps.h with the --learning block. Writes a Markdown table (--out).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "bench/city_scale_maps.h"
#include "cellular_channel/channel_model.h"
#include "common/error.h"
#include "common/stats.h"
#include "learner/algorithms.h"
#include "learner/learner.h"
#include "learner/training.h"
#include "planner/exact_optimum.h"

namespace {

using skyroute::bench::Clock;
using skyroute::bench::median;

struct SeedRun {
  bool reached = false;
  double gap_percent = 0.0;
  std::optional<long long> steps_to[2];
  std::optional<double> seconds_to[2];
  double seconds = 0.0;
  double memory_bytes = 0.0;
};

constexpr double kWithin[2] = {0.05, 0.10};

SeedRun runSeed(const std::string& algorithm, const skyroute::Scenario& scenario,
                const skyroute::GridWorld& world, std::uint64_t seed, double optimum) {
  SeedRun run;
  long long steps = 0;
  const auto start = Clock::now();
  const auto observe = [&](const skyroute::EpisodeRecord& e, const skyroute::Learner& learner) {
    steps += e.steps;
    for (int k = 0; k < 2; ++k) {
      if (run.steps_to[k] || !e.reached_goal ||
          e.episode_return < optimum - kWithin[k] * std::fabs(optimum))
        continue;
      run.steps_to[k] = steps;
      run.seconds_to[k] = std::chrono::duration<double>(Clock::now() - start).count();
    }
    run.memory_bytes = static_cast<double>(learner.memoryBytes());
  };
  const skyroute::RunResult result =
      skyroute::trainLearner(algorithm, scenario, world, seed, nullptr, observe);
  run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  run.reached = result.greedy.stats.reached_goal;
  run.gap_percent = 100.0 * (result.greedy.stats.episode_return - optimum) / std::fabs(optimum);
  return run;
}

// 1234 -> "1234", 56789 -> "56.8 k", 1.2e7 -> "12.0 M".
std::string count(double n) {
  char text[32];
  if (n < 1e4)
    std::snprintf(text, sizeof text, "%.0f", n);
  else if (n < 1e6)
    std::snprintf(text, sizeof text, "%.1f k", n / 1e3);
  else
    std::snprintf(text, sizeof text, "%.1f M", n / 1e6);
  return text;
}

std::string bytes(double b) {
  char text[32];
  if (b < 1e6)
    std::snprintf(text, sizeof text, "%.0f kB", b / 1e3);
  else
    std::snprintf(text, sizeof text, "%.1f MB", b / 1e6);
  return text;
}

std::string firstWithin(const std::vector<SeedRun>& runs, int k) {
  std::vector<double> steps, seconds;
  for (const SeedRun& r : runs) {
    if (!r.steps_to[k]) continue;
    steps.push_back(static_cast<double>(*r.steps_to[k]));
    seconds.push_back(*r.seconds_to[k]);
  }
  if (steps.empty()) return "never | never";
  char text[96];
  std::snprintf(text, sizeof text, "%s (%zu/%zu) | %.2f s", count(median(steps)).c_str(),
                steps.size(), runs.size(), median(seconds));
  return text;
}

int run(const std::vector<std::string>& maps, const std::vector<std::string>& learners, int seeds,
        const std::string& learning, const std::string& out) {
  const bool progress = isatty(STDERR_FILENO) != 0;
  std::string table =
      "| map | cells | learner | reached | gap to optimum | steps to 5 % | time to 5 % | "
      "steps to 10 % | time to 10 % | training | memory |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::printf("%s", table.c_str());
  for (const std::string& map : maps) {
    int sites = 0;
    const skyroute::Scenario scenario =
        skyroute::bench::learningMap(map, learning, SKYROUTE_SOURCE_DIR, sites);
    const skyroute::RadioMap radio =
        skyroute::buildRadioMap(scenario, *skyroute::makeChannelModel(scenario));
    const skyroute::GridWorld world(scenario, radio);
    const double optimum = skyroute::planOptimal(scenario, world, 1).greedy.stats.episode_return;
    for (const std::string& algorithm : learners) {
      std::vector<SeedRun> runs;
      std::vector<double> gaps, seconds, memory;
      int reached = 0;
      for (int seed = 1; seed <= seeds; ++seed) {
        if (progress)
          std::fprintf(stderr, "\r\033[K%s %s seed %d/%d", map.c_str(), algorithm.c_str(), seed,
                       seeds);
        runs.push_back(
            runSeed(algorithm, scenario, world, static_cast<std::uint64_t>(seed), optimum));
        reached += runs.back().reached ? 1 : 0;
        gaps.push_back(runs.back().gap_percent);
        seconds.push_back(runs.back().seconds);
        memory.push_back(runs.back().memory_bytes);
      }
      const skyroute::MeanInterval gap = skyroute::meanInterval95(gaps);
      char row[512];
      std::snprintf(row, sizeof row,
                    "| %s | %d | %s | %d/%d | %+.2f %% ± %.2f | %s | %s | %.2f s | %s |\n",
                    map.c_str(), world.stateCount(), skyroute::displayName(algorithm).c_str(),
                    reached, seeds, gap.mean, gap.half_width, firstWithin(runs, 0).c_str(),
                    firstWithin(runs, 1).c_str(), median(seconds), bytes(median(memory)).c_str());
      if (progress) std::fprintf(stderr, "\r\033[K");
      std::printf("%s", row);
      std::fflush(stdout);
      table += row;
    }
  }
  std::printf(
      "\noptimum: Dijkstra or value iteration (planner/shortest_path.h); learners one "
      "thread each, seeds 1-%d one after another\n",
      seeds);
  if (!out.empty()) std::ofstream(out) << table;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Every learner against the exact optimum on the paper's map and city-scale maps"};
  std::vector<std::string> maps = {"paper", "20000:100", "40000:100"};
  std::vector<std::string> learners = skyroute::learnerNames();
  int seeds = 10;
  std::string learning =
      "{shaping: distance, planning_steps: 50, episodes: 1000, alpha: 1.0, "
      "epsilon: {start: 0.1, end: 0.001, schedule: exponential, decay_episodes: 200}}";
  std::string out;
  app.add_option("--maps", maps, "paper, or generated maps as SIDE_M:CELL_M")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--learners", learners, "Learners to run")->delimiter(',')->capture_default_str();
  app.add_option("--seeds", seeds, "Seeds 1..N per learner")->capture_default_str();
  app.add_option("--learning", learning, "The generated maps' learning block (YAML)")
      ->capture_default_str();
  app.add_option("--out", out, "Also write the table to this Markdown file");
  CLI11_PARSE(app, argc, argv);
  try {
    skyroute::checkAlgorithmNames(learners);
    for (const std::string& name : learners) {
      if (skyroute::findAlgorithm(name)->kind == skyroute::AlgorithmKind::kPlanner)
        throw skyroute::UsageError("'" + name + "' is not a learner");
    }
    return run(maps, learners, seeds, learning, out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_learners: %s\n", e.what());
    return 2;
  }
}
