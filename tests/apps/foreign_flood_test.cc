// A foreign writer on a run's domain neither stalls the run nor changes a bit of it:
// four `skyroute replay --fast` of an older run file (skyroute writers, which evaluate
// the run's run id filter and do not send) and a foreign tool writing actions and link
// reports of another run a thousand times a second (a bare participant, whose samples reach the
// run's readers and are dropped there, before they take a place in their histories).
// The run ends as the in-process run does, and the world counts what it dropped.
#include <unistd.h>

#include <atomic>
#include <future>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "idl/skyroute_stepPubSubTypes.h"
#include "tests/apps/foreign_writer.h"
#include "tests/apps/process_test_util.h"
#include "tests/test_domain.h"
#include "transport/dds_node.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class ForeignFlood : public test::TempDirTest {};

TEST_F(ForeignFlood, NeitherStallsNorChangesTheRun) {
  const std::string old_run = (dir_ / "old.db").string();
  const auto recorded = test::runCommand(test::skyroute(
      "launch " + test::smallScenario(dir_, 200) + " --algo qlearning --seeds 1 --record " +
      old_run + " --out " + (dir_ / "old").string()));
  ASSERT_EQ(recorded.status, 0) << recorded.output;

  const std::string scenario = test::smallScenario(dir_, 800);
  const std::string options = scenario + " --algo qlearning,sarsa --seeds 1-2";
  const test::HeldDomain held(190, 40);
  const int domain = held.id();
  auto launched = std::async(std::launch::async, [&] {
    return test::runCommand(test::skyroute("launch " + options + " --domain " +
                                           std::to_string(domain) + " --out " +
                                           (dir_ / "dist").string()));
  });
  ASSERT_TRUE(
      test::waitForLogLine(dir_ / "dist" / "logs" / "skyroute-world.log", "environments ready"));

  std::atomic<bool> done{false};
  std::vector<std::future<void>> floods;
  for (int i = 0; i < 4; ++i) {
    floods.push_back(std::async(std::launch::async, [&] {
      while (!done) {
        test::runCommand(
            test::skyroute("replay " + old_run + " --fast --domain " + std::to_string(domain)));
      }
    }));
  }
  test::ForeignWriter<msg::ActionBatchPubSubType> actions(domain, topic::kAction);
  test::ForeignWriter<msg::LinkReportPubSubType> reports(domain, topic::kLinkReport);
  long long written = 0;
  while (launched.wait_for(std::chrono::milliseconds(0)) != std::future_status::ready) {
    msg::ActionBatch action;
    action.run_id("foreign");
    action.tick(static_cast<std::uint32_t>(written));
    action.actions({0, 1, 2, 3});
    msg::LinkReport report;
    report.run_id("foreign");
    report.tick(static_cast<std::uint32_t>(written));
    if (actions.writer()->write(&action)) ++written;
    reports.writer()->write(&report);
    // A thousand of each a second: the replays already take what CPU is left.
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  done = true;
  for (auto& f : floods) f.get();

  const auto result = launched.get();
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_GT(written, 1000);
  const auto inproc = test::runCommand(
      test::skyroute("train " + options + " --inproc --out " + (dir_ / "inproc").string()));
  ASSERT_EQ(inproc.status, 0) << inproc.output;
  for (const char* file : {"curves.csv", "paths.csv", "summary.json"}) {
    EXPECT_TRUE(test::readFile(dir_ / "dist" / file) == test::readFile(dir_ / "inproc" / file))
        << file << " differs from the in-process run";
  }
  const std::string world_log = test::readFile(dir_ / "dist" / "logs" / "skyroute-world.log");
  EXPECT_THAT(world_log, HasSubstr("skyroute_action: unknown run id"));
  EXPECT_THAT(world_log, HasSubstr("skyroute_link_report: unknown run id"));
}

}  // namespace
}  // namespace skyroute
