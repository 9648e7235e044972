// The lockstep batch protocol, run in one process, gives the same bits as the direct
// training loop; and parallel environments train one table.
#include "experiment/lockstep_runner.h"

#include <gtest/gtest.h>

#include "cellular_channel/link_responder.h"
#include "learner/algorithms.h"
#include "learner/training.h"
#include "sim_world/world_batch.h"
#include "tests/test_world.h"

namespace skyroute {
namespace {

const std::string kPaper = std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/paper.yaml";

void expectSameRun(const RunResult& a, const RunResult& b) {
  ASSERT_FALSE(a.state_values.empty());
  EXPECT_EQ(a.state_values, b.state_values) << a.algorithm << " seed " << a.seed;
  ASSERT_EQ(a.curve.size(), b.curve.size());
  for (std::size_t e = 0; e < a.curve.size(); ++e) {
    ASSERT_EQ(a.curve[e].episode, b.curve[e].episode);
    ASSERT_EQ(a.curve[e].episode_return, b.curve[e].episode_return) << "episode " << e;
    ASSERT_EQ(a.curve[e].steps, b.curve[e].steps);
    ASSERT_EQ(a.curve[e].coverage_reliability, b.curve[e].coverage_reliability);
    ASSERT_EQ(a.curve[e].epsilon, b.curve[e].epsilon);
  }
  EXPECT_EQ(a.greedy.path, b.greedy.path);
}

TEST(LockstepRunner, OneBatchOfManyLearnersEqualsSeparateDirectRuns) {
  Scenario scenario = loadScenario(kPaper);
  scenario.learning.episodes = 300;
  const RadioMap radio = buildRadioMap(scenario, *makeChannelModel(scenario));
  const GridWorld world(scenario, radio);
  const std::vector<LearnerSlot> slots = {
      {"qlearning", 1}, {"qlearning", 2}, {"sarsa", 1}, {"expected_sarsa", 4}};
  const auto batched = runLockstepInProcess(scenario, radio, slots, 1);
  ASSERT_EQ(batched.size(), slots.size());
  for (std::size_t i = 0; i < slots.size(); ++i) {
    expectSameRun(batched[i], trainLearner(slots[i].algorithm, scenario, world, slots[i].seed));
  }
}

TEST(LockstepRunner, ParallelEnvironmentsShareATableAndAreReproducible) {
  Scenario scenario = loadScenario(kPaper);
  scenario.learning.episodes = 400;
  const RadioMap radio = buildRadioMap(scenario, *makeChannelModel(scenario));
  const auto a = runLockstepInProcess(scenario, radio, {{"qlearning", 3}}, 8);
  const auto b = runLockstepInProcess(scenario, radio, {{"qlearning", 3}}, 8);
  expectSameRun(a[0], b[0]);
  ASSERT_EQ(a[0].curve.size(), 400u);  // the episode budget is shared by the 8 envs
  for (int e = 0; e < 400; ++e) EXPECT_EQ(a[0].curve[static_cast<std::size_t>(e)].episode, e);
  const GridWorld world(scenario, radio);
  const RunResult single = trainLearner("qlearning", scenario, world, 3);
  EXPECT_NE(a[0].state_values, single.state_values);  // interleaved updates differ from N = 1
}

// A learner answering all its environments of a tick in one call (as a Python batch
// callback does): here Q-learning's own calls, made env by env inside that one call.
class AnsweringTogether : public Learner {
 public:
  explicit AnsweringTogether(const LearnerSetup& s)
      : inner_(makeLearner("qlearning", s.scenario, s.world, s.seed, s.envs)) {}
  bool answersTogether() const override { return true; }
  std::vector<int> answerTogether(const std::vector<const EnvTick*>& ticks) override {
    ++calls_;
    std::vector<int> answers(ticks.size(), 0);
    for (std::size_t env = 0; env < ticks.size(); ++env) {
      const EnvTick* t = ticks[env];
      if (!t) {
        ++idle_rows_;
        continue;
      }
      const int e = static_cast<int>(env);
      answers[env] =
          t->begins ? inner_->beginEpisode(e, t->episode, t->observation)
                    : inner_->observe(e, t->reward, t->observation, t->terminated, t->truncated);
    }
    return answers;
  }
  int envs() const override { return inner_->envs(); }
  int beginEpisode(int, int, const Observation&) override { throw std::logic_error("not called"); }
  int observe(int, double, const Observation&, bool, bool) override {
    throw std::logic_error("not called");
  }
  int greedyAction(const Observation& o) const override { return inner_->greedyAction(o); }
  double explorationRate(int env) const override { return inner_->explorationRate(env); }
  std::vector<double> stateValues() const override { return inner_->stateValues(); }
  std::uint64_t memoryBytes() const override { return inner_->memoryBytes(); }

  static inline long long calls_ = 0, idle_rows_ = 0;

 private:
  std::unique_ptr<Learner> inner_;
};

TEST(LockstepRunner, ALearnerAnsweringATickInOneCallGivesTheBitsOfOneCallPerEnvironment) {
  Scenario scenario = loadScenario(kPaper);
  scenario.learning.episodes = 203;  // 203 = 4 x 50 + 3: the last tick leaves slots idle
  const RadioMap radio = buildRadioMap(scenario, *makeChannelModel(scenario));
  registerLearner("together",
                  [](const LearnerSetup& s) { return std::make_unique<AnsweringTogether>(s); });
  const auto each = runLockstepInProcess(scenario, radio, {{"qlearning", 5}}, 4);
  const auto together = runLockstepInProcess(scenario, radio, {{"together", 5}}, 4);
  clearRegisteredLearners();
  expectSameRun(each[0], together[0]);
  EXPECT_EQ(together[0].algorithm, "together");
  EXPECT_GT(AnsweringTogether::calls_, 0);
  EXPECT_GT(AnsweringTogether::idle_rows_, 0);  // the slots done before the others
}

TEST(WorldBatch, RefusesActionsOutsideTheSetAndBatchesOfTheWrongSize) {
  test::TestWorld t(std::string(R"(name: t
area: {width_m: 300, height_m: 300, cell_size_m: 100}
sites: [{name: A, x_m: 50, y_m: 50}]
start: [0, 0]
goal: [2, 2]
)"));
  WorldBatch batch(t.world, {1, 2});
  EXPECT_THROW(batch.begin({0, {kActionReset}}), std::invalid_argument);
  const LinkQuery query = batch.begin({0, {kActionReset, kActionIdle}});
  EXPECT_EQ(query.cells, (std::vector<std::int32_t>{0, -1}));
  const ObservationBatch obs = batch.finish(answerLinkQuery(query, t.radio));
  EXPECT_EQ(obs.flags[0], kAfterReset | kReliable);
  EXPECT_EQ(obs.flags[1], kIdle);
  EXPECT_THROW(batch.begin({1, {7, kActionIdle}}), std::invalid_argument);
  EXPECT_THROW(answerLinkQuery({1, {9}}, t.radio), std::invalid_argument);
}

}  // namespace
}  // namespace skyroute
