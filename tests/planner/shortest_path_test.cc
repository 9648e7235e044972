// The shortest-path optimum (Dijkstra) against value iteration, its oracle: the same
// values bit for bit along the optimal route and a route of the same return that flies
// no more outside the reliable zone, on every scenario of scenarios/ and on random maps;
// the tie-break by coverage on a map built by hand; and value iteration wherever the
// shortest path is not the optimum.
#include "planner/shortest_path.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "common/rng.h"
#include "planner/exact_optimum.h"
#include "tests/test_world.h"

namespace skyroute {
namespace {

// The route from the take-off under `plan`, at most max_steps moves.
std::vector<int> route(const GridWorld& world, const OptimalPlan& plan) {
  std::vector<int> cells = {world.startCell()};
  while (!world.isGoal(cells.back()) && static_cast<int>(cells.size()) <= world.maxSteps()) {
    cells.push_back(
        world.transition(cells.back(), plan.policy[static_cast<std::size_t>(cells.back())]).next);
  }
  return cells;
}

// What a route from the take-off under `plan` earns and flies.
struct Flown {
  double return_ = 0.0, unreliable_m = 0.0, length_m = 0.0;
  bool arrived = false;
};

Flown fly(const GridWorld& world, const OptimalPlan& plan) {
  Flown f;
  const std::vector<int> cells = route(world, plan);
  for (std::size_t i = 0; i + 1 < cells.size(); ++i) {
    const Transition& t =
        world.transition(cells[i], plan.policy[static_cast<std::size_t>(cells[i])]);
    f.return_ += t.reward;
    f.unreliable_m += t.length_m - t.reliable_length_m;
    f.length_m += t.length_m;
  }
  f.arrived = world.isGoal(cells.back());
  return f;
}

void expectTheSameOptimum(const GridWorld& world, const std::string& what) {
  const OptimalPlan iterated = solveOptimal(world, 1.0);
  const std::optional<OptimalPlan> shortest = solveShortestPath(world, 1.0);
  ASSERT_TRUE(shortest.has_value()) << what;
  for (int c : route(world, iterated)) {
    EXPECT_EQ(shortest->values[static_cast<std::size_t>(c)],
              iterated.values[static_cast<std::size_t>(c)])
        << what << ", cell " << c;
  }
  const Flown a = fly(world, *shortest), b = fly(world, iterated);
  ASSERT_TRUE(a.arrived && b.arrived) << what;
  EXPECT_NEAR(a.return_, b.return_, 1e-9 * std::max(1.0, std::fabs(b.return_))) << what;
  EXPECT_LE(a.unreliable_m, b.unreliable_m + 1e-9) << what;
  if (a.unreliable_m >= b.unreliable_m - 1e-9) {
    EXPECT_LE(a.length_m, b.length_m + 1e-9) << what;
  }
}

TEST(ShortestPath, EqualsValueIterationOnEveryScenario) {
  int compared = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    Scenario scenario;
    std::unique_ptr<ChannelModel> model;
    try {
      scenario = loadScenario(entry.path().string());
      model = makeChannelModel(scenario);
    } catch (const InputError&) {
      continue;  // a model whose data this machine lacks (measured_map)
    }
    const RadioMap radio = buildRadioMap(scenario, *model);
    expectTheSameOptimum(GridWorld(scenario, radio), entry.path().filename().string());
    ++compared;
  }
  EXPECT_GE(compared, 8);
}

// Maps of 4..12 x 3..9 cells of 100 m with 1-4 sites, up to a fifth of the cells
// no-fly, either move set and random rewards (costs), from a fixed seed.
TEST(ShortestPath, EqualsValueIterationOnRandomMaps) {
  Rng rng(2026, "tests.random_maps");
  int compared = 0;
  for (int map = 0; map < 200; ++map) {
    const int cols = 4 + static_cast<int>(rng.uniform01() * 9),
              rows = 3 + static_cast<int>(rng.uniform01() * 7);
    std::string yaml = "name: random\narea: {width_m: " + std::to_string(cols * 100) +
                       ", height_m: " + std::to_string(rows * 100) +
                       ", cell_size_m: 100}\nsites:\n";
    for (int s = 0, n = 1 + static_cast<int>(rng.uniform01() * 4); s < n; ++s) {
      yaml += "  - {x_m: " + std::to_string(rng.uniform01() * cols * 100) +
              ", y_m: " + std::to_string(rng.uniform01() * rows * 100) + "}\n";
    }
    yaml += "start: [0, 0]\ngoal: [" + std::to_string(cols - 1) + ", " + std::to_string(rows - 1) +
            "]\n";
    yaml += std::string("actions: ") + (rng.uniform01() < 0.5 ? "standard" : "kings") + "\n";
    yaml += "rewards: {goal: " + std::to_string(20 * rng.uniform01() - 5) +
            ", move: " + std::to_string(-2 * rng.uniform01()) +
            ", reliable_move: " + std::to_string(-rng.uniform01()) + "}\n";
    yaml += "channel: {reliable_zone: {max_distance_m: 150}}\nno_fly:\n";
    int no_fly = 0;
    for (int i = 0; i < cols * rows / 5; ++i) {
      const int x = static_cast<int>(rng.uniform01() * cols),
                y = static_cast<int>(rng.uniform01() * rows);
      if ((x == 0 && y == 0) || (x == cols - 1 && y == rows - 1)) continue;
      yaml += "  - [" + std::to_string(x) + ", " + std::to_string(y) + "]\n";
      ++no_fly;
    }
    if (no_fly == 0) yaml.erase(yaml.size() - std::string("no_fly:\n").size());
    try {
      const test::TestWorld t(yaml);
      expectTheSameOptimum(t.world, "random map " + std::to_string(map) + ":\n" + yaml);
      ++compared;
    } catch (const ConfigError&) {
      // the no-fly cells cut the destination off: not a map
    }
  }
  EXPECT_GE(compared, 150);
}

const char* const kOpen = R"(name: open
area: {width_m: 500, height_m: 300, cell_size_m: 100}
sites: [{name: A, x_m: 250, y_m: 250}]
start: [0, 1]
goal: [4, 1]
)";

TEST(ShortestPath, ValueIterationStaysWhereTheShortestPathIsNotTheOptimum) {
  const test::TestWorld open(kOpen);
  EXPECT_TRUE(solveShortestPath(open.world, 1.0).has_value());
  EXPECT_FALSE(solveShortestPath(open.world, 0.95).has_value());  // discounted
  const test::TestWorld paid(std::string(kOpen) + "rewards: {reliable_move: 0.5}\n");
  EXPECT_FALSE(solveShortestPath(paid.world, 1.0).has_value());  // a move that pays
  const test::TestWorld short_episodes(std::string(kOpen) + "episode: {max_steps: 3}\n");
  EXPECT_FALSE(solveShortestPath(short_episodes.world, 1.0).has_value());  // 4 moves needed
  // Where it does not apply, the exact optimum is value iteration's.
  const OptimalPlan exact = solveExactOptimum(short_episodes.world, 1.0);
  EXPECT_EQ(exact.values, solveOptimal(short_episodes.world, 1.0).values);
  EXPECT_EQ(exact.sweeps, 3);
}

// A 3 x 3 map of 100 m cells, from (0, 0) to (2, 2), one site over the corner (0, 2)
// with a 150 m zone, and every move costing -1: all six routes of four moves tie on the
// reward. Value iteration's lowest action (E before N) flies east then north, all 400 m
// at least 200 m from the site. N E N E and N N E E both fly 300 m within 150 m of it
// (50 + 100 + 100 + 50 by hand: every point of the middle two moves is within 112 m), so
// only 100 m outside, and are as long: the lowest action decides between them (E).
const char* const kTied = R"(name: tied
area: {width_m: 300, height_m: 300, cell_size_m: 100}
sites: [{name: A, x_m: 50, y_m: 250}]
start: [0, 0]
goal: [2, 2]
rewards: {goal: 10, move: -1, reliable_move: -1}
channel: {reliable_zone: {max_distance_m: 150}}
)";

TEST(ShortestPath, BreaksTiesByTheMetresFlownOutsideTheReliableZone) {
  const test::TestWorld tied(kTied);
  const std::optional<OptimalPlan> plan = solveShortestPath(tied.world, 1.0);
  ASSERT_TRUE(plan.has_value());
  EXPECT_EQ(route(tied.world, *plan), (std::vector<int>{0, 3, 4, 7, 8}));
  const Flown f = fly(tied.world, *plan);
  EXPECT_EQ(f.return_, 7.0);  // three moves at -1, then the goal
  EXPECT_EQ(f.length_m, 400.0);
  EXPECT_NEAR(f.unreliable_m, 100.0, 1e-9);
  const OptimalPlan iterated = solveOptimal(tied.world, 1.0);
  EXPECT_EQ(route(tied.world, iterated), (std::vector<int>{0, 1, 2, 5, 8}));
  EXPECT_NEAR(fly(tied.world, iterated).unreliable_m, 400.0, 1e-9);
}

TEST(ShortestPath, GivesTheOptimalRunAsValueIterationDid) {
  const test::TestWorld open(kOpen);
  const RunResult run = planOptimal(open.scenario, open.world, 0);
  EXPECT_TRUE(run.greedy.stats.reached_goal);
  EXPECT_EQ(run.greedy.stats.steps, 4);
  // Every cell is within the default 500 m of A: three moves at -0.3, then the goal.
  EXPECT_NEAR(run.greedy.stats.episode_return, 9.1, 1e-12);
}

}  // namespace
}  // namespace skyroute
