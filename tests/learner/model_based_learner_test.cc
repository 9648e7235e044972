// Dyna-Q, prioritised sweeping and potential-based shaping: values by hand on chains,
// the model holding only what was tried, and known optimal paths on grids.
#include "learner/model_based_learner.h"

#include <tuple>

#include <gtest/gtest.h>

#include "learner/training.h"
#include "planner/exact_optimum.h"
#include "planner/shortest_path.h"
#include "tests/test_scenarios.h"
#include "tests/test_world.h"

namespace skyroute {
namespace {

// A chain 0 -> 1 -> ... -> goal with one action, fed by hand.
struct Chain {
  explicit Chain(ModelBasedLearner& l) : learner(l) {}
  void begin(int episode = 0) {
    Observation o;
    o.cell = 0;
    learner.beginEpisode(0, episode, o);
  }
  int step(int next, double reward, bool terminal = false) {
    Observation o;
    o.cell = next;
    return learner.observe(0, reward, o, terminal, false);
  }
  double q(int state) const { return learner.qTable().at(state, 0); }
  ModelBasedLearner& learner;
};

LearningSpec chainSpec(double alpha, int planning_steps) {
  LearningSpec spec;
  spec.alpha = alpha;
  spec.planning_steps = planning_steps;
  return spec;
}

// Dyna-Q on 0 -> 1 -> goal (rewards -1, +10), alpha 0.5, one planning backup a step:
//   step 1: direct Q0 = -0.5; the only tried pair is 0: Q0 = -0.5 + 0.5 (-1 + 0 + 0.5) = -0.75
//   step 2: direct Q1 = 5; then a draw between pairs 0 and 1 (the seed's planning stream):
//           pair 0: Q0 = -0.75 + 0.5 (-1 + 5 + 0.75) = 1.625;  pair 1: Q1 = 5 + 0.5 (10 - 5) = 7.5
TEST(DynaQ, PlanningBackupsOnAChainByHand) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    ModelBasedLearner learner(Planning::kDynaQ, chainSpec(0.5, 1),
                              StateEncoder(StateEncoding::kCell, 3, 1), 1, seed);
    Chain chain(learner);
    chain.begin();
    EXPECT_EQ(chain.step(1, -1.0), 0);
    EXPECT_EQ(chain.q(0), -0.75);
    EXPECT_EQ(chain.step(2, 10.0, true), -1);
    Rng draws(seed, "learner.planning");
    draws.below(1);  // step 1's draw
    if (draws.below(2) == 0) {
      EXPECT_EQ(chain.q(0), 1.625) << "seed " << seed;
      EXPECT_EQ(chain.q(1), 5.0) << "seed " << seed;
    } else {
      EXPECT_EQ(chain.q(0), -0.75) << "seed " << seed;
      EXPECT_EQ(chain.q(1), 7.5) << "seed " << seed;
    }
    EXPECT_EQ(learner.model().tried(), (std::vector<int>{0, 1}));
    EXPECT_EQ(learner.backups(), 4);
  }
}

// Prioritised sweeping on 0 -> 1 -> 2 -> goal (rewards -1, -1, +10), alpha 1. With ten
// backups a step, one episode gives the exact values: the +10 sweeps back at once.
//   step 1: queue 0 (|-1| = 1); back up: Q0 = -1
//   step 2: queue 1 (1); Q1 = -1; pair 0 leads into 1: |-1 - 1 + 1| = 1, queued; Q0 = -2
//   step 3: queue 2 (10); Q2 = 10; pair 1: |-1 + 10 + 1| = 10: Q1 = 9; pair 0: Q0 = 8
TEST(PrioritizedSweeping, OneEpisodeSweepsTheGoalBackByHand) {
  ModelBasedLearner learner(Planning::kPrioritizedSweeping, chainSpec(1.0, 10),
                            StateEncoder(StateEncoding::kCell, 4, 1), 1, 1);
  Chain chain(learner);
  chain.begin();
  chain.step(1, -1.0);
  EXPECT_EQ(chain.q(0), -1.0);
  chain.step(2, -1.0);
  EXPECT_EQ(chain.q(1), -1.0);
  EXPECT_EQ(chain.q(0), -2.0);
  chain.step(3, 10.0, true);
  EXPECT_EQ(chain.q(2), 10.0);
  EXPECT_EQ(chain.q(1), 9.0);
  EXPECT_EQ(chain.q(0), 8.0);
  EXPECT_EQ(learner.backups(), 6);
  EXPECT_EQ(learner.model().predecessors(2), (std::vector<int>{1}));
  EXPECT_TRUE(learner.model().outcome(2).terminal);
}

// With one backup a step the queue decides, largest error first:
//   step 1: Q0 = -1.   step 2: Q1 = -1, pair 0 queued at 1 (budget spent).
//   step 3: pair 2 queued at 10 goes first: Q2 = 10; pair 1 queued at 10. Q = (-1, -1, 10).
//   episode 2, step 1: pair 0's error is still 1, not above its queued 1; pair 1 (10)
//   goes first: Q1 = 9, and pair 0 is queued again at |-1 + 9 + 1| = 9.
TEST(PrioritizedSweeping, TheLargestErrorIsBackedUpFirst) {
  ModelBasedLearner learner(Planning::kPrioritizedSweeping, chainSpec(1.0, 1),
                            StateEncoder(StateEncoding::kCell, 4, 1), 1, 1);
  Chain chain(learner);
  chain.begin();
  chain.step(1, -1.0);
  chain.step(2, -1.0);
  EXPECT_EQ(chain.q(0), -1.0);
  EXPECT_EQ(chain.q(1), -1.0);
  chain.step(3, 10.0, true);
  EXPECT_EQ(chain.q(0), -1.0);
  EXPECT_EQ(chain.q(1), -1.0);
  EXPECT_EQ(chain.q(2), 10.0);
  chain.begin(1);
  chain.step(1, -1.0);
  EXPECT_EQ(chain.q(0), -1.0);
  EXPECT_EQ(chain.q(1), 9.0);
  chain.step(2, -1.0);  // pair 0, queued at 9, is next: Q0 = -1 + 9 = 8
  EXPECT_EQ(chain.q(0), 8.0);
}

// Largest first, each pair once at its highest priority, ties to the higher pair index.
TEST(PairQueue, PopsLargestFirstAndHoldsEachPairOnce) {
  PairQueue queue(6);
  queue.raise(1, 0.5);
  queue.raise(4, 2.0);
  queue.raise(2, 0.5);
  queue.raise(1, 3.0);  // raised in place
  queue.raise(4, 1.0);  // lower: ignored
  queue.raise(5, 0.5);
  EXPECT_EQ(queue.size(), 4u);
  EXPECT_EQ(queue.priorityOf(4), 2.0);
  std::vector<int> order;
  while (!queue.empty()) order.push_back(queue.pop());
  EXPECT_EQ(order, (std::vector<int>{1, 4, 5, 2}));
  EXPECT_EQ(queue.priorityOf(1), 0.0);
  queue.raise(1, 0.25);  // queued again after its pop
  EXPECT_EQ(queue.pop(), 1);
}

// A row of 5 cells: the first measurement predicts every cell; the second takes the
// cells strictly nearer to it (cell 2 is as near to both and keeps the first's).
TEST(RadioEstimate, NearestMeasuredCellByHand) {
  RadioEstimate radio(Grid(5, 1, 100.0), 1);
  std::vector<int> flipped;
  radio.measure(0, true, flipped);
  EXPECT_EQ(flipped, (std::vector<int>{0, 1, 2, 3, 4}));
  flipped.clear();
  radio.measure(4, false, flipped);
  EXPECT_EQ(flipped, (std::vector<int>{4, 3}));
  for (int s = 0; s < 5; ++s) EXPECT_EQ(radio.predictedReliable(s), s <= 2) << s;
  flipped.clear();
  radio.measure(4, true, flipped);  // measured once
  EXPECT_TRUE(flipped.empty());
  EXPECT_TRUE(radio.measured(4));
  EXPECT_FALSE(radio.measured(3));
}

// A row of 4 cells of 100 m, the destination at (3, 0), no site within reach (every
// cell unreliable): moves pay -1, the destination 10, a refused move -10.
const char* const kRow = R"(name: row
area: {width_m: 400, height_m: 100, cell_size_m: 100}
sites: [{name: far, x_m: 5000, y_m: 50}]
start: [0, 0]
goal: [3, 0]
channel: {reliable_zone: {max_distance_m: 100}}
learning: {model: predicted, alpha: 1.0, planning_steps: 1000}
)";

TEST(PredictedModel, MovesAndPredecessorsByHand) {
  const Scenario row = parseScenario(kRow, "row.yaml");
  const PredictedModel model(row);
  const auto outcome = [&](int state, int action) {
    const LearnedModel::Outcome o = model.predict(state, action);
    return std::make_tuple(o.reward, o.next, o.terminal);
  };
  EXPECT_EQ(outcome(0, 0), std::make_tuple(-1.0, 1, false));   // E
  EXPECT_EQ(outcome(2, 0), std::make_tuple(10.0, 3, true));    // E into the destination
  EXPECT_EQ(outcome(0, 2), std::make_tuple(-10.0, 0, false));  // W off the grid
  EXPECT_EQ(outcome(1, 1), std::make_tuple(-10.0, 1, false));  // N off the grid
  std::vector<int> pairs;
  model.predecessors(1, pairs);  // E from 0, N and S refused at 1, W from 2
  EXPECT_EQ(pairs, (std::vector<int>{0 * 4 + 0, 1 * 4 + 1, 2 * 4 + 2, 1 * 4 + 3}));
  pairs.clear();
  model.predecessors(2, pairs);  // W from the destination (3) is not a move
  EXPECT_EQ(pairs, (std::vector<int>{1 * 4 + 0, 2 * 4 + 1, 2 * 4 + 3}));
}

// One real step (0 -> 1) is enough with predictions: the sweep runs over the predicted
// moves to the destination. Q(2, E) = 10, Q(1, E) = -1 + 10 = 9, Q(0, E) = -1 + 9 = 8,
// and refused Q(0, W) = -10 + 8 = -2. From what was tried alone Q(0, E) would be -1.
TEST(PrioritizedSweeping, PlansThroughPredictedMovesByHand) {
  const Scenario row = parseScenario(kRow, "row.yaml");
  Observation o;
  o.cell = 0;
  // The first seed whose tie-break flies east first (all Q are 0).
  std::uint64_t seed = 1;
  while (ModelBasedLearner(Planning::kPrioritizedSweeping, row.learning,
                           StateEncoder(StateEncoding::kCell, 4, 4), 4, seed, 1, {},
                           PredictedModel(row))
             .beginEpisode(0, 0, o) != 0)
    ++seed;
  ModelBasedLearner learner(Planning::kPrioritizedSweeping, row.learning,
                            StateEncoder(StateEncoding::kCell, 4, 4), 4, seed, 1, {},
                            PredictedModel(row));
  ASSERT_EQ(learner.beginEpisode(0, 0, o), 0);
  o.cell = 1;
  o.position = {1, 0};
  learner.observe(0, -1.0, o, false, false);
  EXPECT_EQ(learner.qTable().at(2, 0), 10.0);
  EXPECT_EQ(learner.qTable().at(1, 0), 9.0);
  EXPECT_EQ(learner.qTable().at(0, 0), 8.0);
  EXPECT_EQ(learner.qTable().at(0, 2), -2.0);
  EXPECT_EQ(learner.model().tried(), (std::vector<int>{0}));
  EXPECT_EQ(learner.stateValues()[3], 0.0);  // nothing is backed up from the destination
}

// The model holds what was tried, nothing else: an untried pair is unknown.
TEST(LearnedModel, HoldsOnlyTriedPairsAndTheirPredecessors) {
  LearnedModel model(4, 2);
  EXPECT_FALSE(model.known(model.pair(0, 1)));
  model.record(0, 1, -1.0, 2, false);
  model.record(3, 0, -1.0, 2, false);
  model.record(3, 0, -1.0, 2, false);  // again: no duplicate
  EXPECT_TRUE(model.known(model.pair(0, 1)));
  EXPECT_FALSE(model.known(model.pair(0, 0)));
  EXPECT_EQ(model.tried(), (std::vector<int>{1, 6}));
  EXPECT_EQ(model.predecessors(2), (std::vector<int>{1, 6}));
  model.record(3, 0, -2.0, 1, false);  // a new outcome moves the pair
  EXPECT_EQ(model.predecessors(2), (std::vector<int>{1}));
  EXPECT_EQ(model.predecessors(1), (std::vector<int>{6}));
  EXPECT_EQ(model.outcome(6).reward, -2.0);
}

// Potentials by hand on the corridor (tests/test_scenarios.h: goal (4, 1), rewards goal 10, move
// -1, reliable -0.3): c = 0.3. Standard moves: from (0, 1), d = 4, L = 1: 10 - 0.3 x 3 = 9.1. Kings
// moves from (0, 0) to (4, 1): d = 4 + (sqrt 2 - 1) = 3 + sqrt 2, L = sqrt 2: 10 - 0.3 x 3 = 9.1 as
// well; over the goal 0. An observation flying to (2, 1) instead (a mission's own
// destination): from (0, 1) d = 2, 10 - 0.3 x 1 = 9.7; the state's potential stays the
// scenario's.
TEST(Shaping, PotentialByHand) {
  Scenario s = parseScenario(test::kCorridorYaml, "corridor.yaml");
  s.learning.shaping = Shaping::kDistance;
  Observation o;
  o.goal = s.goal;
  o.position = {0, 1};
  EXPECT_DOUBLE_EQ(ShapingPotential(s).at(o), 9.1);
  o.goal = {2, 1};
  EXPECT_DOUBLE_EQ(ShapingPotential(s).at(o), 9.7);
  EXPECT_DOUBLE_EQ(ShapingPotential(s).atState(s.grid.index(o.position)), 9.1);
  o.goal = s.goal;
  o.position = {4, 1, 0};
  EXPECT_EQ(ShapingPotential(s).at(o), 0.0);
  s.actions = ActionSet::kKings;
  o.position = {0, 0};
  EXPECT_DOUBLE_EQ(ShapingPotential(s).at(o), 9.1);
  // shaped reward of a reliable step (1, 0) -> (2, 0) with gamma 1: -0.3 + Phi' - Phi
  Observation next;
  next.goal = s.goal;
  next.position = {2, 0};
  o.position = {1, 0};
  const ShapingPotential p(s);
  EXPECT_NEAR(p.shape(-0.3, p.at(o), next, false, 1.0), 0.0, 1e-12);
  s.learning.shaping = Shaping::kNone;
  EXPECT_EQ(ShapingPotential(s).at(o), 0.0);
  EXPECT_EQ(ShapingPotential(s).shape(-0.3, 0.0, next, false, 1.0), -0.3);
}

// The paper's map: both model-based learners fly the exact optimum's return, without
// shaping (seeded, so exact; measured: 10 of 10 seeds do).
TEST(ModelBasedLearners, ReachThePaperOptimum) {
  const Scenario paper = loadScenario(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/paper.yaml");
  const RadioMap radio = buildRadioMap(paper, *makeChannelModel(paper));
  const GridWorld world(paper, radio);
  const RunResult optimum = planOptimal(paper, world, 1);
  for (const char* algorithm : {"dyna_q", "prioritized_sweeping"}) {
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const RunResult run = trainLearner(algorithm, paper, world, seed);
      EXPECT_TRUE(run.greedy.stats.reached_goal) << algorithm << " seed " << seed;
      EXPECT_NEAR(run.greedy.stats.episode_return, optimum.greedy.stats.episode_return, 1e-9)
          << algorithm << " seed " << seed;
    }
  }
}

// Shaping keeps the optimal policy (Ng et al.'s theorem): on the corridor every learner
// still finds the known optimal path with it.
TEST(Shaping, KeepsTheCorridorsKnownOptimalPath) {
  Scenario corridor = parseScenario(test::kCorridorYaml, "corridor.yaml");
  corridor.learning.shaping = Shaping::kDistance;
  const RadioMap radio = buildRadioMap(corridor, *makeChannelModel(corridor));
  const GridWorld world(corridor, radio);
  const std::vector<Cell> straight = {{0, 1}, {1, 1}, {2, 1}, {3, 1}, {4, 1}};
  for (const char* algorithm :
       {"qlearning", "sarsa", "qlambda", "dyna_q", "prioritized_sweeping"}) {
    const RunResult run = trainLearner(algorithm, corridor, world, 1);
    EXPECT_EQ(run.greedy.path, straight) << algorithm;
    EXPECT_NEAR(run.greedy.stats.episode_return, 7.7, 1e-12) << algorithm;
  }
}

}  // namespace
}  // namespace skyroute
