// The (cell, serving cell) MDP's legs (common/mobility_legs.h) on a row of two sites,
// worked by hand, and the world paying rewards.handover from them.
#include "cellular_channel/mobility_legs.h"

#include <vector>

#include <gtest/gtest.h>

#include "cellular_channel/handover.h"
#include "common/state_moves.h"
#include "tests/test_world.h"

namespace skyroute {
namespace {

// A row of 12 cells of 250 m, sites A (x = 125 m) and B (x = 2,875 m), the empirical
// model, filter_k 0. Served by A from the take-off, A3 (3 dB) holds where B is 1.925
// times closer than A (x > 1,934.8 m): inside the leg from cell 7 (x = 1,875 m) to 8.
// Served by B, the mirror image: A takes over where x < 1,065.2 m, inside the leg from
// cell 4 to 3.
const char* const kRow = R"(name: row
area: {width_m: 3000, height_m: 250, cell_size_m: 250}
flight: {altitude_m: 80, speed_mps: 15}
sites:
  - {name: A, x_m: 125, y_m: 125}
  - {name: B, x_m: 2875, y_m: 125}
start: [0, 0]
goal: [11, 0]
rewards: {handover: -2}
channel:
  mobility: {filter_k: 0}
)";
constexpr int kA = 0, kB = 1, kEast = 0, kWest = 2;

// The entry of (state, serving), or -1.
int entryOf(const MobilityLegs& legs, int state, int serving) {
  for (int e = 0; e < legs.entryCount(); ++e)
    if (legs.state[static_cast<std::size_t>(e)] == state &&
        legs.serving[static_cast<std::size_t>(e)] == serving)
      return e;
  return -1;
}

TEST(MobilityLegs, AlongARowOfTwoSitesTheHandoverLegsAreWhereTheFormulaSays) {
  const test::TestWorld t(kRow);
  const MobilityLegs& legs = t.radio.legs;
  ASSERT_FALSE(legs.empty());
  EXPECT_EQ(legs.actions, 4);
  EXPECT_EQ(legs.state[0], 0);
  EXPECT_EQ(legs.serving[0], kA);
  // Eastward from the take-off A serves cells 0-7; the leg from 7 hands over to B.
  for (int cell = 0; cell < 8; ++cell) {
    const int e = entryOf(legs, cell, kA);
    ASSERT_GE(e, 0) << cell;
    const std::size_t east = legs.leg(e, kEast);
    EXPECT_EQ(legs.handovers[east], cell == 7 ? 1 : 0) << cell;
    EXPECT_EQ(legs.failures[east], 0) << cell;
    EXPECT_EQ(legs.next[east], entryOf(legs, cell + 1, cell == 7 ? kB : kA)) << cell;
  }
  // Back west served by B: no handover until the leg from 4 to 3.
  for (int cell = 8; cell >= 4; --cell) {
    const int e = entryOf(legs, cell, kB);
    ASSERT_GE(e, 0) << cell;
    const std::size_t west = legs.leg(e, kWest);
    EXPECT_EQ(legs.handovers[west], cell == 4 ? 1 : 0) << cell;
    EXPECT_EQ(legs.next[west], entryOf(legs, cell - 1, cell == 4 ? kA : kB)) << cell;
  }
  // Where no leg can bring a serving cell, there is no entry: B never serves cell 2.
  EXPECT_EQ(entryOf(legs, 2, kB), -1);
  EXPECT_EQ(entryOf(legs, 9, kA), -1);
  // A refused move stays in its entry, and costs no handover.
  EXPECT_EQ(legs.next[legs.leg(0, kWest)], 0);
  EXPECT_EQ(legs.handovers[legs.leg(0, kWest)], 0);
  // The destination's entries are terminal.
  const int goal = entryOf(legs, 11, kB);
  ASSERT_GE(goal, 0);
  EXPECT_EQ(legs.next[legs.leg(goal, kWest)], goal);
}

// The world pays rewards.handover on the leg that hands over, and only there: flying
// east, each step's reward is the transition table's, the leg from 7 two less.
TEST(MobilityLegs, TheWorldPaysTheHandoverOfTheLegItFlies) {
  test::TestWorld t(kRow);
  Observation o = t.world.reset(1);
  EXPECT_EQ(o.mdp_state, 0);
  for (int cell = 0; cell < 11; ++cell) {
    const StepResult r = t.world.step(kEast);
    const double table = t.world.transition(cell, kEast).reward;
    EXPECT_EQ(r.reward, cell == 7 ? table + -2.0 : table) << cell;
    EXPECT_EQ(t.radio.legs.state[static_cast<std::size_t>(r.observation.mdp_state)], cell + 1);
    EXPECT_EQ(t.radio.legs.serving[static_cast<std::size_t>(r.observation.mdp_state)],
              cell >= 7 ? kB : kA);
  }
  // A world refuses legs of another world.
  RadioMap other = t.radio;
  other.legs.next[other.legs.leg(0, kEast)] = 0;
  EXPECT_THROW(GridWorld(t.scenario, other), std::invalid_argument);
}

// Without rewards.handover or rewards.rlf there are no legs, and the paper's bits stay.
TEST(MobilityLegs, OnlyTheRewardsThatNeedThemBuildThem) {
  std::string yaml = kRow;
  yaml.replace(yaml.find("rewards: {handover: -2}"), 23, "rewards: {rlf: 0}");
  test::TestWorld t(yaml);
  EXPECT_TRUE(t.radio.legs.empty());
  EXPECT_EQ(t.world.reset(1).mdp_state, 0);
}

// A leg on which nothing can happen skips the state machine (LegFlier::fly): on the row,
// served by A, B leads A by at most 2.56 dB on the leg from cell 6 to 7 (at x = 1,875 m,
// where B is 1.75 times closer: 3 dB x log 1.75 / log 1.925), under the 3 dB of A3, so
// it is quiet; the leg from 7 to 8 crosses the handover point and is flown.
TEST(MobilityLegs, ALegOnWhichNothingCanHappenSkipsTheStateMachine) {
  const test::TestWorld t(kRow);
  const auto model = makeChannelModel(t.scenario);
  const LegFlier flier(t.scenario, *model);
  const auto quiet = [&](int from, int to, int serving) {
    LegQuiet how = LegQuiet::kNo;
    const Grid& g = t.scenario.grid;
    flier.fly(g.center(g.cellAt(from)), g.center(g.cellAt(to)), 80.0, serving, &how);
    return how;
  };
  // The empirical model falls with distance: on a row, each site's extremes on a leg are
  // at its ends, so the bounds show every quiet leg here (leg_bounds.h).
  EXPECT_EQ(quiet(0, 1, kA), LegQuiet::kByBounds);
  EXPECT_EQ(quiet(6, 7, kA), LegQuiet::kByBounds);
  EXPECT_EQ(quiet(7, 6, kA), LegQuiet::kByBounds);
  EXPECT_EQ(quiet(7, 8, kA), LegQuiet::kNo);
  EXPECT_EQ(quiet(0, 1, kB), LegQuiet::kNo);  // A leads B there: B does not keep the UE
  EXPECT_EQ(quiet(9, 10, kB), LegQuiet::kByBounds);
}

// Where far sites are summed in aggregate the bounds do not apply (their SINR is not the
// sum over every site), and the samples show the same legs quiet.
TEST(MobilityLegs, WithFarSitesInAggregateQuietLegsAreShownByTheSamples) {
  std::string yaml = kRow;
  yaml.replace(yaml.find("  mobility:"), 0, "  interference: {exact_within_m: 500}\n");
  const test::TestWorld t(yaml);
  const auto model = makeChannelModel(t.scenario);
  const LegFlier flier(t.scenario, *model);
  const Grid& g = t.scenario.grid;
  LegQuiet how = LegQuiet::kNo;
  flier.fly(g.center(g.cellAt(0)), g.center(g.cellAt(1)), 80.0, kA, &how);
  EXPECT_EQ(how, LegQuiet::kBySamples);
  flier.fly(g.center(g.cellAt(7)), g.center(g.cellAt(8)), 80.0, kA, &how);
  EXPECT_EQ(how, LegQuiet::kNo);
}

// Skipping the quiet legs gives the same table as flying every leg through the state
// machine, bit for bit, on the shipped maps with the handover reward; most legs are quiet.
TEST(MobilityLegs, SkippingQuietLegsGivesTheSameTableOnTheShippedMaps) {
  struct Map {
    const char* name;
    double least_quiet_share;  // paper 2,886 of 3,353 legs, tower list 6,342 of 7,359
  };
  std::vector<Map> maps = {{"paper", 0.8}, {"tower_list", 0.8}};
#if !defined(__SANITIZE_ADDRESS__)
  // TR 36.777's many cells of similar power leave the fewest legs quiet (720 of 2,814),
  // the bound's hardest case: 10 s here, minutes in the sanitizer build, left out there.
  maps.push_back({"tr36777_uma_av", 0.2});
#endif
  for (const auto& [name, least_quiet_share] : maps) {
    Scenario scenario =
        loadScenario(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    scenario.rewards.handover = -1.0;
    const auto model = makeChannelModel(scenario);
    LegBuildStats stats;
    const MobilityLegs fast = buildMobilityLegs(scenario, *model, &stats);
    const MobilityLegs every = buildMobilityLegs(scenario, *model, nullptr, true);
    EXPECT_GT(static_cast<double>(stats.quiet),
              least_quiet_share * static_cast<double>(stats.flown))
        << name;
    EXPECT_LT(stats.quiet, stats.flown) << name;
    // The empirical maps' quiet legs all by the bounds, TR 36.777's all by the samples.
    EXPECT_EQ(stats.quiet_by_bounds, model->rsrpFallsWithDistance() ? stats.quiet : 0) << name;
    EXPECT_EQ(fast.state, every.state) << name;
    EXPECT_EQ(fast.serving, every.serving) << name;
    EXPECT_EQ(fast.next, every.next) << name;
    EXPECT_EQ(fast.handovers, every.handovers) << name;
    EXPECT_EQ(fast.failures, every.failures) << name;
  }
}

}  // namespace
}  // namespace skyroute
