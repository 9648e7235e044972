// `skyroute sweep` from the command line: the paper's reliable-move weight swept for the
// exact optimum writes the table, the Welch file and the front figure; bad input exits 2
// naming what is wrong, before anything runs.
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "tests/apps/process_test_util.h"

namespace skyroute {
namespace {

using ::testing::HasSubstr;
const std::string kPaper = std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/paper.yaml";

class SweepCommand : public test::TempDirTest {};

TEST_F(SweepCommand, WritesTheTableAndTheFront) {
  const std::string out = (dir_ / "sweep").string();
  const auto o = test::runCommand(test::skyroute("sweep " + kPaper +
                                                 " --set rewards.reliable_move=-1:0:0.5 "
                                                 "--algo optimal --seeds 1 --quiet --out " +
                                                 out));
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("| rewards.reliable_move | algorithm | length (km) |"));
  EXPECT_THAT(o.output, HasSubstr("| -0.5 | optimal |"));
  for (const char* name : {"sweep.csv", "sweep.md", "welch.csv", "front.png"}) {
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out) / name)) << name;
    EXPECT_THAT(o.output, HasSubstr("wrote " + out + "/" + name));
  }
  const std::string csv = test::readFile(std::filesystem::path(out) / "sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);  // the header and three weights
  EXPECT_THAT(csv, HasSubstr("\n-1,optimal,1,1,12,0,"));   // 48 steps of 250 m
  EXPECT_EQ(cv::imread(out + "/front.png").cols, 1600);
}

TEST_F(SweepCommand, BadInputExitsTwoNamingIt) {
  const std::string out = (dir_ / "bad").string();
  const auto sweep = [&](const std::string& arguments) {
    return test::runCommand(test::skyroute("sweep " + kPaper + " " + arguments + " --out " + out));
  };
  auto o = sweep("--set rewards.reliable_move=-1:0 --algo optimal --seeds 1");
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr("--set rewards.reliable_move=-1:0: expected KEY=A:B:STEP"));
  o = sweep("--set rewards.gaol=1 --algo optimal --seeds 1");
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr("rewards.gaol: unknown key"));
  o = sweep("--set rewards.move=-1 --set rewards.move=-2 --algo optimal --seeds 1");
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr("rewards.move is set twice"));
  o = sweep("--set rewards.move=-1 --algo a2c");
  EXPECT_EQ(o.status, 2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

// Found by the second hostile sweep: SIGTERM (or Ctrl-C) lost every finished point. Now
// each finished point rewrites the files, and the table says it is partial. The points
// train Q-learning for 1,000,000 episodes (about a second each here), so the signal, sent as the
// third point starts, comes long before it ends. (1000000 is also a value the shortest number text
// wrote as 1e+06, which the integer key refused.)
TEST_F(SweepCommand, AStoppedSweepKeepsEveryFinishedPoint) {
  const std::string out = (dir_ / "stopped").string(), log = (dir_ / "log").string();
  const auto o = test::runCommand(
      "bash -c '" +
      test::skyroute("sweep " + kPaper +
                     " --set rewards.reliable_move=-1:0:0.25 --set learning.episodes=1000000 "
                     "--algo qlearning --seeds 1 --jobs 1 --out " +
                     out) +
      " >" + log + " 2>&1 & pid=$!; for i in $(seq 6000); do grep -q \"sweep point 3/5\" " + log +
      " && break; sleep 0.01; done; kill -TERM $pid; wait $pid; echo status=$?'");
  EXPECT_THAT(o.output, HasSubstr("status=143"));
  const std::string md = test::readFile(std::filesystem::path(out) / "sweep.md");
  EXPECT_THAT(md, HasSubstr("*Partial*: 2 of 5 points finished"));
  const std::string csv = test::readFile(std::filesystem::path(out) / "sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);  // the header and two points
  EXPECT_THAT(csv, HasSubstr("\n-1,1000000,qlearning,"));
  EXPECT_THAT(csv, HasSubstr("\n-0.75,1000000,qlearning,"));
}

}  // namespace
}  // namespace skyroute
