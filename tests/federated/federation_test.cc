// Federated training in one process: a federation of one is the learner alone, the same
// seed gives the same bits, every learner ends on the fleet's values, bad updates are
// dropped and counted, and the robust rules resist a learner sending garbage.
#include "federated/federation.h"

#include <cmath>

#include <gtest/gtest.h>

#include "cellular_channel/channel_model.h"

#include "common/error.h"
#include "common/seeds.h"
#include "federated/held_out.h"
#include "federated/poisoning.h"
#include "learner/training.h"
#include "planner/exact_optimum.h"
#include "tests/test_scenarios.h"
#include "tests/test_world.h"

namespace skyroute {
namespace {

FederationSpec spec(int learners, int round_episodes, AggregationKind rule, double trim = 0.2,
                    int round_steps = 0) {
  FederationSpec s;
  s.learners = learners;
  s.round_episodes = round_episodes;
  s.round_steps = round_steps;
  s.rule = rule;
  s.trim = trim;
  return s;
}

void expectSameRun(const RunResult& a, const RunResult& b) {
  ASSERT_EQ(a.curve.size(), b.curve.size());
  for (std::size_t e = 0; e < a.curve.size(); ++e) {
    EXPECT_EQ(a.curve[e].episode_return, b.curve[e].episode_return) << e;
    EXPECT_EQ(a.curve[e].steps, b.curve[e].steps) << e;
  }
  EXPECT_EQ(a.greedy.path, b.greedy.path);
  EXPECT_EQ(a.state_values, b.state_values);
}

class FederationOfOne : public ::testing::TestWithParam<const char*> {};

TEST_P(FederationOfOne, TrainsBitForBitAsTheLearnerAlone) {
  const test::TestWorld t(test::kCorridorYaml);
  const RunResult alone = trainLearner(GetParam(), t.scenario, t.world, 7);
  for (const Named<AggregationKind>& rule : kAggregationNames) {
    const FederatedResult one =
        trainFederated(GetParam(), t.scenario, t.world, 7, spec(1, 7, rule.value));
    ASSERT_EQ(one.learners.size(), 1u);
    expectSameRun(one.learners[0], alone);
    EXPECT_EQ(one.rounds.size(), 58u);  // 400 episodes in rounds of 7
    EXPECT_EQ(one.rounds.back().episodes, 400);
    // Rounds of 13 steps, episodes carried from one round into the next.
    const FederatedResult steps =
        trainFederated(GetParam(), t.scenario, t.world, 7, spec(1, 7, rule.value, 0.2, 13));
    expectSameRun(steps.learners[0], alone);
    long long flown = 0;
    for (const EpisodeRecord& e : alone.curve) flown += e.steps;
    EXPECT_EQ(static_cast<long long>(steps.rounds.size()), (flown + 12) / 13);
  }
}

INSTANTIATE_TEST_SUITE_P(Tabular, FederationOfOne,
                         ::testing::Values("qlearning", "sarsa_lambda", "dyna_q",
                                           "prioritized_sweeping"));

TEST(Federation, TheSameSeedGivesTheSameBitsAndEveryLearnerEndsOnTheFleetsValues) {
  const test::TestWorld t(test::kCorridorYaml);
  const FederationSpec three = spec(3, 10, AggregationKind::kVisitWeighted);
  const FederatedResult a = trainFederated("prioritized_sweeping", t.scenario, t.world, 5, three);
  const FederatedResult b = trainFederated("prioritized_sweeping", t.scenario, t.world, 5, three);
  ASSERT_EQ(a.learners.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    expectSameRun(a.learners[k], b.learners[k]);
    EXPECT_EQ(a.learners[k].seed, federatedLearnerSeed(5, static_cast<int>(k)));
    // The last round's fleet values were taken up by all.
    EXPECT_EQ(a.learners[k].state_values, a.learners[0].state_values);
  }
  EXPECT_EQ(federatedLearnerSeed(5, 0), 5u);
  EXPECT_NE(a.learners[1].seed, a.learners[2].seed);
  // Their own flights differ: each explored with its own seed.
  EXPECT_NE(a.learners[1].curve[0].episode_return + a.learners[1].curve[1].episode_return,
            a.learners[2].curve[0].episode_return + a.learners[2].curve[1].episode_return);
  EXPECT_EQ(a.dropped, 0);
  // The corridor's optimum, 7.7, for every learner.
  for (const RunResult& r : a.learners) EXPECT_NEAR(r.greedy.stats.episode_return, 7.7, 1e-9);
  // Exchanging every 5 steps, within episodes, as well.
  const FederationSpec often = spec(3, 10, AggregationKind::kMinimum, 0.2, 5);
  const FederatedResult c = trainFederated("prioritized_sweeping", t.scenario, t.world, 5, often);
  const FederatedResult d = trainFederated("prioritized_sweeping", t.scenario, t.world, 5, often);
  for (std::size_t k = 0; k < 3; ++k) {
    expectSameRun(c.learners[k], d.learners[k]);
    EXPECT_NEAR(c.learners[k].greedy.stats.episode_return, 7.7, 1e-9);
  }
}

// The heterogeneous case: learner 1 takes off from (0, 2), learner 0 from the scenario's
// (0, 1), both to (4, 1); each ends on its own mission's optimum, which the planner gives.
TEST(Federation, LearnersOfTheirOwnTakeOffsEachLearnTheirOwnMission) {
  const test::TestWorld t(test::kCorridorYaml);
  const std::vector<Cell> takeoffs = {t.scenario.start, Cell{0, 2}};
  const std::vector<std::vector<Mission>> missions = {{{"A", takeoffs[0], t.scenario.goal}},
                                                      {{"B", takeoffs[1], t.scenario.goal}}};
  const FederatedResult r =
      trainFederated("prioritized_sweeping", t.scenario, t.world, 2,
                     spec(2, 10, AggregationKind::kMinimum), {{}, 0, {}, missions, {}});
  for (std::size_t k = 0; k < 2; ++k) {
    Scenario own = t.scenario;
    own.start = takeoffs[k];
    const GridWorld world = t.world.forMission(takeoffs[k], 0, t.scenario.goal);
    const Rollout optimum = planOptimal(own, world, 1).greedy;
    EXPECT_EQ(r.learners[k].greedy.path.front(), optimum.path.front()) << k;
    EXPECT_EQ(r.learners[k].greedy.stats.episode_return, optimum.stats.episode_return) << k;
  }
  EXPECT_THROW(trainFederated("prioritized_sweeping", t.scenario, t.world, 2,
                              spec(3, 10, AggregationKind::kMinimum), {{}, 0, {}, missions, {}}),
               UsageError);
  // A table does not see the destination: a mission to another one is refused.
  const std::vector<std::vector<Mission>> elsewhere = {missions[0],
                                                       {{"C", takeoffs[1], Cell{3, 2}}}};
  EXPECT_THROW(trainFederated("prioritized_sweeping", t.scenario, t.world, 2,
                              spec(2, 10, AggregationKind::kMinimum), {{}, 0, {}, elsewhere, {}}),
               UsageError);
}

// A learner of missions A, (0, 1) -> (4, 1), and B, (3, 1) -> (4, 1), flies A in its even
// episodes and B in its odd ones, by steps as by episodes: an A episode takes at least 4
// steps (the destination is 4 cells east), a B episode as few as 1, and the learned ones
// do. Its held-out route is flown on the mission given, C from (1, 1): 3 steps east.
TEST(Federation, ALearnerFliesItsMissionsInTurnAndAHeldOutOneOnDemand) {
  const test::TestWorld t(test::kCorridorYaml);
  const std::vector<std::vector<Mission>> missions = {
      {{"A", t.scenario.start, t.scenario.goal}, {"B", Cell{3, 1}, t.scenario.goal}}};
  const std::vector<Mission> held_out = {{"C", Cell{1, 1}, t.scenario.goal}};
  for (const int round_steps : {0, 13}) {
    const FederatedResult r = trainFederated(
        "prioritized_sweeping", t.scenario, t.world, 3,
        spec(1, 10, AggregationKind::kFedAvg, 0.2, round_steps), {{}, 0, {}, missions, held_out});
    const std::vector<EpisodeRecord>& curve = r.learners[0].curve;
    ASSERT_EQ(curve.size(), 400u);
    int short_b = 0;
    for (std::size_t e = 0; e < curve.size(); ++e) {
      if (e % 2 == 0) {
        EXPECT_GE(curve[e].steps, 4) << e;
      }
      short_b += e % 2 == 1 && curve[e].steps < 4 ? 1 : 0;
    }
    EXPECT_GT(short_b, 150) << round_steps;
    EXPECT_EQ(curve.back().steps, 1) << round_steps;
    EXPECT_EQ(r.learners[0].greedy.path.front(), t.scenario.start);  // its first mission's
    ASSERT_EQ(r.held_out.size(), 1u);
    ASSERT_EQ(r.held_out[0].size(), 1u);
    EXPECT_EQ(r.held_out[0][0].path, (std::vector<Cell>{{1, 1}, {2, 1}, {3, 1}, {4, 1}}));
  }
}

// learning.federation.missions: fleet deals the fleet's missions out to the learners in
// turn: A, C to learner 0, B to learner 1; more learners than missions are refused.
TEST(Federation, TheFleetsMissionsAreDealtToTheLearners) {
  Scenario s = test::tinyScenario(
      "fleet:\n  missions:\n    - {id: A, start: [0, 0], goal: [3, 2]}\n"
      "    - {id: B, start: [3, 0], goal: [0, 2]}\n"
      "    - {id: C, start: [0, 2], goal: [3, 0]}\n");
  EXPECT_TRUE(federationMissions(s, 2).empty());  // missions: scenario, the default
  s.learning.federation.missions = FederationMissions::kFromFleet;
  const std::vector<std::vector<Mission>> dealt = federationMissions(s, 2);
  ASSERT_EQ(dealt.size(), 2u);
  ASSERT_EQ(dealt[0].size(), 2u);
  EXPECT_EQ(dealt[0][0].id, "A");
  EXPECT_EQ(dealt[0][1].id, "C");
  ASSERT_EQ(dealt[1].size(), 1u);
  EXPECT_EQ(dealt[1][0].id, "B");
  EXPECT_THROW(federationMissions(s, 4), UsageError);
}

// Optima -10, -20, -5; routes of -11 (a gap of -10 %), one that does not arrive, and -5
// (0 %): 2 of 3 reached, mean gap -5 %, worst -10 %, one within 5 %.
TEST(HeldOut, ScoresByHand) {
  std::vector<Rollout> flown(3);
  flown[0].stats.reached_goal = flown[2].stats.reached_goal = true;
  flown[0].stats.episode_return = -11.0;
  flown[1].stats.episode_return = -1.0;  // not reached: not counted
  flown[2].stats.episode_return = -5.0;
  const HeldOutScore s = scoreHeldOut(flown, {-10.0, -20.0, -5.0});
  EXPECT_EQ(s.missions, 3);
  EXPECT_EQ(s.reached, 2);
  EXPECT_DOUBLE_EQ(s.mean_gap_percent, -5.0);
  EXPECT_DOUBLE_EQ(s.worst_gap_percent, -10.0);
  EXPECT_EQ(s.within_5_percent, 1);
  EXPECT_THROW(scoreHeldOut(flown, {-1.0}), std::invalid_argument);
}

TEST(Federation, AnUpdateOfTheWrongShapeOrNotFiniteIsCountedAndDroppedNeverApplied) {
  const test::TestWorld t(test::kCorridorYaml);
  const FederatedResult honest = trainFederated("prioritized_sweeping", t.scenario, t.world, 3,
                                                spec(2, 50, AggregationKind::kFedAvg));
  for (Poison poison : {Poison::kWrongShape, Poison::kNotFinite}) {
    Rng rng(1);
    const auto tamper = [&](std::uint32_t learner, std::string& update) {
      if (learner == 2) poisonUpdate(update, poison, rng);
    };
    const FederatedResult r =
        trainFederated("prioritized_sweeping", t.scenario, t.world, 3,
                       spec(3, 50, AggregationKind::kFedAvg), {{}, 0, tamper, {}, {}});
    // Every one of learner 2's 8 updates dropped; learners 0 and 1 fly and share as a
    // federation of two: their flights, and the fleet's values, are the honest pair's.
    EXPECT_EQ(r.dropped, 8);
    for (std::size_t k = 0; k < 2; ++k) expectSameRun(r.learners[k], honest.learners[k]);
  }
}

// Five learners on the paper's map, the fifth publishing garbage every round: with the
// robust rules every honest learner ends within 5 % of the optimum, with plain or
// visit-weighted averaging (whose weights the liar inflates) and the minimum none does.
TEST(Federation, TheRobustRulesKeepEveryHonestLearnerNearTheOptimumDespiteALiar) {
  Scenario scenario = loadScenario(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/paper.yaml");
  scenario.learning.episodes = 200;
  const RadioMap radio = buildRadioMap(scenario, *makeChannelModel(scenario));
  const GridWorld world(scenario, radio);
  const double optimum = planOptimal(scenario, world, 1).greedy.stats.episode_return;
  const auto honestWithin = [&](AggregationKind rule) {
    Rng liar(9, "test.poison");
    const auto tamper = [&](std::uint32_t learner, std::string& update) {
      if (learner == 4) poisonUpdate(update, Poison::kGarbage, liar);
    };
    const FederatedResult r = trainFederated("prioritized_sweeping", scenario, world, 1,
                                             spec(5, 10, rule), {{}, 0, tamper, {}, {}});
    int within = 0;
    for (int k = 0; k < 4; ++k) {
      const EpisodeStats& s = r.learners[static_cast<std::size_t>(k)].greedy.stats;
      within += s.reached_goal && s.episode_return >= optimum - 0.05 * std::fabs(optimum);
    }
    EXPECT_EQ(r.dropped, 0) << nameOf(kAggregationNames, rule);  // garbage, but well formed
    return within;
  };
  EXPECT_EQ(honestWithin(AggregationKind::kMedian), 4);
  EXPECT_EQ(honestWithin(AggregationKind::kTrimmedMean), 4);
  EXPECT_EQ(honestWithin(AggregationKind::kFedAvg), 0);
  EXPECT_EQ(honestWithin(AggregationKind::kVisitWeighted), 0);
  EXPECT_EQ(honestWithin(AggregationKind::kMinimum), 0);
}

TEST(Aggregator, RefusesAnUpdateOfAnotherRoundAndChangedEntriesFromAStranger) {
  Aggregator aggregator(2, makeAggregationRule("fedavg"));
  const std::vector<std::uint32_t> visits = {1, 1};
  EXPECT_FALSE(aggregator.receive(encodeUpdate(updateOf(0, 1, 5, {1.0, 2.0}, visits, {}, {}))));
  EXPECT_NE(aggregator.lastDropReason().find("an update of round 1 in round 0"), std::string::npos);
  EXPECT_FALSE(
      aggregator.receive(encodeUpdate(updateOf(0, 0, 5, {1.0, 2.0}, visits, {1.0, 0.0}, visits))));
  EXPECT_NE(aggregator.lastDropReason().find("not heard of before"), std::string::npos);
  EXPECT_EQ(aggregator.dropped(), 2);
  EXPECT_TRUE(aggregator.publish().empty());
  EXPECT_TRUE(aggregator.receive(encodeUpdate(updateOf(0, 0, 5, {1.0, 2.0}, visits, {}, {}))));
  EXPECT_TRUE(aggregator.receive(encodeUpdate(updateOf(1, 0, 15, {5.0, 6.0}, visits, {}, {}))));
  const ModelUpdate fleet = decodeUpdate(aggregator.publish(), 2);
  EXPECT_EQ(fleet.learner, kFleet);
  // (5 x 1 + 15 x 5) / 20 = 4, (5 x 2 + 15 x 6) / 20 = 5.
  EXPECT_EQ(fleet.values, (std::vector<double>{4.0, 5.0}));
  EXPECT_EQ(fleet.visits, (std::vector<std::uint32_t>{2, 2}));  // the learners' together
  EXPECT_EQ(aggregator.round(), 1u);
}

TEST(Federation, ALearnerThatCannotShareItsValuesIsRefused) {
  const test::TestWorld t(test::kCorridorYaml);
  EXPECT_THROW(trainFederated("prioritized_sweeping", t.scenario, t.world, 1,
                              spec(0, 10, AggregationKind::kFedAvg)),
               UsageError);
  EXPECT_THROW(trainFederated("prioritized_sweeping", t.scenario, t.world, 1,
                              spec(2, 10, AggregationKind::kTrimmedMean, 0.5)),
               UsageError);
}

}  // namespace
}  // namespace skyroute
