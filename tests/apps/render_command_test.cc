// `skyroute render` and `skyroute-render --live` on real runs: every file from a recorded
// run, the same figures from a replayed run as it ends, and clear words for a missing,
// incomplete or path-less run file.
#include <unistd.h>

#include <filesystem>
#include <future>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "tests/apps/process_test_util.h"
#include "tests/test_domain.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;
using test::readFile;
using test::runCommand;
using test::skyroute;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kSmall = std::string(SKYROUTE_SOURCE_DIR) + "/tests/data/small.yaml";
const char* const kFigures[] = {"coverage_rsrp.png", "coverage_rsrq.png", "coverage_sinr.png",
                                "paths.png",         "link_profile.png",  "learning_curves.png"};

class Render : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("skyroute_render_cmd_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    db_ = (dir_ / "run.db").string();
    const auto o = runCommand(skyroute("launch " + kSmall +
                                       " --algo qlearning,sarsa,optimal --seeds 1-2 --quiet "
                                       "--out " +
                                       (dir_ / "launch").string() + " --figures " +
                                       (dir_ / "launch_figures").string() + " --record " + db_));
    ASSERT_EQ(o.status, 0) << o.output;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  // A copy of the run file changed by one SQL statement.
  static std::string alteredCopy(const std::string& name, const std::string& sql) {
    const std::string copy = (dir_ / name).string();
    fs::copy_file(db_, copy, fs::copy_options::overwrite_existing);
    const auto o = runCommand("sqlite3 " + copy + " \"" + sql + "\"");
    EXPECT_EQ(o.status, 0) << o.output;
    return copy;
  }
  static fs::path dir_;
  static std::string db_;
};
fs::path Render::dir_;
std::string Render::db_;

TEST_F(Render, ARecordedRunGivesEveryFigureAndTheTable) {
  const fs::path out = dir_ / "figures";
  const auto o = runCommand(skyroute("render " + db_ + " --out " + out.string() + " --size 900"));
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_THAT(o.output, Not(HasSubstr("note:")));
  for (const char* name : kFigures) {
    const cv::Mat image = cv::imread((out / name).string());
    ASSERT_FALSE(image.empty()) << name;
    EXPECT_EQ(image.cols, 900) << name;
    EXPECT_THAT(o.output, HasSubstr((out / name).string()));
  }
  const std::string table = readFile(out / "table.md");
  EXPECT_THAT(table, HasSubstr("| algorithm | steps | length (km) | coverage reliability (%) | "
                               "handovers |"));
  EXPECT_THAT(table, HasSubstr("| qlearning |"));
  // The optimum flies E3 N E2 N2 E2 S E4 N: 4 km in 8 legs, so 4000 x 9.2356535 J/m and 8
  // accelerations of 229.436 J: 38778.1 J = 10.77 Wh, 9695 J/km; it is never out. Its 2
  // handovers over 4 km are 0.50 per km, each 50 ms without a serving cell: 0.10 s.
  EXPECT_THAT(
      table,
      HasSubstr("| optimal | 16.0 ± 0.0 | 4.00 ± 0.00 | 92.5 ± 0.0 | 2.0 ± 0.0 | 10.77 ± 0.00 "
                "| 9695 ± 0 | 0.0 ± 0.0 | 0.0 ± 0.0 | 0 ± 0 | 0.0 ± 0.0 | 0.50 ± 0.00 | 0.0 ± 0.0 "
                "| 0.0 ± 0.0 | 0.0 ± 0.0 | 0.10 ± 0.00 | 4.80 ± 0.00 |"));
  const std::string csv = readFile(out / "table.csv");
  EXPECT_THAT(csv, HasSubstr("algorithm,seeds,steps_mean,steps_ci95,"));
  EXPECT_THAT(csv, HasSubstr("\noptimal,2,16,0,4,0,"));
}

TEST_F(Render, ALiveRunIsDrawnWhenItEndsLikeItsRunFile) {
  const test::HeldDomain held(160, 20);
  const int domain = held.id();
  const fs::path live = dir_ / "live";
  // The renderer's messages go to a file, so the replay starts once it listens: a replay
  // that ends before the renderer's readers exist is seen by nobody.
  const fs::path log = dir_ / "render.log";
  auto rendered = std::async(std::launch::async, [&] {
    return runCommand("{ " + std::string(SKYROUTE_BIN_DIR) + "/skyroute-render --live --domain " +
                      std::to_string(domain) + " --timeout 60 --out " + live.string() + " 2>" +
                      log.string() + "; }");
  });
  ASSERT_TRUE(test::waitForLogLine(log, "listening for a run on DDS domain"));
  const auto replayed = runCommand(skyroute("replay --fast --domain " + std::to_string(domain) +
                                            " --topics skyroute_scenario,skyroute_radio_map,"
                                            "skyroute_policy " +
                                            db_));
  ASSERT_EQ(replayed.status, 0) << replayed.output;
  const auto o = rendered.get();
  ASSERT_EQ(o.status, 0) << o.output << readFile(log);
  const fs::path from_file = dir_ / "from_file";
  ASSERT_EQ(runCommand(skyroute("render " + db_ + " --out " + from_file.string())).status, 0);
  for (const char* name : {"table.md", "table.csv"}) {
    EXPECT_EQ(readFile(live / name), readFile(from_file / name)) << name;
  }
  for (const char* name : kFigures) {
    EXPECT_EQ(readFile(live / name), readFile(from_file / name)) << name;
  }
}

TEST_F(Render, LaunchAndTrainDrawWhatRenderDrawsFromTheRunFile) {
  const fs::path from_file = dir_ / "file_figures";
  ASSERT_EQ(runCommand(skyroute("render " + db_ + " --out " + from_file.string())).status, 0);
  const fs::path inproc = dir_ / "inproc_figures";
  const auto t = runCommand(skyroute("train " + kSmall +
                                     " --algo qlearning,sarsa,optimal --seeds 1-2 --inproc "
                                     "--quiet --figures " +
                                     inproc.string()));
  ASSERT_EQ(t.status, 0) << t.output;
  for (const char* name : kFigures) {
    ASSERT_GT(readFile(from_file / name).size(), 1000u) << name;
    EXPECT_EQ(readFile(dir_ / "launch_figures" / name), readFile(from_file / name)) << name;
    EXPECT_EQ(readFile(inproc / name), readFile(from_file / name)) << name;
  }
  EXPECT_EQ(readFile(inproc / "table.csv"), readFile(from_file / "table.csv"));
}

TEST_F(Render, AMissingFileIsAClearError) {
  const auto o = runCommand(
      skyroute("render " + (dir_ / "none.db").string() + " --out " + (dir_ / "none").string()));
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr("no such run file"));
  EXPECT_FALSE(fs::exists(dir_ / "none"));
}

TEST_F(Render, AnIncompleteRunFileIsDrawnAndSaidToBeIncomplete) {
  const std::string copy = alteredCopy("incomplete.db", "DELETE FROM run WHERE key='complete'");
  const auto o = runCommand(skyroute("render " + copy + " --out " + (dir_ / "inc").string()));
  EXPECT_EQ(o.status, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("is INCOMPLETE (its recorder stopped early)"));
  EXPECT_TRUE(fs::exists(dir_ / "inc" / "paths.png"));
}

TEST_F(Render, ARunWithoutPoliciesDrawsTheMapsAndSaysWhatIsMissing) {
  const std::string copy = alteredCopy(
      "no_policies.db",
      "DELETE FROM chunks WHERE topic_id = (SELECT id FROM topics WHERE name='skyroute_policy')");
  const fs::path out = dir_ / "maps_only";
  const auto o = runCommand(skyroute("render " + copy + " --out " + out.string()));
  EXPECT_EQ(o.status, 0) << o.output;
  EXPECT_TRUE(fs::exists(out / "coverage_rsrp.png"));
  EXPECT_TRUE(fs::exists(out / "coverage_sinr.png"));
  EXPECT_FALSE(fs::exists(out / "paths.png"));
  EXPECT_FALSE(fs::exists(out / "table.md"));
  EXPECT_THAT(o.output, HasSubstr("note: not drawn: qlearning: no policy for seeds 1, 2"));
  EXPECT_THAT(o.output, HasSubstr("note: not drawn: paths.png: the run has no greedy paths yet"));
  EXPECT_THAT(o.output, HasSubstr("note: not drawn: learning_curves.png"));
}

TEST_F(Render, ARunFileWithoutItsScenarioIsAClearError) {
  const std::string copy =
      alteredCopy("no_scenario.db", "DELETE FROM run WHERE key='scenario_yaml'");
  const auto o = runCommand(skyroute("render " + copy + " --out " + (dir_ / "x").string()));
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr("holds no readable scenario: there is no map to draw"));
}

TEST(RenderCommand, NeedsARunFileOrLive) {
  const auto o = runCommand(skyroute("render --out /tmp/x"));
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr("give either a run file or --live"));
  EXPECT_EQ(runCommand(std::string(SKYROUTE_BIN_DIR) + "/skyroute-render --help").status, 0);
}

}  // namespace
}  // namespace skyroute
