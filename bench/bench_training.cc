// Environment steps per second of training on scenarios/paper.yaml in one process, one
// core: the library's Q-learning and SARSA through the Learner interface, against a
// bare hand-written Q-learning loop over the same transition table (the ceiling); and
// what the UE state machine (cellular_channel/mobility.h) costs a run beside them: the
// flight of one greedy path (the optimum's, 13 km) through it, as every table flies each
// distinct greedy path once; and with rewards.handover (-1) on, what building the
// (cell, serving cell) legs costs (cellular_channel/mobility_legs.h) and training on the
// world that pays them; and the paper's whole experiment in this process (the radio map,
// with the legs when paid, and 30 seeds of Q-learning, SARSA and the optimum) with the
// mobility reward off and on: the "within 1.2 times".
#include <benchmark/benchmark.h>

#include <sstream>
#include <string>
#include <thread>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/handover.h"
#include "cellular_channel/mobility_legs.h"
#include "common/rng.h"
#include "experiment/experiment.h"
#include "learner/exploration.h"
#include "learner/training.h"
#include "planner/exact_optimum.h"

namespace skyroute {
namespace {

Scenario paperScenario(double handover) {
  Scenario s = loadScenario(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/paper.yaml");
  s.rewards.handover = handover;
  return s;
}

struct Paper {
  explicit Paper(double handover = 0.0)
      : scenario(paperScenario(handover)),
        radio(buildRadioMap(scenario, *makeChannelModel(scenario))),
        world(scenario, radio) {}
  Scenario scenario;
  RadioMap radio;
  GridWorld world;
};

const Paper& paper() {
  static const Paper instance;
  return instance;
}
const Paper& paperPayingHandovers() {
  static const Paper instance(-1.0);
  return instance;
}

void trainBenchmark(benchmark::State& state, const char* algorithm, const Paper& p = paper()) {
  long long steps = 0;
  // Every iteration trains seeds 1-10, so iterations (and two benchmarks) do the same
  // work: a seed's episodes differ in length, and a run of a few iterations would
  // compare different seeds.
  for (auto _ : state) {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const RunResult run = trainLearner(algorithm, p.scenario, p.world, seed);
      for (const EpisodeRecord& e : run.curve) steps += e.steps;
      benchmark::DoNotOptimize(run.greedy.stats.episode_return);
    }
  }
  state.counters["env_steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

void BM_TrainQLearning(benchmark::State& state) {
  trainBenchmark(state, "qlearning");
}
void BM_TrainSarsa(benchmark::State& state) {
  trainBenchmark(state, "sarsa");
}
void BM_TrainQLearningPayingHandovers(benchmark::State& state) {
  trainBenchmark(state, "qlearning", paperPayingHandovers());
}

// The world alone, off and with rewards.handover: random moves (one seeded stream, the
// same for both), reset at each episode's end.
void stepBenchmark(benchmark::State& state, const Paper& p) {
  GridWorld world = p.world;
  Rng rng(7, "bench.actions");
  long long steps = 0;
  for (auto _ : state) {
    world.reset(1);
    double total = 0.0;
    for (int i = 0; i < 100000; ++i, ++steps) {
      const StepResult r = world.step(static_cast<int>(rng.below(4)));
      total += r.reward;
      if (r.terminated || r.truncated) world.reset(1);
    }
    benchmark::DoNotOptimize(total);
  }
  state.counters["env_steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
void BM_StepTheWorld(benchmark::State& state) {
  stepBenchmark(state, paper());
}
void BM_StepTheWorldPayingHandovers(benchmark::State& state) {
  stepBenchmark(state, paperPayingHandovers());
}

// /0: quiet legs skip the state machine (as runs build them); /1: every leg through it.
void BM_BuildMobilityLegs(benchmark::State& state) {
  const Scenario scenario = paperScenario(-1.0);
  const auto model = makeChannelModel(scenario);
  int entries = 0;
  LegBuildStats stats;
  for (auto _ : state) {
    stats = {};
    const MobilityLegs legs = buildMobilityLegs(scenario, *model, &stats, state.range(0) == 1);
    entries = legs.entryCount();
    benchmark::DoNotOptimize(legs.next.data());
  }
  state.counters["entries"] = entries;
  state.counters["legs_flown"] = static_cast<double>(stats.flown);
  state.counters["quiet"] = static_cast<double>(stats.quiet);
  state.counters["quiet_by_bounds"] = static_cast<double>(stats.quiet_by_bounds);
}

// /0: rewards.handover off; /1: -1 (the legs built with the radio map). On every core,
// as `skyroute train scenarios/paper.yaml --inproc` runs it.
void BM_PaperExperiment(benchmark::State& state) {
  const Scenario scenario = paperScenario(state.range(0) == 1 ? -1.0 : 0.0);
  ExperimentOptions options;
  options.algorithms = {"qlearning", "sarsa", "optimal"};
  for (std::uint64_t seed = 1; seed <= 30; ++seed) options.seeds.push_back(seed);
  options.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (auto _ : state) {
    const auto model = makeChannelModel(scenario);
    const RadioMap radio = buildRadioMap(scenario, *model);
    std::ostringstream progress;
    const Experiment experiment = runExperiment(scenario, radio, model->name(), options, progress);
    benchmark::DoNotOptimize(experiment.runs.data());
  }
}

// The same algorithm written as one tight loop over the precomputed transitions, with
// no observation, no interface and no per-episode records.
void BM_BareQLearningLoop(benchmark::State& state) {
  const Paper& p = paper();
  const GridWorld& w = p.world;
  const LearningSpec& l = p.scenario.learning;
  const int actions = w.actionCount();
  long long steps = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    std::vector<double> q(static_cast<std::size_t>(w.stateCount() * actions), l.q_init);
    EpsilonGreedy policy(seed++, "learner.exploration");
    for (int episode = 0; episode < l.episodes; ++episode) {
      policy.setEpsilon(epsilonAt(l.epsilon, episode));
      int cell = w.startCell();
      for (int step = 0; step < w.maxSteps(); ++step) {
        const int a = policy.choose(&q[static_cast<std::size_t>(cell * actions)], actions);
        const Transition& t = w.transition(cell, a);
        double target = t.reward;
        if (!t.reaches_goal) {
          const double* next = &q[static_cast<std::size_t>(t.next * actions)];
          double best = next[0];
          for (int b = 1; b < actions; ++b) best = next[b] > best ? next[b] : best;
          target += l.gamma * best;
        }
        double& value = q[static_cast<std::size_t>(cell * actions + a)];
        value += l.alpha * (target - value);
        ++steps;
        cell = t.next;
        if (t.reaches_goal) break;
      }
    }
    benchmark::DoNotOptimize(q.data());
  }
  state.counters["env_steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

void BM_FlyTheOptimumsPathThroughTheMobility(benchmark::State& state) {
  const Paper& p = paper();
  const auto model = makeChannelModel(p.scenario);
  const RunResult optimum = planOptimal(p.scenario, p.world, 1);
  double flown_s = 0.0;
  for (auto _ : state) {
    const MobilityTrace trace = flyPath(p.scenario, *model, optimum.greedy.path);
    flown_s += trace.metrics.flown_m / p.scenario.speed_mps;
    benchmark::DoNotOptimize(trace.metrics.handovers);
  }
  state.counters["flight_s_per_s"] = benchmark::Counter(flown_s, benchmark::Counter::kIsRate);
}

BENCHMARK(BM_TrainQLearning)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrainQLearningPayingHandovers)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildMobilityLegs)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperExperiment)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StepTheWorld)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StepTheWorldPayingHandovers)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FlyTheOptimumsPathThroughTheMobility)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrainSarsa)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BareQLearningLoop)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace skyroute

BENCHMARK_MAIN();
