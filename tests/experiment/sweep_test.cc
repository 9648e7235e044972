// The sweep: its value grids, the scenario overrides, and the sweep of the
// paper's reliable-move weight, whose exact optimum is on the length-coverage front at
// every weight; the dominated flags and the Welch tests of a small learner sweep.
#include "experiment/sweep.h"

#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "common/number_text.h"
#include "results/sweep_table.h"

namespace skyroute {
namespace {

const std::string kPaper = std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/paper.yaml";
const std::string kSmall = std::string(SKYROUTE_SOURCE_DIR) + "/tests/data/small.yaml";

TEST(Sweep, ParsesRangesToRoundValues) {
  const SweepAxis a = parseSweepAxis("rewards.reliable_move=-1:0:0.1");
  EXPECT_EQ(a.key, "rewards.reliable_move");
  ASSERT_EQ(a.values.size(), 11u);
  EXPECT_EQ(a.values.front(), -1.0);
  EXPECT_EQ(a.values[7], -0.3);  // not -0.30000000000000004
  EXPECT_EQ(a.values.back(), 0.0);
  EXPECT_EQ(parseSweepAxis("learning.alpha=0.5").values, (std::vector<double>{0.5}));
  EXPECT_EQ(parseSweepAxis("k=1:2:0.5").values, (std::vector<double>{1.0, 1.5, 2.0}));
  for (const char* bad : {"rewards.move", "=1", "k=", "k=a", "k=1:2", "k=1:2:0", "k=2:1:1",
                          "k=1:2:3:4", "k=0:1:1e-9"}) {
    EXPECT_THROW(parseSweepAxis(bad), UsageError) << bad;
  }
}

// Found by the second hostile sweep: 100000 was written in its shortest form, 1e+05,
// which an integer key refuses; a key given twice was accepted and one silently won.
TEST(Sweep, WritesWholeValuesAsDigitsAndRefusesAKeyGivenTwice) {
  EXPECT_EQ(plainNumber(100000.0), "100000");
  EXPECT_EQ(plainNumber(-3.0), "-3");
  EXPECT_EQ(plainNumber(-0.3), "-0.3");
  EXPECT_EQ(plainNumber(1e20), "1e+20");
  EXPECT_EQ(
      loadScenarioWith(kPaper, {{"learning.episodes", plainNumber(100000.0)}}).learning.episodes,
      100000);
  EXPECT_EQ(parseSweepAxes({"a.b=1", "c.d=1:2:1"}).size(), 2u);
  try {
    parseSweepAxes({"rewards.move=-1", "rewards.goal=5", "rewards.move=-2"});
    FAIL() << "a key given twice was accepted";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(),
                 "--set rewards.move=-2: rewards.move is set twice (give each key once, with all "
                 "its values)");
  }
}

// Every finished point is handed on with the number of points in all, so the command
// can keep it when the sweep is stopped; a partial table says how partial it is.
TEST(Sweep, HandsOnEveryFinishedPointAndAPartialTableSaysSo) {
  InProcessSettings settings;
  settings.jobs = 1;
  const RunRequest base = requestRun(loadScenario(kSmall), {"optimal"}, {1});
  std::ostringstream progress;
  std::vector<std::size_t> seen;
  std::string partial;
  runSweep(base, {parseSweepAxis("rewards.reliable_move=-0.6:-0.3:0.3")}, settings, progress,
           [&](const std::vector<SweepPoint>& points, std::size_t planned) {
             EXPECT_EQ(planned, 2u);
             seen.push_back(points.size());
             std::vector<SweepPointTable> tables;
             for (const SweepPoint& p : points) tables.push_back({p.values, &p.table});
             SweepTable table = sweepTable({"rewards.reliable_move"}, tables);
             table.planned_points = planned;
             if (points.size() == 1) partial = sweepMarkdown(table, "small");
           });
  EXPECT_EQ(seen, (std::vector<std::size_t>{1, 2}));
  EXPECT_THAT(partial, ::testing::HasSubstr("*Partial*: 1 of 2 points finished"));
}

TEST(Sweep, OverridesSetKeysOfTheScenarioFile) {
  const Scenario s =
      loadScenarioWith(kPaper, {{"rewards.reliable_move", "-0.5"}, {"vehicle.battery_wh", "40"}});
  EXPECT_EQ(s.rewards.reliable_move, -0.5);
  EXPECT_EQ(s.rewards.goal, 10.0);  // the rest of the block is kept
  EXPECT_EQ(*s.vehicle.battery_wh, 40.0);
  EXPECT_EQ(s.sites.size(), 14u);
  try {
    loadScenarioWith(kPaper, {{"rewards.reliable_mvoe", "-0.5"}});
    FAIL() << "a misspelt key was accepted";
  } catch (const UsageError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("rewards.reliable_mvoe: unknown key"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("with rewards.reliable_mvoe=-0.5"));
  }
}

// The sweep: rewards.reliable_move from -1 to 0 on the paper's map, the optimum
// and both learners over five seeds. The optimum maximises the return; among the routes
// of its return it flies the fewest metres outside the reliable zone, then the fewest
// metres (planner/shortest_path.h). So no route of the sweep is as short and as well
// covered (eq. 4) and better in one: its points are on the length-coverage front at
// every weight, -1 included (where every shortest route ties on the reward), also
// against the learners' routes that tie with it. At 0 reliable moves are free, and the
// optimum still arrives (a policy that never circles).
TEST(Sweep, TheOptimumIsOnTheLengthCoverageFrontAtEveryWeight) {
  InProcessSettings settings;
  settings.jobs = 2;
  const RunRequest base =
      requestRun(loadScenario(kPaper), {"optimal", "qlearning", "sarsa"}, {1, 2, 3, 4, 5});
  std::ostringstream progress;
  const std::vector<SweepPoint> points =
      runSweep(base, {parseSweepAxis("rewards.reliable_move=-1:0:0.1")}, settings, progress);
  ASSERT_EQ(points.size(), 11u);
  EXPECT_THAT(progress.str(), ::testing::HasSubstr("sweep point 11/11: rewards.reliable_move=0"));
  std::vector<SweepPointTable> tables;
  for (const SweepPoint& p : points) tables.push_back({p.values, &p.table});
  const SweepTable table = sweepTable({"rewards.reliable_move"}, tables);
  ASSERT_EQ(table.rows.size(), 33u);
  const auto length = [](const SweepRow& r) { return r.summary->metric[kLengthKm].mean; };
  const auto coverage = [](const SweepRow& r) { return r.summary->metric[kCoverage].mean; };
  std::vector<const SweepRow*> optimum;
  int learner_rows_dominated = 0;
  for (const SweepRow& r : table.rows) {
    if (r.summary->algorithm != "optimal") {
      learner_rows_dominated += r.dominated_length_coverage ? 1 : 0;
      continue;
    }
    optimum.push_back(&r);
    EXPECT_TRUE(r.complete) << "weight " << r.values[0];
    EXPECT_FALSE(r.dominated_length_coverage) << "weight " << r.values[0];
  }
  ASSERT_EQ(optimum.size(), 11u);
  EXPECT_GT(learner_rows_dominated, 0);  // the flag is not always off
  for (const SweepRow* r : optimum) {
    EXPECT_GE(length(*r), length(*optimum.front())) << "weight " << r->values[0];  // shortest
    EXPECT_LE(coverage(*r), coverage(*optimum.back())) << "weight " << r->values[0];
  }
  EXPECT_LT(length(*optimum.front()), length(*optimum.back()));  // a real trade-off
  ASSERT_EQ(table.comparisons.size(), 11u);                      // Q-learning and SARSA
}

// Learners on the small map: every pair of learners is tested at every point, and a
// learner's row is dominated exactly when some row is no worse on both axes.
TEST(Sweep, ComparesTheLearnersAtEveryPointAndMarksDominatedRows) {
  InProcessSettings settings;
  settings.jobs = 2;
  const RunRequest base =
      requestRun(loadScenario(kSmall), {"optimal", "qlearning", "sarsa"}, {1, 2, 3});
  std::ostringstream progress;
  const std::vector<SweepPoint> points =
      runSweep(base, {parseSweepAxis("rewards.reliable_move=-0.6:-0.3:0.3")}, settings, progress);
  std::vector<SweepPointTable> tables;
  for (const SweepPoint& p : points) tables.push_back({p.values, &p.table});
  const SweepTable table = sweepTable({"rewards.reliable_move"}, tables);
  ASSERT_EQ(table.rows.size(), 6u);
  ASSERT_EQ(table.comparisons.size(), 2u);
  for (const SweepComparison& c : table.comparisons) {
    EXPECT_EQ(c.first, "qlearning");
    EXPECT_EQ(c.second, "sarsa");
    EXPECT_TRUE(c.test.p_value >= 0.0 && c.test.p_value <= 1.0) << c.test.p_value;
  }
  for (const SweepRow& b : table.rows) {
    bool dominated = false;
    for (const SweepRow& a : table.rows) {
      if (&a == &b || !a.complete || !b.complete) continue;
      const double al = a.summary->metric[kLengthKm].mean, bl = b.summary->metric[kLengthKm].mean;
      const double ac = a.summary->metric[kCoverage].mean, bc = b.summary->metric[kCoverage].mean;
      dominated = dominated || (al <= bl && ac >= bc && (al < bl || ac > bc));
    }
    EXPECT_EQ(b.dominated_length_coverage, dominated) << b.summary->algorithm << " " << b.values[0];
    if (b.summary->algorithm == "optimal") {
      EXPECT_FALSE(b.dominated_length_coverage);
    }
  }
  const std::string csv = sweepCsv(table);
  EXPECT_THAT(csv,
              ::testing::StartsWith("rewards.reliable_move,algorithm,seeds,reached_goal_fraction,"
                                    "length_km_mean,length_km_ci95,"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);
}

}  // namespace
}  // namespace skyroute
