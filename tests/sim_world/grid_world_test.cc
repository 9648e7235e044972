// The reward table, move semantics and episode metrics on a hand-built 3 x 3 grid.
#include "sim_world/grid_world.h"

#include <cmath>

#include <gtest/gtest.h>

#include "cellular_channel/channel_model.h"
#include "tests/test_scenarios.h"
#include "tests/test_world.h"

namespace skyroute {
namespace {

constexpr int kE = 0, kN = 1, kW = 2, kNE = 4;  // kMoves order

struct HandWorld : test::TestWorld {
  explicit HandWorld(const std::string& extra)
      : TestWorld(std::string(test::kHandYaml) + extra, "hand.yaml") {}
};

TEST(GridWorld, ResetObservesTheTakeOffCell) {
  HandWorld h("");
  const Observation o = h.world.reset(1);
  EXPECT_EQ(o.cell, 0);
  EXPECT_EQ(o.position, (Cell{0, 0}));
  EXPECT_EQ(o.heading, -1);
  EXPECT_EQ(o.speed_mps, 0.0);
  EXPECT_TRUE(o.reliable);
  EXPECT_EQ(o.serving_site, 0);
  ASSERT_EQ(o.link_count, 1);  // three neighbours asked for, one site exists
  EXPECT_EQ(o.links[0].site, 0);
  EXPECT_EQ(o.links[0].distance_m, 0.0);
}

TEST(GridWorld, RewardTableOnAHandBuiltEpisode) {
  HandWorld h("no_fly: [[1, 1]]\nepisode: {max_steps: 6}\n");
  GridWorld& w = h.world;
  w.reset(1);

  StepResult r = w.step(kW);  // off the grid: refused, -10, stays
  EXPECT_EQ(r.reward, -10.0);
  EXPECT_TRUE(r.invalid);
  EXPECT_EQ(r.observation.position, (Cell{0, 0}));
  EXPECT_EQ(r.observation.speed_mps, 0.0);

  r = w.step(kE);  // to (1, 0), reliable: -0.3
  EXPECT_DOUBLE_EQ(r.reward, -0.3);
  EXPECT_EQ(r.observation.position, (Cell{1, 0}));
  EXPECT_EQ(r.observation.heading, kE);
  EXPECT_EQ(r.observation.speed_mps, 15.0);

  r = w.step(kN);  // into the no-fly cell (1, 1): refused, -10, heading kept
  EXPECT_EQ(r.reward, -10.0);
  EXPECT_TRUE(r.invalid);
  EXPECT_EQ(r.observation.position, (Cell{1, 0}));
  EXPECT_EQ(r.observation.heading, kE);

  r = w.step(kE);  // to (2, 0), 200 m from A: -1
  EXPECT_EQ(r.reward, -1.0);
  EXPECT_FALSE(r.observation.reliable);
  r = w.step(kN);  // (2, 1): -1
  EXPECT_EQ(r.reward, -1.0);
  EXPECT_FALSE(r.terminated);

  r = w.step(kN);  // the destination on the last allowed step: +10, terminated, not truncated
  EXPECT_EQ(r.reward, 10.0);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_TRUE(w.done());

  const EpisodeStats& s = w.stats();
  EXPECT_EQ(s.steps, 6);
  EXPECT_NEAR(s.episode_return, -12.3, 1e-12);
  EXPECT_DOUBLE_EQ(s.length_m, 400.0);
  // Only the first segment, (50,50)-(150,50), lies in the 100 m disc around (50, 50).
  EXPECT_DOUBLE_EQ(s.reliable_length_m, 100.0);
  EXPECT_DOUBLE_EQ(s.coverageReliability(), 0.25);
  EXPECT_TRUE(s.reached_goal);
  EXPECT_THROW(w.step(kE), std::logic_error);
}

// A move refused because another UAV holds the airspace (fleet_learning/): the UAV
// stays, pays rewards.invalid as for a no-fly move, and the step counts.
TEST(GridWorld, ARefusedMoveStaysAndPaysAsANoFlyMove) {
  HandWorld h("episode: {max_steps: 2}\n");
  GridWorld& w = h.world;
  w.reset(1);
  StepResult r = w.refuse();
  EXPECT_EQ(r.reward, -10.0);
  EXPECT_TRUE(r.invalid);
  EXPECT_FALSE(r.truncated);
  EXPECT_EQ(r.observation.position, (Cell{0, 0}));
  EXPECT_EQ(r.observation.speed_mps, 0.0);
  EXPECT_TRUE(w.lastTransition().invalid);
  EXPECT_EQ(w.stats().steps, 1);
  r = w.step(kE);  // the world goes on from where it stayed
  EXPECT_EQ(r.observation.position, (Cell{1, 0}));
  EXPECT_TRUE(r.truncated);
  EXPECT_THROW(w.refuse(), std::logic_error);
}

TEST(GridWorld, TruncatesAtTheStepLimit) {
  HandWorld h("episode: {max_steps: 3}\n");
  h.world.reset(1);
  EXPECT_FALSE(h.world.step(kW).truncated);
  EXPECT_FALSE(h.world.step(kW).truncated);
  const StepResult r = h.world.step(kW);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_EQ(h.world.stats().episode_return, -30.0);
  EXPECT_EQ(h.world.stats().length_m, 0.0);
  EXPECT_EQ(h.world.stats().coverageReliability(), 0.0);
}

TEST(GridWorld, DiagonalMovesAreSqrt2Long) {
  HandWorld h("actions: kings\n");
  h.world.reset(1);
  const StepResult r = h.world.step(kNE);  // (0,0) -> (1,1), not reliable
  EXPECT_EQ(r.observation.position, (Cell{1, 1}));
  EXPECT_DOUBLE_EQ(r.reward, -std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(h.world.stats().length_m, 100.0 * std::sqrt(2.0));
  // (50,50)-(150,150) leaves the 100 m disc at t = 1/sqrt(2): 100 m of 141.4 m inside.
  EXPECT_NEAR(h.world.stats().reliable_length_m, 100.0, 1e-9);
  EXPECT_NEAR(h.world.stats().coverageReliability(), 1.0 / std::sqrt(2.0), 1e-12);
}

TEST(GridWorld, DiagonalIntoTheReliableZoneCostsSqrt2TimesTheReliableRate) {
  HandWorld h("actions: kings\n");
  h.world.reset(1);
  h.world.step(kE);                      // (1, 0), reliable: -0.3
  const StepResult r = h.world.step(5);  // NW to (0, 1), reliable
  EXPECT_EQ(r.observation.position, (Cell{0, 1}));
  EXPECT_DOUBLE_EQ(r.reward, -0.3 * std::sqrt(2.0));
  // (150,50)-(50,150): both ends 100 m from A, the middle 70.7 m: wholly inside.
  EXPECT_NEAR(h.world.stats().reliable_length_m, 100.0 + 100.0 * std::sqrt(2.0), 1e-9);
  EXPECT_DOUBLE_EQ(h.world.stats().coverageReliability(), 1.0);
}

TEST(GridWorld, ActionsOutsideTheSetAreRefused) {
  HandWorld h("");
  h.world.reset(1);
  EXPECT_THROW(h.world.step(4), std::out_of_range);  // a diagonal under `standard`
  EXPECT_THROW(h.world.step(-1), std::out_of_range);
}

}  // namespace
}  // namespace skyroute

namespace skyroute {
namespace {

// Two layers over the hand-built grid: 50 m (in the site's 100 m zone, below the 85 m
// limit) and 100 m (above it: no reliable zone). standard_3d: E N W S, then UP, DOWN.
constexpr int kUp = 4, kDown = 5;

TEST(GridWorldLayers, ClimbsAndDescentsCostTheirMetresAndCountTheirCoverage) {
  HandWorld h("flight: {altitudes_m: [50, 100]}\nactions: standard_3d\n");
  GridWorld& w = h.world;
  EXPECT_EQ(w.stateCount(), 18);
  EXPECT_EQ(w.layerCount(), 2);
  EXPECT_EQ(w.actionCount(), 6);
  w.reset(1);

  StepResult r = w.step(kUp);  // 50 m up at -0.01 a metre
  EXPECT_EQ(r.reward, -0.01 * 50.0);
  EXPECT_EQ(r.observation.cell, 9);
  EXPECT_EQ(r.observation.position, (Cell{0, 0, 1}));
  EXPECT_EQ(r.observation.heading, kUp);
  EXPECT_FALSE(r.observation.reliable);  // 100 m is above the zone's 85 m
  // Half the climb in the zone: the mean of the two layers' flags (1 and 0).
  EXPECT_EQ(w.lastTransition().reliable_length_m, 25.0);
  EXPECT_EQ(w.lastTransition().length_m, 50.0);

  r = w.step(kUp);  // no layer above: refused, stays
  EXPECT_TRUE(r.invalid);
  EXPECT_EQ(r.reward, -10.0);
  EXPECT_EQ(r.observation.cell, 9);

  r = w.step(kDown);  // 50 m down at -0.004 a metre
  EXPECT_EQ(r.reward, -0.004 * 50.0);
  EXPECT_EQ(r.observation.position, (Cell{0, 0, 0}));
  EXPECT_TRUE(r.observation.reliable);
  EXPECT_EQ(w.stats().length_m, 100.0);
  EXPECT_EQ(w.stats().reliable_length_m, 50.0);
}

TEST(GridWorldLayers, TheDestinationIsReachedInAnyLayer) {
  HandWorld h("flight: {altitudes_m: [50, 100], start_altitude_m: 100}\nactions: standard_3d\n");
  GridWorld& w = h.world;
  EXPECT_EQ(w.reset(1).position, (Cell{0, 0, 1}));
  for (const int a : {kE, kE, kN}) EXPECT_FALSE(w.step(a).terminated);
  const StepResult last = w.step(kN);  // into (2, 2) at 100 m
  EXPECT_TRUE(last.terminated);
  EXPECT_EQ(last.reward, 10.0);
  EXPECT_EQ(last.observation.position, (Cell{2, 2, 1}));
  EXPECT_TRUE(w.isGoal(8) && w.isGoal(17) && !w.isGoal(7));
}

TEST(GridWorldLayers, NoFlyCellsAreNoFlyInEveryLayer) {
  HandWorld h("flight: {altitudes_m: [50, 100]}\nactions: standard_3d\nno_fly: [[1, 0]]\n");
  EXPECT_TRUE(h.world.isNoFly(1));
  EXPECT_TRUE(h.world.isNoFly(10));
  EXPECT_TRUE(h.world.transition(9, 0).invalid);  // east from (0, 0) at 100 m
}

}  // namespace
}  // namespace skyroute

namespace skyroute {
namespace {

void expectSameTable(const GridWorld& built, const GridWorld& derived) {
  for (int state = 0; state < built.stateCount(); ++state) {
    for (int a = 0; a < built.actionCount(); ++a) {
      const Transition& x = built.transition(state, a);
      const Transition& y = derived.transition(state, a);
      ASSERT_TRUE(x.next == y.next && x.reward == y.reward && x.reaches_goal == y.reaches_goal &&
                  x.invalid == y.invalid && x.length_m == y.length_m &&
                  x.reliable_length_m == y.reliable_length_m && x.energy_j == y.energy_j)
          << "state " << state << " action " << a;
    }
  }
}

// A world made for another mission from a built one is the world built for it, bit for
// bit, on the paper's map (three missions, one of them reaching the old destination);
// so is one world turned in place from mission to mission, and the built one it was
// copied from stays as it was.
TEST(GridWorld, ForMissionIsTheWorldBuiltForThatMission) {
  Scenario s = loadScenario(SKYROUTE_SOURCE_DIR "/scenarios/paper.yaml");
  const RadioMap radio = buildRadioMap(s, *makeChannelModel(s));
  const GridWorld base(s, radio);
  GridWorld turned = base;
  for (const auto& [start, goal] :
       {std::pair<Cell, Cell>{{38, 13}, {1, 2}}, std::pair<Cell, Cell>{{10, 0}, {24, 15}},
        std::pair<Cell, Cell>{{5, 5}, {38, 13}}}) {
    Scenario m = s;
    m.start = start;
    m.goal = goal;
    const GridWorld built(m, radio);
    turned.retarget(start, 0, goal);
    const GridWorld copied = base.forMission(start, 0, goal);
    for (const GridWorld* derived : {&copied, static_cast<const GridWorld*>(&turned)}) {
      EXPECT_EQ(derived->startCell(), built.startCell());
      expectSameTable(built, *derived);
      EXPECT_TRUE(derived->isGoal(built.grid().index(goal)));
    }
  }
  expectSameTable(GridWorld(s, radio), base);
}

}  // namespace
}  // namespace skyroute
