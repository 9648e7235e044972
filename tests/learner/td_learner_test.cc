// Q-learning, SARSA and Expected SARSA: the optimal path where it is known, the cliff-walking
// result, bit-identical tables for the same seed, and the shared exploration schedule.
#include "learner/td_learner.h"

#include <algorithm>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "learner/learned_model.h"
#include "learner/training.h"
#include "tests/test_scenarios.h"
#include "tests/test_world.h"

namespace skyroute {
namespace {

std::vector<Cell> straightPath() {
  return {{0, 1}, {1, 1}, {2, 1}, {3, 1}, {4, 1}};
}

TEST(TdLearner, QLearningFindsTheKnownOptimalPath) {
  test::TestWorld s(test::kCorridorYaml);
  const RunResult run = trainLearner("qlearning", s.scenario, s.world, 1);
  EXPECT_EQ(run.greedy.path, straightPath());
  EXPECT_NEAR(run.greedy.stats.episode_return, 7.7, 1e-12);
}

TEST(TdLearner, SarsaFindsTheKnownOptimalPath) {
  test::TestWorld s(test::kCorridorYaml);
  const RunResult run = trainLearner("sarsa", s.scenario, s.world, 1);
  EXPECT_EQ(run.greedy.path, straightPath());
  EXPECT_NEAR(run.greedy.stats.episode_return, 7.7, 1e-12);
}

TEST(TdLearner, ExpectedSarsaFindsTheKnownOptimalPath) {
  test::TestWorld s(test::kCorridorYaml);
  const RunResult run = trainLearner("expected_sarsa", s.scenario, s.world, 1);
  EXPECT_EQ(run.greedy.path, straightPath());
  EXPECT_NEAR(run.greedy.stats.episode_return, 7.7, 1e-12);
}

TEST(TdLearner, SameSeedGivesBitIdenticalTablesAndCurves) {
  test::TestWorld s(test::kCorridorYaml);
  for (const char* algorithm : {"qlearning", "sarsa", "expected_sarsa"}) {
    const RunResult a = trainLearner(algorithm, s.scenario, s.world, 7);
    const RunResult b = trainLearner(algorithm, s.scenario, s.world, 7);
    const RunResult c = trainLearner(algorithm, s.scenario, s.world, 8);
    ASSERT_FALSE(a.state_values.empty());
    EXPECT_EQ(a.state_values, b.state_values) << algorithm;
    EXPECT_NE(a.state_values, c.state_values) << algorithm;
    ASSERT_EQ(a.curve.size(), b.curve.size());
    for (std::size_t i = 0; i < a.curve.size(); ++i) {
      ASSERT_EQ(a.curve[i].episode_return, b.curve[i].episode_return);
      ASSERT_EQ(a.curve[i].steps, b.curve[i].steps);
    }
  }
}

// Sutton and Barto's cliff walk (Example 6.6) on a 12 x 6 grid: the cliff is the bottom
// row between start (0, 0) and goal (11, 0); stepping into it or off the grid costs 100
// and every move 1. With constant epsilon = 0.1, Q-learning learns the optimal path
// along the cliff edge (13 steps, all ten edge cells); SARSA, which learns the value of
// the exploring policy, keeps a margin and only touches the edge near the ends.
const char* const kCliff = R"(name: cliff
area: {width_m: 1200, height_m: 600, cell_size_m: 100}
sites: [{name: far, x_m: 0, y_m: 0}]
start: [0, 0]
goal: [11, 0]
no_fly: [{from: [1, 0], to: [10, 0]}]
rewards: {goal: -1, move: -1, invalid: -100, reliable_move: -1}
channel: {reliable_zone: {max_distance_m: 0}}
episode: {max_steps: 1000}
learning:
  alpha: 0.1
  gamma: 1.0
  episodes: 10000
  epsilon: {start: 0.1, end: 0.1, schedule: constant}
)";

int cellsOnTheCliffEdge(const std::vector<Cell>& path) {
  return static_cast<int>(std::count_if(path.begin(), path.end(),
                                        [](Cell c) { return c.y == 1 && c.x >= 1 && c.x <= 10; }));
}

TEST(TdLearner, CliffWalkingQLearningHugsTheEdgeSarsaKeepsAMargin) {
  test::TestWorld s(kCliff);
  // Seeded, so exact. SARSA's values carry the noise of rare -100 falls (alpha * 100 = 10
  // against a 2-step difference), so its greedy policy loops for seeds 1 and 5 (the step
  // limit, 1000); the others keep one or two rows away from the edge.
  const int sarsa_steps[] = {1000, 15, 15, 15, 1000, 15, 15, 17, 17, 15};
  const int sarsa_edge[] = {0, 1, 0, 0, 1, 1, 0, 1, 1, 1};
  int sarsa_reached = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const RunResult q = trainLearner("qlearning", s.scenario, s.world, seed);
    ASSERT_TRUE(q.greedy.stats.reached_goal) << "seed " << seed;
    EXPECT_EQ(q.greedy.stats.steps, 13) << "seed " << seed;
    EXPECT_EQ(cellsOnTheCliffEdge(q.greedy.path), 10) << "seed " << seed;

    const RunResult sarsa = trainLearner("sarsa", s.scenario, s.world, seed);
    EXPECT_EQ(sarsa.greedy.stats.steps, sarsa_steps[seed - 1]) << "seed " << seed;
    EXPECT_EQ(cellsOnTheCliffEdge(sarsa.greedy.path), sarsa_edge[seed - 1]) << "seed " << seed;
    sarsa_reached += sarsa.greedy.stats.reached_goal ? 1 : 0;
  }
  EXPECT_EQ(sarsa_reached, 8);
}

// Expected SARSA learns the value of the exploring policy too, so it keeps SARSA's
// margin from the cliff, but its target averages over the next action instead of
// sampling it: without that noise every seed gets through on the 15-step safe path
// (van Seijen et al., "A theoretical and empirical analysis of Expected Sarsa", 2009).
TEST(TdLearner, CliffWalkingExpectedSarsaKeepsTheMarginOnEverySeed) {
  test::TestWorld s(kCliff);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const RunResult run = trainLearner("expected_sarsa", s.scenario, s.world, seed);
    ASSERT_TRUE(run.greedy.stats.reached_goal) << "seed " << seed;
    EXPECT_EQ(run.greedy.stats.steps, 15) << "seed " << seed;
    EXPECT_EQ(run.greedy.stats.episode_return, -15.0) << "seed " << seed;
    EXPECT_EQ(cellsOnTheCliffEdge(run.greedy.path), seed == 4 ? 2 : 1) << "seed " << seed;
  }
}

TEST(Exploration, Schedules) {
  EpsilonSpec e{1.0, 0.01, EpsilonSchedule::kExponential, 2};
  EXPECT_DOUBLE_EQ(epsilonAt(e, 0), 1.0);
  EXPECT_DOUBLE_EQ(epsilonAt(e, 1), 0.1);  // 1 * (0.01 / 1)^(1/2)
  EXPECT_DOUBLE_EQ(epsilonAt(e, 2), 0.01);
  EXPECT_DOUBLE_EQ(epsilonAt(e, 50), 0.01);
  e.schedule = EpsilonSchedule::kLinear;
  EXPECT_DOUBLE_EQ(epsilonAt(e, 1), 0.505);
  e.schedule = EpsilonSchedule::kConstant;
  EXPECT_DOUBLE_EQ(epsilonAt(e, 7), 1.0);
}

TEST(Exploration, GreedyWithoutEpsilonAndTiesSpreadOverTheBest) {
  EpsilonGreedy policy(3, "test");
  policy.setEpsilon(0.0);
  const double q[4] = {0.0, 2.0, 1.0, 2.0};
  int chose1 = 0, chose3 = 0;
  for (int i = 0; i < 1000; ++i) {
    const int a = policy.choose(q, 4);
    ASSERT_TRUE(a == 1 || a == 3);
    (a == 1 ? chose1 : chose3)++;
  }
  // Seeded: the tie is broken 479 to 521 times over 1000 draws.
  EXPECT_EQ(chose1, 479);
  EXPECT_EQ(chose3, 521);
  const double strict[4] = {0.0, 2.0, 3.0, 2.0};
  for (int i = 0; i < 100; ++i) ASSERT_EQ(policy.choose(strict, 4), 2);
}

// What a run holds, stated before it starts. The corridor: 400 episode records of 48
// bytes (x86-64: two ints padded, three doubles, a padded bool) twice (the run's and its
// result's), 15 cells x 4 actions of doubles and 15 state values:
// 2 x 400 x 48 + 15 x 4 x 8 + 15 x 8 = 39 000 bytes a run, 117 000 for 3; and once the
// radio map, 15 cells x (one link of 40 bytes + a serving site of 4 + a reliable flag
// of 1) = 675, and the transitions, 15 x (4 x 48 + a no-fly flag of 1) = 2 895:
// 120 570 bytes. A learned model adds 15 x (4 outcomes of 16 + a predecessor list of
// 24) = 1 320, and prioritised sweeping's queue 15 x 4 x (8 + 8 + 4) = 1 200.
TEST(TrainingMemory, IsCountedAndStatedBeforeTheRun) {
  static_assert(sizeof(EpisodeRecord) == 48);
  static_assert(sizeof(LinkMeasurement) == 40 && sizeof(Transition) == 48);
  const Scenario corridor = parseScenario(test::kCorridorYaml, "corridor.yaml");
  static_assert(sizeof(LearnedModel::Outcome) == 16 && sizeof(std::vector<int>) == 24);
  const auto runs = [](const char* algorithm, int n) {
    return std::vector<LearnerSlot>(static_cast<std::size_t>(n), LearnerSlot{algorithm, 1});
  };
  EXPECT_EQ(trainingBytes(corridor, runs("qlearning", 3)), 120570u);
  EXPECT_EQ(trainingBytes(corridor, runs("dyna_q", 1)), 39000u + 1320u + 3570u);
  EXPECT_EQ(trainingBytes(corridor, runs("prioritized_sweeping", 1)),
            39000u + 1320u + 1200u + 3570u);
  EXPECT_EQ(trainingMemoryNote(120570, 3, 400),
            "about 120.6 kB for 3 learner runs of 400 episodes (learning curves, tables and "
            "models, radio map and transitions)");
  EXPECT_EQ(trainingMemoryNote(2'345'678'901, 60, 100000000).substr(0, 12), "about 2.3 GB");
  EXPECT_EQ(trainingMemoryNote(999'999, 1, 1).substr(0, 15), "about 1000.0 kB");
  EXPECT_EQ(trainingMemoryNote(1'000'000, 1, 1).substr(0, 12), "about 1.0 MB");
}

TEST(StateEncoder, CellTimesHeading) {
  const StateEncoder cell(StateEncoding::kCell, 10, 4);
  const StateEncoder heading(StateEncoding::kCellHeading, 10, 4);
  EXPECT_EQ(cell.stateCount(), 10);
  EXPECT_EQ(heading.stateCount(), 50);
  Observation o;
  o.cell = 3;
  o.heading = -1;
  EXPECT_EQ(cell.encode(o), 3);
  EXPECT_EQ(heading.encode(o), 3 * 5 + 4);
  o.heading = 2;
  EXPECT_EQ(heading.encode(o), 17);
}

}  // namespace
}  // namespace skyroute

namespace skyroute {
namespace {

// Eligibility traces by hand on a chain 0 -> 1 -> 2 -> goal with one action, rewards -1,
// -1, +10, alpha 0.5, gamma 1, lambda 0.5, Q = 0 at first. Step by step:
//   0 -> 1: delta = -1 + 0 - 0 = -1;  Q0 = -0.5;                     e0 = 0.5
//   1 -> 2: delta = -1;                Q0 = -0.75, Q1 = -0.5;        e0 = 0.25, e1 = 0.5
//   2 -> G: delta = 10 - 0 = 10;       Q0 = -0.75 + 0.5 x 10 x 0.25 = 0.5,
//                                      Q1 = -0.5 + 0.5 x 10 x 0.5 = 2, Q2 = 5
// (one-step SARSA would leave Q0 = Q1 = -0.5). With one action every choice is greedy,
// so Watkins' Q(lambda) is never cut and gives the same.
TEST(EligibilityTraces, OneEpisodeOnAChainByHand) {
  for (const TdTarget target : {TdTarget::kSarsaLambda, TdTarget::kWatkinsQLambda}) {
    LearningSpec spec;
    spec.alpha = 0.5;
    spec.lambda = 0.5;
    TdLearner learner(target, spec, StateEncoder(StateEncoding::kCell, 4, 1), 1, 1);
    Observation o;
    o.cell = 0;
    EXPECT_EQ(learner.beginEpisode(0, 0, o), 0);
    o.cell = 1;
    EXPECT_EQ(learner.observe(0, -1.0, o, false, false), 0);
    EXPECT_EQ(learner.qTable().at(0, 0), -0.5);
    o.cell = 2;
    learner.observe(0, -1.0, o, false, false);
    EXPECT_EQ(learner.qTable().at(0, 0), -0.75);
    EXPECT_EQ(learner.qTable().at(1, 0), -0.5);
    o.cell = 3;
    EXPECT_EQ(learner.observe(0, 10.0, o, true, false), -1);
    EXPECT_EQ(learner.qTable().at(0, 0), 0.5);
    EXPECT_EQ(learner.qTable().at(1, 0), 2.0);
    EXPECT_EQ(learner.qTable().at(2, 0), 5.0);
    EXPECT_EQ(learner.qTable().at(3, 0), 0.0);  // the goal is never updated
  }
}

// Watkins' cut: two actions, epsilon 1 (every choice a coin), alpha 0.5, gamma 1,
// lambda 1. Seed 9's coin takes action 0 every time: (0, 0) -> 1, then (1, 0) three times,
// -1 a step, +10 into the goal (state 2). By hand:
//   step 1: Q(1, .) = (0, 0), a' = 0 greedy.  delta = -1.   Q(0,0) = -0.5
//   step 2: a' = 0 greedy (a tie).             delta = -1.   Q(0,0) = -1,    Q(1,0) = -0.5
//   step 3: Q(1, .) = (-0.5, 0): a' = 0 is exploratory.
//           Watkins: delta = -1 + max(-0.5, 0) + 0.5 = -0.5: Q(0,0) = -1.25, Q(1,0) = -0.75,
//           then the trace is cut.  SARSA: delta = -1 - 0.5 + 0.5 = -1: Q(0,0) = -1.5, Q(1,0) = -1.
//   step 4: Watkins: delta = 10 + 0.75 on (1,0) alone: Q(1,0) = 4.625, Q(0,0) stays -1.25.
//           SARSA: delta = 10 + 1 on both: Q(0,0) = 4, Q(1,0) = 4.5.
TEST(EligibilityTraces, WatkinsCutsTheTraceAfterAnExploratoryAction) {
  LearningSpec spec;
  spec.alpha = 0.5;
  spec.lambda = 1.0;
  spec.epsilon.start = spec.epsilon.end = 1.0;
  spec.epsilon.schedule = EpsilonSchedule::kConstant;
  TdLearner q(TdTarget::kWatkinsQLambda, spec, StateEncoder(StateEncoding::kCell, 3, 2), 2, 9);
  TdLearner sarsa(TdTarget::kSarsaLambda, spec, StateEncoder(StateEncoding::kCell, 3, 2), 2, 9);
  Observation o;
  o.cell = 0;
  ASSERT_EQ(q.beginEpisode(0, 0, o), 0);
  ASSERT_EQ(sarsa.beginEpisode(0, 0, o), 0);
  o.cell = 1;
  for (int step = 0; step < 3; ++step) {
    ASSERT_EQ(q.observe(0, -1.0, o, false, false), 0);  // the seeded coin, as above
    ASSERT_EQ(sarsa.observe(0, -1.0, o, false, false), 0);
  }
  o.cell = 2;
  q.observe(0, 10.0, o, true, false);
  sarsa.observe(0, 10.0, o, true, false);
  EXPECT_EQ(q.qTable().at(0, 0), -1.25);
  EXPECT_EQ(q.qTable().at(1, 0), 4.625);
  EXPECT_EQ(sarsa.qTable().at(0, 0), 4.0);
  EXPECT_EQ(sarsa.qTable().at(1, 0), 4.5);
  EXPECT_EQ(q.qTable().at(1, 1), 0.0);
}

// With lambda = 0 the traces hold only the current pair: SARSA(0) is SARSA, bit for bit.
TEST(EligibilityTraces, SarsaLambdaZeroIsSarsa) {
  Scenario corridor = parseScenario(test::kCorridorYaml, "corridor.yaml");
  corridor.learning.lambda = 0.0;
  test::TestWorld s(test::kCorridorYaml);
  const RunResult traced = trainLearner("sarsa_lambda", corridor, s.world, 3);
  const RunResult plain = trainLearner("sarsa", corridor, s.world, 3);
  ASSERT_FALSE(traced.state_values.empty());
  EXPECT_EQ(traced.state_values, plain.state_values);
  EXPECT_EQ(traced.greedy.path, plain.greedy.path);
}

TEST(EligibilityTraces, BothFindTheCorridorsKnownOptimalPath) {
  test::TestWorld s(test::kCorridorYaml);
  for (const char* algorithm : {"qlambda", "sarsa_lambda"}) {
    const RunResult run = trainLearner(algorithm, s.scenario, s.world, 1);
    EXPECT_EQ(run.greedy.path, straightPath()) << algorithm;
  }
}

}  // namespace
}  // namespace skyroute
