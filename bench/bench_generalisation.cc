// How a federated DQN generalises (issue 34): K DQN learners, each flying M missions of its
// own on one map (drawn at random, common/mission_draw.h), exchange their networks by FedAvg
// every --round-episodes episodes; then the fleet's network flies --held-out missions none
// of them flew (no take-off or destination on a training mission's cells), each against
// its exact optimum (federated/held_out.h). Against it: one DQN trained on one mission
// (the first), and one DQN flying all K x M missions alone, both for the federation's
// episodes together (K x E), so every row has the same flights. Per seed 1..--seeds, the
// median over the seeds. Writes a Markdown table (--out).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "bench/city_scale_maps.h"
#include "cellular_channel/channel_model.h"
#include "common/scenario.h"
#include "federated/federation.h"
#include "federated/held_out.h"
#include "planner/fleet_planner.h"

namespace {

using skyroute::bench::Clock;
using skyroute::bench::median;

struct Options {
  std::string scenario = std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/paper.yaml";
  std::string algorithm = "dqn", out;
  int learners = 4, missions_per_learner = 4, held_out = 20, episodes = 1500;
  int round_episodes = 25, seeds = 3;
  std::uint64_t mission_seed = 1;
  double min_trip_m = 2000.0;
};

// A way to train: `learners` DQNs whose k-th flies missions[k].
struct Arm {
  std::string name;
  std::vector<std::vector<skyroute::Mission>> missions;
  int episodes = 0;  // per learner
};

struct ArmScores {
  std::vector<double> reached, mean_gap, within, own_reached, seconds;
};

int run(const Options& o) {
  const bool progress = isatty(STDERR_FILENO) != 0;
  skyroute::Scenario scenario = skyroute::loadScenario(o.scenario);
  const skyroute::RadioMap radio =
      skyroute::buildRadioMap(scenario, *skyroute::makeChannelModel(scenario));
  const skyroute::GridWorld world(scenario, radio);

  const skyroute::MissionSplit missions = skyroute::drawMissionSplit(
      scenario, o.learners * o.missions_per_learner, o.held_out, o.min_trip_m, o.mission_seed);
  const std::vector<skyroute::Mission>& training = missions.training;
  const std::vector<skyroute::Mission>& held_out = missions.held_out;
  const std::vector<double> held_optimum = skyroute::missionOptima(scenario, world, held_out);
  const std::vector<Arm> arms = {
      {"federated DQN, K = " + std::to_string(o.learners) + ", " + std::to_string(training.size()) +
           " missions",
       skyroute::dealMissions(training, o.learners), o.episodes},
      {"one DQN, one mission", {{training.front()}}, o.learners * o.episodes},
      {"one DQN, all " + std::to_string(training.size()) + " missions",
       {training},
       o.learners * o.episodes}};
  std::string table =
      "| learner | episodes per learner | held-out reached | mean gap (of the seeds reaching) | "
      "within 5 % "
      "| own first mission reached | time |\n|---|---|---|---|---|---|---|\n";
  std::printf("%s: %zu training missions, %zu held out, %d seeds\n%s", scenario.name.c_str(),
              training.size(), held_out.size(), o.seeds, table.c_str());
  for (const Arm& arm : arms) {
    ArmScores s;
    for (int seed = 1; seed <= o.seeds; ++seed) {
      if (progress) std::fprintf(stderr, "\r\033[K%s seed %d/%d", arm.name.c_str(), seed, o.seeds);
      skyroute::Scenario own = scenario;
      own.learning.episodes = arm.episodes;
      own.learning.epsilon.decay_episodes = arm.episodes * 2 / 3;
      skyroute::FederationSpec spec;
      spec.learners = static_cast<int>(arm.missions.size());
      // A lone learner exchanges nothing: one round at its end, so it trains as a DQN alone.
      spec.round_episodes = spec.learners > 1 ? o.round_episodes : arm.episodes;
      spec.rule = skyroute::AggregationKind::kFedAvg;
      skyroute::FederationHooks hooks;
      hooks.missions = arm.missions;
      hooks.held_out = held_out;
      const auto start = Clock::now();
      const skyroute::FederatedResult r = skyroute::trainFederated(
          o.algorithm, own, world, static_cast<std::uint64_t>(seed), spec, hooks);
      s.seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
      const skyroute::HeldOutScore score = skyroute::scoreHeldOut(r.held_out[0], held_optimum);
      s.reached.push_back(score.reached);
      if (score.reached > 0) s.mean_gap.push_back(score.mean_gap_percent);  // of seeds reaching
      s.within.push_back(score.within_5_percent);
      s.own_reached.push_back(r.learners[0].greedy.stats.reached_goal ? 1.0 : 0.0);
    }
    double own_reached = 0.0;
    for (double v : s.own_reached) own_reached += v;
    char gap[64] = "-";
    if (!s.mean_gap.empty())
      std::snprintf(gap, sizeof gap, "%+.2f %% (%zu seeds)", median(s.mean_gap), s.mean_gap.size());
    char row[512];
    std::snprintf(row, sizeof row, "| %s | %d | %.0f/%zu | %s | %.0f | %.0f/%d | %.1f s |\n",
                  arm.name.c_str(), arm.episodes, median(s.reached), held_out.size(), gap,
                  median(s.within), own_reached, o.seeds, median(s.seconds));
    if (progress) std::fprintf(stderr, "\r\033[K");
    std::printf("%s", row);
    std::fflush(stdout);
    table += row;
  }
  if (!o.out.empty()) std::ofstream(o.out) << table;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"A federated DQN on missions it never flew, against the exact optimum"};
  Options o;
  app.add_option("--scenario", o.scenario, "The map")->capture_default_str();
  app.add_option("--algo", o.algorithm, "A network learner")->capture_default_str();
  app.add_option("--learners", o.learners, "K")->capture_default_str();
  app.add_option("--missions-per-learner", o.missions_per_learner, "M")->capture_default_str();
  app.add_option("--held-out", o.held_out, "Missions to test on")->capture_default_str();
  app.add_option("--episodes", o.episodes, "Episodes per federated learner (E)")
      ->capture_default_str();
  app.add_option("--round-episodes", o.round_episodes, "Episodes between exchanges")
      ->capture_default_str();
  app.add_option("--seeds", o.seeds, "Seeds 1..N")->capture_default_str();
  app.add_option("--mission-seed", o.mission_seed, "The missions' draw")->capture_default_str();
  app.add_option("--min-trip-m", o.min_trip_m, "Shortest mission")->capture_default_str();
  app.add_option("--out", o.out, "Also write the table to this Markdown file");
  CLI11_PARSE(app, argc, argv);
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_generalisation: %s\n", e.what());
    return 2;
  }
}
