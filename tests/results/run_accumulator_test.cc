// One run's records into RunContents (results/run_accumulator.h), in the orders the run
// file, the live renderer and the launcher's watch meet them, worked out by hand.
#include "results/run_accumulator.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "tests/test_scenarios.h"

namespace skyroute {
namespace {

RunAnnouncement announcement(const std::string& run_id, int parallel_envs = 4) {
  return {run_id, "tiny.yaml", test::kTinyYaml, "qlearning,sarsa", {1, 2}, parallel_envs};
}

RunResult policy(const std::string& algorithm, std::uint64_t seed) {
  RunResult r;
  r.algorithm = algorithm;
  r.seed = seed;
  return r;
}

// Named by the first announcement: its policies seen before it wait for it, another
// run's are dropped, a second announcement changes nothing.
TEST(RunAccumulator, TheFirstAnnouncementNamesTheRunAndItsEarlyPoliciesWait) {
  RunAccumulator records({});
  EXPECT_TRUE(records.wants("run-b"));  // nothing is named yet
  records.policy("run-a", policy("qlearning", 1));
  records.policy("run-b", policy("sarsa", 2));
  records.radioMap("run-a", "empirical");  // a radio map before the name is not kept
  EXPECT_FALSE(records.announced());
  records.announce(announcement("run-a"));
  records.announce(announcement("run-b", 9));
  records.policy("run-a", policy(kOptimalName, 0));
  records.radioMap("run-a", "tr36777_uma_av");
  EXPECT_FALSE(records.wants("run-b"));
  EXPECT_EQ(records.runId(), "run-a");
  const RunContents run = records.finish();
  ASSERT_TRUE(run.scenario);
  EXPECT_EQ(run.scenario->name, "tiny");
  EXPECT_EQ(run.scenario->parallel_envs, 4);  // the announced one, not the file's 1
  EXPECT_EQ(run.algorithms, (std::vector<std::string>{"qlearning", "sarsa"}));
  EXPECT_EQ(run.seeds, (std::vector<std::uint64_t>{1, 2}));
  ASSERT_EQ(run.policies.size(), 1u);
  EXPECT_EQ(run.policies.count({"qlearning", 1}), 1u);
  EXPECT_TRUE(run.optimum);
  EXPECT_EQ(run.channel_model, "tr36777_uma_av");
}

// A run named beforehand (the launcher's own, --run-id): others' records never count.
TEST(RunAccumulator, ARunNamedBeforehandKeepsOnlyItsOwnRecords) {
  RunAccumulator records({"run-a", false, /*scenario_from_announcement=*/false});
  records.announce(announcement("run-b"));
  EXPECT_FALSE(records.announced());
  records.policy("run-a", policy("sarsa", 2));
  records.policy("run-b", policy("sarsa", 1));
  records.radioMap("run-b", "ideal_disc");
  records.announce(announcement("run-a"));
  const RunContents run = records.finish();
  EXPECT_FALSE(run.scenario);  // taken from elsewhere (a run file's metadata)
  EXPECT_EQ(run.algorithms.size(), 2u);
  ASSERT_EQ(run.policies.size(), 1u);
  EXPECT_EQ(run.policies.count({"sarsa", 2}), 1u);
  EXPECT_EQ(run.channel_model, "");
}

// A run file that names no run: every record counts.
TEST(RunAccumulator, AFileThatNamesNoRunCountsEveryRecord) {
  RunAccumulator records({"", true, false});
  records.policy("run-a", policy("qlearning", 1));
  records.policy("run-b", policy("qlearning", 2));
  records.radioMap("run-b", "empirical");
  const RunContents run = records.finish();
  EXPECT_EQ(run.policies.size(), 2u);
  EXPECT_EQ(run.channel_model, "empirical");
}

TEST(RunAccumulator, AnAnnouncedScenarioThatDoesNotParseIsAConfigError) {
  RunAccumulator records({});
  RunAnnouncement bad = announcement("run-a");
  bad.yaml = "name: [";
  EXPECT_THROW(records.announce(bad), ConfigError);
  EXPECT_FALSE(records.announced());
}

}  // namespace
}  // namespace skyroute
