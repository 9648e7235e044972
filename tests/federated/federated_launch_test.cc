// Federated training over DDS as users start it: `skyroute launch --learners K` runs K
// skyroute-learner processes and skyroute-aggregator, and gives the bits of `train
// --inproc` (the federation on threads); an update that is not finite or of the wrong
// shape is counted and dropped by the aggregator, never applied; a learner killed is
// named; bad requests are refused before anything starts. Across hosts, secured:
// tests/netns/netns_federation_test.sh.
#include <filesystem>
#include <fstream>
#include <future>
#include <regex>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/apps/process_test_util.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;
using test::readFile;
using test::runCommand;
using test::skyroute;
using ::testing::HasSubstr;

class FederatedLaunch : public test::TempDirTest {
 protected:
  // The small test map with `episodes` episodes and learning.federation `federation`,
  // then `more` (blocks of its own).
  std::string scenario(int episodes, const std::string& federation, const std::string& more = "") {
    std::string yaml = readFile(test::smallScenario(dir_, episodes));
    yaml += "  federation: " + federation + "\n" + more;
    const std::string path = (dir_ / "federated.yaml").string();
    std::ofstream(path) << yaml;
    return path;
  }

  void expectSameBitsBothWays(const std::string& tag, const std::string& common) {
    const fs::path dist = dir_ / (tag + "_dist"), inproc = dir_ / (tag + "_inproc");
    const auto d = runCommand(skyroute("launch " + common + " --out " + dist.string()));
    ASSERT_EQ(d.status, 0) << d.output;
    const auto i = runCommand(skyroute("train " + common + " --inproc --out " + inproc.string()));
    ASSERT_EQ(i.status, 0) << i.output;
    test::expectSameResultFiles(dist, inproc);
  }

  std::string log(const std::string& tag, const std::string& process) {
    return readFile(dir_ / (tag + "_dist") / "logs" / (process + ".log"));
  }
};

// Exchanging every 10 episodes (the default) and every 25 steps within episodes, with
// the plain and a robust rule, tabular and model-based learners: the same files.
TEST_F(FederatedLaunch, KLearnerProcessesAndTheAggregatorGiveTheInProcessBits) {
  expectSameBitsBothWays("episodes", scenario(60, "{learners: 3, rule: fedavg}") +
                                         " --algo qlearning,sarsa,optimal --seeds 1-2");
  for (int k = 1; k <= 3; ++k) {
    const std::string learner = log("episodes", "skyroute-learner-" + std::to_string(k));
    EXPECT_THAT(learner, HasSubstr("4 federations; sent: skyroute_model_update=24 ")) << learner;
  }
  // 2 algorithms x 2 seeds, each 6 rounds of 10 episodes.
  EXPECT_THAT(log("episodes", "skyroute-aggregator"), HasSubstr("24 rounds of 3 learners; "));
  expectSameBitsBothWays("steps", scenario(40, "{learners: 2, round_steps: 25, rule: median}") +
                                      " --algo prioritized_sweeping,qlearning --seeds 3");
  // --learners overrides the scenario's, as it does in process.
  expectSameBitsBothWays(
      "override", scenario(30, "{learners: 2}") + " --algo qlearning --seeds 1 --learners 4");
  EXPECT_TRUE(fs::exists(dir_ / "override_dist" / "logs" / "skyroute-learner-4.log"));
}

#ifdef SKYROUTE_HAVE_TORCH
// DQN federates its network over DDS as in process: the same curves, paths and networks.
TEST_F(FederatedLaunch, ADqnFederationOfProcessesGivesTheInProcessNetworks) {
  expectSameBitsBothWays("dqn", scenario(40, "{learners: 2}") + " --algo dqn --seeds 1");
  const std::string weights = readFile(dir_ / "dqn_dist" / "weights" / "dqn-seed1.pt");
  EXPECT_FALSE(weights.empty());
  EXPECT_TRUE(weights == readFile(dir_ / "dqn_inproc" / "weights" / "dqn-seed1.pt"));
}

// learning.federation.missions: fleet, a DQN federation of the fleet's four missions to
// four destinations (learner 1 flying A and C, learner 2 B and D): the same bits over DDS.
TEST_F(FederatedLaunch, ADqnFederationOfTheFleetsMissionsGivesTheInProcessNetworks) {
  const std::string fleet =
      "fleet:\n  missions:\n    - {id: A, start: [0, 1], goal: [11, 4]}\n"
      "    - {id: B, start: [0, 5], goal: [11, 0]}\n    - {id: C, start: [11, 5], goal: [0, 0]}\n"
      "    - {id: D, start: [2, 4], goal: [10, 2]}\n";
  expectSameBitsBothWays(
      "fleet", scenario(40, "{learners: 2, missions: fleet}", fleet) + " --algo dqn --seeds 2");
  EXPECT_TRUE(readFile(dir_ / "fleet_dist" / "weights" / "dqn-seed2.pt") ==
              readFile(dir_ / "fleet_inproc" / "weights" / "dqn-seed2.pt"));
}
#endif

// A learner whose every update has a non-finite value, or one entry too few: the
// aggregator drops each one (logged with the learner and the reason, counted), the
// others' federation goes on, and no value of the liar's reaches the fleet.
TEST_F(FederatedLaunch, AnUpdateNotFiniteOrOfTheWrongShapeIsCountedAndDroppedNeverApplied) {
  const std::string liar =
      "bash " + std::string(SKYROUTE_SOURCE_DIR) + "/tests/federated/poisoned_learner.sh ";
  const std::string common = scenario(40, "{learners: 3}") + " --algo qlearning --seeds 1";
  for (const char* kind : {"not_finite", "wrong_shape"}) {
    const fs::path out = dir_ / (std::string(kind) + "_dist");
    const auto o = runCommand(skyroute("launch " + common + " --out " + out.string() +
                                       " --via 'learner-3=" + liar + kind + "'"));
    ASSERT_EQ(o.status, 0) << o.output;
    const std::string aggregator = readFile(out / "logs" / "skyroute-aggregator.log");
    // 4 rounds of 10 episodes, each with one lie.
    EXPECT_THAT(aggregator, HasSubstr("4 rounds of 3 learners; ")) << aggregator;
    EXPECT_THAT(aggregator, HasSubstr(" 4 updates dropped")) << aggregator;
    EXPECT_THAT(aggregator, HasSubstr("dropped the update of skyroute-learner-3 in round 0: "));
    EXPECT_THAT(aggregator, HasSubstr(std::string(kind) == "not_finite" ? "not finite" : "entries"))
        << aggregator;
  }
  // The fleet was the honest two's alone: the same values whatever the lie.
  EXPECT_TRUE(readFile(dir_ / "not_finite_dist" / "curves.csv") ==
              readFile(dir_ / "wrong_shape_dist" / "curves.csv"));
}

TEST_F(FederatedLaunch, KillingALearnerStopsTheRunNamingIt) {
  const std::string run_id = "fedkill" + std::to_string(::getpid());
  const std::string common = scenario(200000, "{learners: 3}") + " --algo qlearning --seeds 1";
  auto launched = std::async(std::launch::async, [&] {
    return runCommand(
        skyroute("launch " + common + " --run-id " + run_id + " --out " + (dir_ / "o").string()));
  });
  ASSERT_TRUE(test::waitForLogLine(dir_ / "o" / "logs" / "skyroute-learner-2.log",
                                   "radio map from channel model"));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_EQ(
      runCommand("pkill -KILL -f -- '" +
                 test::pgrepPattern("skyroute-learner .*" + run_id + ".*--learner-index 1") + "'")
          .status,
      0);
  const auto result = launched.get();
  EXPECT_NE(result.status, 0);
  EXPECT_THAT(result.output, HasSubstr("skyroute-learner-2 was killed by signal 9"));
  EXPECT_EQ(test::processesMentioning(run_id), 0) << "processes left behind";
}

TEST_F(FederatedLaunch, BadRequestsAreRefusedBeforeAnythingStarts) {
  const std::string common = scenario(20, "{learners: 3}") + " --algo qlearning --seeds 1";
  const std::pair<std::string, std::string> cases[] = {
      {" --via 'world=ip netns exec x'", "expected channel=, aggregator=, learner= or learner-N="},
      {" --via 'learner-4=ip netns exec x'", "N from 1 to 3"},
      {" --learner-exe /bin/true", "a federation's learners are skyroute-learner --learner-index"},
      {" --parallel-envs 2", "learning.federation.learners > 1 and parallel_envs > 1"},
  };
  for (const auto& [arguments, message] : cases) {
    const auto o =
        runCommand(skyroute("launch " + common + arguments + " --out " + (dir_ / "o").string()));
    EXPECT_EQ(o.status, 2) << arguments << ": " << o.output;
    EXPECT_THAT(o.output, HasSubstr(message)) << arguments;
    EXPECT_FALSE(fs::exists(dir_ / "o")) << arguments;
  }
  const std::string aggregator = std::string(SKYROUTE_BIN_DIR) + "/skyroute-aggregator";
  EXPECT_EQ(runCommand(aggregator + " --help").status, 0);
  const auto alone = runCommand(aggregator + " " + common.substr(0, common.find(' ')) +
                                " --learners 1 --timeout 1");
  EXPECT_EQ(alone.status, 2) << alone.output;
  EXPECT_THAT(alone.output, HasSubstr("a federation of at least 2 learners"));
}

}  // namespace
}  // namespace skyroute
