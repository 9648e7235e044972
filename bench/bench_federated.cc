// Federated training against the exact optimum (issue 34): K learners of one algorithm on
// one map and mission (homogeneous), exchanging their tables every --round-episodes
// episodes by --rules, for K in --learners and seeds 1..--seeds. For each: the episodes
// each learner flew until every learner's greedy route (before the exchange) reaches the
// goal within 5 % of the optimum's return (median over the seeds, and how many got
// there), the speedup against K = 1 of the same rule (the ratio of those medians, the
// goal being at least 0.7 K), the rounds, the bytes a round's updates took against whole
// tables, and the wall time (median). With --round-steps the learners exchange every that
// many steps instead, and their routes are judged every --round-episodes episodes. With --poisoned
// P, the last P learners publish garbage (federated/poisoning.h) and only the others count. With
// --spread each learner but the first takes off from a cell of its own (the heterogeneous case) and
// is held to its own mission's optimum. Writes a Markdown table (--out).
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
#include "common/rng.h"
#include "federated/federation.h"
#include "federated/poisoning.h"
#include "planner/exact_optimum.h"

namespace {

using skyroute::bench::Clock;
using skyroute::bench::median;

struct SeedRun {
  std::optional<int> episodes;  // per learner, to every honest route within 5 %
  int rounds = 0;
  double update_bytes = 0.0, whole_bytes = 0.0;  // per round, all learners together
  double worst_gap_percent = 0.0;                // of the honest learners at the end
  int honest_within = 0;                         // honest learners within 5 % at the end
  double seconds = 0.0;
};

constexpr double kWithin = 0.05;

bool within(const skyroute::Rollout& r, double optimum) {
  return r.stats.reached_goal && r.stats.episode_return >= optimum - kWithin * std::fabs(optimum);
}

// The learners' missions: with takeoffs, learner k's own mission and its optimum.
struct Missions {
  std::vector<std::vector<skyroute::Mission>> own;  // empty: every learner the scenario's
  std::vector<double> optimum;                      // by learner
};

// Learner 0 the scenario's take-off; learner k > 0 the k-th of K points spread over the
// west (odd k) and south (even k) edges of the map, from its corner towards the middle.
Missions missionsOf(const skyroute::Scenario& scenario, const skyroute::GridWorld& world, int k,
                    bool spread) {
  Missions m;
  const double single = skyroute::planOptimal(scenario, world, 1).greedy.stats.episode_return;
  if (!spread) {
    m.optimum.assign(static_cast<std::size_t>(k), single);
    return m;
  }
  const int side = scenario.grid.cols();
  for (int i = 0; i < k; ++i) {
    const int along = (side - 1) * ((i + 1) / 2) / k;
    const skyroute::Cell takeoff = i == 0  ? scenario.start
                                   : i % 2 ? skyroute::Cell{0, along}
                                           : skyroute::Cell{along, 0};
    skyroute::Scenario own = scenario;
    own.start = takeoff;
    const skyroute::GridWorld own_world =
        world.forMission(takeoff, scenario.start_layer, scenario.goal);
    skyroute::Cell from = takeoff;
    from.z = scenario.start_layer;
    m.own.push_back({{"L" + std::to_string(i + 1), from, scenario.goal}});
    m.optimum.push_back(skyroute::planOptimal(own, own_world, 1).greedy.stats.episode_return);
  }
  return m;
}

SeedRun runSeed(const std::string& algorithm, const skyroute::Scenario& scenario,
                const skyroute::GridWorld& world, std::uint64_t seed, const Missions& missions,
                const skyroute::FederationSpec& spec, int poisoned, bool keep_going) {
  SeedRun run;
  const int honest = spec.learners - poisoned;
  skyroute::Rng liar(seed, "bench.poison");
  const auto tamper = [&](std::uint32_t learner, std::string& update) {
    if (static_cast<int>(learner) >= honest)
      skyroute::poisonUpdate(update, skyroute::Poison::kGarbage, liar);
  };
  const auto on_round = [&](const skyroute::FederatedRound& round) {
    ++run.rounds;
    run.update_bytes += static_cast<double>(round.update_bytes);
    run.whole_bytes += static_cast<double>(round.whole_table_bytes);
    if (round.greedy.empty()) return false;
    bool all = true;
    for (int k = 0; k < honest; ++k)
      all = all && within(round.greedy[static_cast<std::size_t>(k)],
                          missions.optimum[static_cast<std::size_t>(k)]);
    if (all && !run.episodes) run.episodes = round.episodes;
    return all && !keep_going;
  };
  const auto start = Clock::now();
  const skyroute::FederatedResult result =
      skyroute::trainFederated(algorithm, scenario, world, seed, spec,
                               {on_round, spec.round_episodes, tamper, missions.own, {}});
  run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  run.update_bytes /= std::max(1, run.rounds);
  run.whole_bytes /= std::max(1, run.rounds);
  run.worst_gap_percent = INFINITY;
  for (int k = 0; k < honest; ++k) {
    const skyroute::Rollout& greedy = result.learners[static_cast<std::size_t>(k)].greedy;
    const double optimum = missions.optimum[static_cast<std::size_t>(k)];
    const double gap = greedy.stats.reached_goal
                           ? 100.0 * (greedy.stats.episode_return - optimum) / std::fabs(optimum)
                           : -INFINITY;
    run.worst_gap_percent = std::min(run.worst_gap_percent, gap);
    run.honest_within += within(greedy, optimum) ? 1 : 0;
  }
  return run;
}

std::string bytesText(double b) {
  char text[32];
  std::snprintf(text, sizeof text, b < 1e6 ? "%.0f kB" : "%.1f MB", b < 1e6 ? b / 1e3 : b / 1e6);
  return text;
}

struct Options {
  std::string map = "20000:100", algorithm = "prioritized_sweeping", out;
  std::vector<int> learners = {1, 2, 4, 8};
  std::vector<std::string> rules = {"visit_weighted"};
  int seeds = 3, round_episodes = 10, round_steps = 0, poisoned = 0;
  bool spread = false;  // learner k > 0 takes off elsewhere on the map's edges
  std::string learning =
      "{shaping: distance, planning_steps: 50, episodes: 1000, alpha: 1.0, "
      "epsilon: {start: 0.1, end: 0.001, schedule: exponential, decay_episodes: 200}}";
};

int run(const Options& o) {
  const bool progress = isatty(STDERR_FILENO) != 0;
  int sites = 0;
  const skyroute::Scenario scenario =
      skyroute::bench::learningMap(o.map, o.learning, SKYROUTE_SOURCE_DIR, sites);
  const skyroute::RadioMap radio =
      skyroute::buildRadioMap(scenario, *skyroute::makeChannelModel(scenario));
  const skyroute::GridWorld world(scenario, radio);
  const double optimum = skyroute::planOptimal(scenario, world, 1).greedy.stats.episode_return;
  std::string table =
      "| rule | K | poisoned | episodes per learner to 5 % | speedup | rounds | bytes a round "
      "(whole tables) | honest within 5 % at the end | worst honest gap | time |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  std::printf("map %s: %d states, optimum %.3f\n%s", o.map.c_str(), world.stateCount(), optimum,
              table.c_str());
  for (const std::string& rule : o.rules) {
    double single = NAN;
    for (int k : o.learners) {
      skyroute::makeAggregationRule(rule);  // refuses an unknown name, listing them
      skyroute::FederationSpec spec;
      spec.learners = k;
      spec.round_episodes = o.round_episodes;
      spec.round_steps = o.round_steps;
      spec.rule = skyroute::valueNamed(skyroute::kAggregationNames, rule,
                                       skyroute::AggregationKind::kFedAvg);
      const int poisoned = std::min(o.poisoned, k - 1);
      const Missions missions = missionsOf(scenario, world, k, o.spread);
      std::vector<double> episodes, rounds, bytes, whole, gaps, seconds;
      int reached = 0, within_end = 0;
      for (int seed = 1; seed <= o.seeds; ++seed) {
        if (progress)
          std::fprintf(stderr, "\r\033[K%s K=%d seed %d/%d", rule.c_str(), k, seed, o.seeds);
        const SeedRun r = runSeed(o.algorithm, scenario, world, static_cast<std::uint64_t>(seed),
                                  missions, spec, poisoned, poisoned > 0);
        if (r.episodes) episodes.push_back(*r.episodes);
        reached += r.episodes ? 1 : 0;
        within_end += r.honest_within;
        rounds.push_back(r.rounds);
        bytes.push_back(r.update_bytes);
        whole.push_back(r.whole_bytes);
        gaps.push_back(r.worst_gap_percent);
        seconds.push_back(r.seconds);
      }
      const double e = median(episodes);
      if (k == 1) single = e;
      char row[512];
      std::snprintf(
          row, sizeof row,
          "| %s | %d | %d | %s (%d/%d) | %s | %.0f | %s (%s) | %d/%d | %+.2f %% | %.1f s |\n",
          rule.c_str(), k, poisoned,
          episodes.empty() ? "never" : std::to_string(static_cast<int>(e)).c_str(), reached,
          o.seeds,
          std::isnan(single) || episodes.empty()
              ? "-"
              : (std::to_string(single / e).substr(0, 4) + " x").c_str(),
          median(rounds), bytesText(median(bytes)).c_str(), bytesText(median(whole)).c_str(),
          within_end, o.seeds * (k - poisoned), median(gaps), median(seconds));
      if (progress) std::fprintf(stderr, "\r\033[K");
      std::printf("%s", row);
      std::fflush(stdout);
      table += row;
    }
  }
  if (!o.out.empty()) std::ofstream(o.out) << table;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Federated training of K learners against the exact optimum"};
  Options o;
  app.add_option("--map", o.map, "paper, or a generated map SIDE_M:CELL_M")->capture_default_str();
  app.add_option("--algo", o.algorithm, "The tabular learner")->capture_default_str();
  app.add_option("--learners", o.learners, "K values")->delimiter(',')->capture_default_str();
  app.add_option("--rules", o.rules, "Aggregation rules")->delimiter(',')->capture_default_str();
  app.add_option("--seeds", o.seeds, "Seeds 1..N")->capture_default_str();
  app.add_option("--round-episodes", o.round_episodes, "Episodes between exchanges")
      ->capture_default_str();
  app.add_option("--round-steps", o.round_steps,
                 "Exchange every this many steps of each learner instead (0: by episodes; "
                 "the routes are then judged every --round-episodes episodes)")
      ->capture_default_str();
  app.add_option("--poisoned", o.poisoned, "Learners publishing garbage (then run to the end)")
      ->capture_default_str();
  app.add_flag("--spread", o.spread,
               "Heterogeneous: learner k > 0 takes off from its own cell on the west and south "
               "edges (learner 0 from the scenario's take-off), to the same destination");
  app.add_option("--learning", o.learning, "The generated map's learning block (YAML)")
      ->capture_default_str();
  app.add_option("--out", o.out, "Also write the table to this Markdown file");
  CLI11_PARSE(app, argc, argv);
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_federated: %s\n", e.what());
    return 2;
  }
}
