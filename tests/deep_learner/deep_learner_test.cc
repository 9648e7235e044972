// The deep learners (DQN, PPO): their inputs and their update counts by hand, the known
// optimal paths of small maps for fixed seeds, the same bits twice, and their weights
// read back by Python's torch as a Python user would.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "deep_learner/dqn_learner.h"
#include "deep_learner/ppo_learner.h"
#include "federated/federation.h"
#include "learner/algorithms.h"
#include "learner/deep_inputs.h"
#include "learner/training.h"
#include "tests/apps/process_test_util.h"
#include "tests/test_scenarios.h"
#include "tests/test_world.h"

namespace skyroute {
namespace {

const std::vector<Cell> kCorridorPath = {{0, 1}, {1, 1}, {2, 1}, {3, 1}, {4, 1}};

// The corridor (5 x 3 cells, one site at (250, 250) m): the take-off cell (0, 1).
TEST(DeepInputs, TheTakeOffCellByHand) {
  test::TestWorld t(test::kCorridorYaml);
  const Observation o = t.world.reset(1);
  const DeepInputs inputs(t.scenario, t.world.stateCount(), t.world.actionCount());
  // 3 + 16 position codes + 2 offsets, reliable, one site's RSRP and RSRQ.
  ASSERT_EQ(inputs.size(), 24);
  std::vector<float> x(24);
  inputs.encode(o, x.data());
  EXPECT_FLOAT_EQ(x[0], -0.8f);  // 2 (0 + 0.5) / 5 - 1
  EXPECT_FLOAT_EQ(x[1], 0.0f);   // 2 (1 + 0.5) / 3 - 1
  EXPECT_FLOAT_EQ(x[2], 0.0f);   // one layer
  // x at u = 0.1 of the map's width: sin, cos of pi u, 2 pi u, 4 pi u, 8 pi u.
  const double pi = std::acos(-1.0);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(x[3 + 2 * k], std::sin(0.1 * pi * (1 << k)), 1e-6) << k;
    EXPECT_NEAR(x[4 + 2 * k], std::cos(0.1 * pi * (1 << k)), 1e-6) << k;
  }
  // y at u = 0.5: sin(pi / 2) = 1, cos = 0; sin(pi) = 0, cos = -1; sin(2 pi) = 0, cos = 1.
  EXPECT_NEAR(x[11], 1.0, 1e-6);
  EXPECT_NEAR(x[12], 0.0, 1e-6);
  EXPECT_NEAR(x[14], -1.0, 1e-6);
  EXPECT_NEAR(x[16], 1.0, 1e-6);
  EXPECT_FLOAT_EQ(x[19], 0.8f);  // the goal 4 cells east, over the longer side of 5
  EXPECT_FLOAT_EQ(x[20], 0.0f);
  EXPECT_FLOAT_EQ(x[21], -1.0f);  // (0, 1) is 224 m from the site: outside its 100 m zone
  ASSERT_EQ(o.link_count, 1);
  EXPECT_FLOAT_EQ(x[22], static_cast<float>((o.links[0].rsrp_dbm + 100.0) / 40.0));
  EXPECT_FLOAT_EQ(x[23], static_cast<float>((o.links[0].rsrq_db + 12.0) / 7.5));
  // The same cell in a world flying another mission, to (2, 0): the offsets are its.
  const Observation other = t.world.forMission({0, 1}, 0, {2, 0}).reset(1);
  EXPECT_EQ(other.goal, (Cell{2, 0}));
  inputs.encode(other, x.data());
  EXPECT_FLOAT_EQ(x[19], 0.4f);   // 2 cells east over 5
  EXPECT_FLOAT_EQ(x[20], -0.2f);  // 1 cell south
  EXPECT_FLOAT_EQ(x[0], -0.8f);
  // A state never flown has the reporting floors: (-140 + 100) / 40, (-19.5 + 12) / 7.5.
  inputs.encodeState(0, x.data());
  EXPECT_FLOAT_EQ(x[22], -1.0f);
  EXPECT_FLOAT_EQ(x[23], -1.0f);
  EXPECT_FLOAT_EQ(x[0], -0.8f);
  EXPECT_FLOAT_EQ(x[1], -2.0f / 3.0f);  // (0, 0): 2 (0.5) / 3 - 1
  EXPECT_FLOAT_EQ(x[19], 0.8f);         // a state's offsets are to the scenario's destination
  EXPECT_FLOAT_EQ(x[20], 0.2f);
  EXPECT_DOUBLE_EQ(deepRewardScale(t.scenario.rewards), 10.0);
}

// Trains `learner` for the scenario's episodes, as trainLearner does; the steps flown.
long long train(Learner& learner, GridWorld& world, const Scenario& scenario, std::uint64_t seed) {
  long long steps = 0;
  for (int episode = 0; episode < scenario.learning.episodes; ++episode) {
    int action = learner.beginEpisode(0, episode, world.reset(seed));
    while (action >= 0) {
      const StepResult step = world.step(action);
      action = learner.observe(0, step.reward, step.observation, step.terminated, step.truncated);
      ++steps;
    }
  }
  return steps;
}

// DQN's gradient steps: every train_every learner steps from warmup on (the replay then
// holds more than batch_size transitions): floor(S / 4) - floor(99 / 4) for S steps.
// PPO's updates: one per horizon steps, floor(S / 32). The classes are linked in here;
// the other tests build them by name, through the deep learners' module.
TEST(DeepLearners, UpdateCountsByHand) {
  test::TestWorld t(std::string(test::kCorridorYaml) +
                    "  deep: {warmup: 100, train_every: 4, batch_size: 16, horizon: 32}\n");
  t.scenario.learning.episodes = 30;
  const int states = t.world.stateCount(), actions = t.world.actionCount();
  DqnLearner dqn(t.scenario, states, actions, 1);
  const long long dqn_steps = train(dqn, t.world, t.scenario, 1);
  ASSERT_GT(dqn_steps, 100);
  EXPECT_EQ(dqn.updates(), dqn_steps / 4 - 99 / 4) << "after " << dqn_steps << " steps";
  PpoLearner ppo(t.scenario, states, actions, 1);
  const long long ppo_steps = train(ppo, t.world, t.scenario, 1);
  ASSERT_GT(ppo_steps, 100);
  EXPECT_EQ(ppo.updates(), ppo_steps / 32) << "after " << ppo_steps << " steps";
}

// Found by the second hostile sweep: the run's memory estimate left the replay memory
// out (a DQN run of replay_size 1e7 held 2.5 GB with no memory line, 1e8 was allowed at
// about 21 GB per seed). The planned bytes are what the built learners hold, and a
// replay memory of 1e7 transitions counts 1e7 of its slots (2 inputs of floats, an
// action, a return and a discount).
TEST(DeepLearners, TheMemoryEstimateIsWhatTheLearnersHold) {
  test::TestWorld t(std::string(test::kCorridorYaml) + "  deep: {replay_size: 3000}\n");
  const int states = t.world.stateCount(), actions = t.world.actionCount();
  EXPECT_EQ(DqnLearner::plannedMemoryBytes(t.scenario, states, actions),
            DqnLearner(t.scenario, states, actions, 1).memoryBytes());
  EXPECT_EQ(PpoLearner::plannedMemoryBytes(t.scenario, states, actions),
            PpoLearner(t.scenario, states, actions, 1).memoryBytes());
  test::TestWorld big(std::string(test::kCorridorYaml) + "  deep: {replay_size: 10000000}\n");
  const int width = DeepInputs(big.scenario, states, actions).size();
  const std::uint64_t slot = 2 * 4 * static_cast<std::uint64_t>(width) + sizeof(long) + 8;
  const std::uint64_t planned = DqnLearner::plannedMemoryBytes(big.scenario, states, actions);
  EXPECT_GE(planned, 10'000'000 * slot);
  EXPECT_LT(planned, 10'000'000 * slot + 10'000'000);
  const std::vector<LearnerSlot> one{{"dqn", 1}};
  EXPECT_GE(checkTrainingFits(big.scenario, one), planned);
}

// The corridor's only 4-step path, straight through the reliable cell (2, 1), returns
// 7.7; both learners fly it after 400 episodes, for each of three seeds.
TEST(DeepLearners, FlyTheCorridorsKnownOptimalPath) {
  test::TestWorld t(test::kCorridorYaml);
  for (const char* algorithm : {"dqn", "ppo"}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const RunResult run = trainLearner(algorithm, t.scenario, t.world, seed);
      EXPECT_EQ(run.greedy.path, kCorridorPath) << algorithm << " seed " << seed;
      EXPECT_NEAR(run.greedy.stats.episode_return, 7.7, 1e-12) << algorithm << " seed " << seed;
    }
  }
}

// The 3 x 3 hand map: around the no-fly centre, either way, through one reliable cell:
// -0.3 - 1 - 1 + 10 = 7.7 in 4 steps, the optimum; both learners fly it for three seeds.
TEST(DeepLearners, FlyAroundTheHandMapsNoFlyCellOnTheOptimum) {
  const Scenario hand = test::handScenario(
      "episode: {max_steps: 100}\n"
      "learning: {episodes: 300, epsilon: {start: 1.0, end: 0.01, decay_episodes: 200}}\n");
  const RadioMap radio = buildRadioMap(hand, *makeChannelModel(hand));
  const GridWorld world(hand, radio);
  for (const char* algorithm : {"dqn", "ppo"}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const RunResult run = trainLearner(algorithm, hand, world, seed);
      EXPECT_EQ(run.greedy.stats.steps, 4) << algorithm << " seed " << seed;
      EXPECT_NEAR(run.greedy.stats.episode_return, 7.7, 1e-12) << algorithm << " seed " << seed;
    }
  }
}

// A seed gives the same bits: the curve, the values and the network; another seed a
// different network.
TEST(DeepLearners, TheSameSeedGivesTheSameBits) {
  test::TestWorld t(test::kCorridorYaml);
  t.scenario.learning.episodes = 60;
  for (const char* algorithm : {"dqn", "ppo"}) {
    const RunResult a = trainLearner(algorithm, t.scenario, t.world, 7);
    const RunResult b = trainLearner(algorithm, t.scenario, t.world, 7);
    const RunResult c = trainLearner(algorithm, t.scenario, t.world, 8);
    ASSERT_EQ(a.curve.size(), b.curve.size());
    for (std::size_t i = 0; i < a.curve.size(); ++i) {
      EXPECT_EQ(a.curve[i].steps, b.curve[i].steps) << algorithm << " episode " << i;
      EXPECT_EQ(a.curve[i].episode_return, b.curve[i].episode_return) << algorithm;
      EXPECT_EQ(a.curve[i].epsilon, b.curve[i].epsilon) << algorithm;
    }
    EXPECT_EQ(a.state_values, b.state_values) << algorithm;
    EXPECT_FALSE(a.weights.empty()) << algorithm;
    EXPECT_TRUE(a.weights == b.weights) << algorithm;
    EXPECT_FALSE(a.weights == c.weights) << algorithm;
  }
}

// DQN federates its online network (federated/): what it shares is every parameter, as
// the floats they are; taking values up writes them (rounded to float). Two DQNs on the
// corridor exchanging every 50 episodes end holding the fleet's network, the same bytes
// in both, which a lone DQN's are not; both fly the corridor's optimum; the same bits
// again.
TEST(DeepLearners, DqnFederatesItsNetwork) {
  test::TestWorld t(test::kCorridorYaml);
  DqnLearner dqn(t.scenario, t.world.stateCount(), t.world.actionCount(), 1);
  EXPECT_TRUE(dqn.sharesNetwork());
  const std::vector<double> own = *dqn.sharedValues();
  ASSERT_GT(own.size(), 100u);
  std::vector<std::uint32_t> entries;
  std::vector<double> shifted;
  for (std::uint32_t i = 0; i < own.size(); i += 7) {
    entries.push_back(i);
    shifted.push_back(own[i] + 0.1);
  }
  dqn.adoptValues(entries, shifted);
  const std::vector<double> after = *dqn.sharedValues();
  for (std::size_t k = 0; k < entries.size(); ++k)
    EXPECT_EQ(after[entries[k]], static_cast<double>(static_cast<float>(shifted[k])));
  EXPECT_EQ(after[1], own[1]);  // not among the entries

  FederationSpec spec;
  spec.learners = 2;
  spec.round_episodes = 50;
  spec.rule = AggregationKind::kFedAvg;
  const FederatedResult a = trainFederated("dqn", t.scenario, t.world, 1, spec);
  ASSERT_EQ(a.learners.size(), 2u);
  EXPECT_FALSE(a.learners[0].weights.empty());
  EXPECT_TRUE(a.learners[0].weights == a.learners[1].weights);
  EXPECT_FALSE(a.learners[0].weights == trainLearner("dqn", t.scenario, t.world, 1).weights);
  for (const RunResult& run : a.learners) {
    EXPECT_EQ(run.greedy.path, kCorridorPath) << run.seed;
    EXPECT_NEAR(run.greedy.stats.episode_return, 7.7, 1e-12) << run.seed;
  }
  const FederatedResult b = trainFederated("dqn", t.scenario, t.world, 1, spec);
  EXPECT_TRUE(a.learners[1].weights == b.learners[1].weights);
  EXPECT_EQ(a.rounds.size(), b.rounds.size());
  // Each round's updates and the fleet's network travel as floats, 4 bytes a parameter.
  const auto parameters = static_cast<std::uint32_t>(own.size());
  for (const FederatedRound& round : a.rounds) {
    EXPECT_EQ(round.update_bytes, 2 * static_cast<long long>(wholeTableBytes(parameters, true)));
    EXPECT_EQ(round.fleet_bytes, static_cast<long long>(wholeTableBytes(parameters, true)));
  }
}

class DeepWeights : public test::TempDirTest {};

// Python's torch loads the state dict into the modules of docs/deep_learners.md and
// gives the learner's greedy action and state value on every cell of its greedy path.
TEST_F(DeepWeights, PythonTorchReadsThemBack) {
  test::TestWorld t(test::kCorridorYaml);
  t.scenario.learning.episodes = 100;
  const DeepInputs inputs(t.scenario, t.world.stateCount(), t.world.actionCount());
  for (const char* algorithm : {"dqn", "ppo"}) {
    const auto learner = makeLearner(algorithm, t.scenario, t.world, 1);
    train(*learner, t.world, t.scenario, 1);
    const std::string weights = (dir_ / (std::string(algorithm) + ".pt")).string();
    std::ofstream(weights, std::ios::binary) << learner->weights();
    // Per cell of the greedy path: the greedy action, V, then the inputs.
    const std::string rows = (dir_ / (std::string(algorithm) + ".csv")).string();
    const std::vector<double> values = learner->stateValues();
    {
      std::ofstream out(rows);
      out.precision(9);
      Observation o = t.world.reset(1);
      for (int step = 0; step < 20; ++step) {
        std::vector<float> x(static_cast<std::size_t>(inputs.size()));
        inputs.encode(o, x.data());
        const int action = learner->greedyAction(o);
        out << action << ',' << values[static_cast<std::size_t>(o.cell)];
        for (float v : x) out << ',' << v;
        out << '\n';
        const StepResult next = t.world.step(action);
        if (next.terminated) break;
        o = next.observation;
      }
    }
    const auto r = test::runCommand("/usr/bin/python3 " + std::string(SKYROUTE_SOURCE_DIR) +
                                    "/tests/deep_learner/read_weights.py " + algorithm + " " +
                                    weights + " " + rows);
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("rows agree"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace skyroute
