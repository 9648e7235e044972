// A malformed or out-of-place message is counted, logged once with its source and
// dropped; the lockstep goes on as if it had never come. The test plays the learner
// against real world and channel processes.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/lockstep.h"
#include "idl/skyroute_runPubSubTypes.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "launcher/supervisor.h"
#include "tests/apps/foreign_writer.h"
#include "tests/apps/process_test_util.h"
#include "tests/test_domain.h"
#include "transport/control.h"
#include "transport/dds_node.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kSmall = std::string(SKYROUTE_SOURCE_DIR) + "/tests/data/small.yaml";

msg::ActionBatch actions(const std::string& run_id, std::uint32_t tick,
                         std::vector<std::int32_t> a) {
  msg::ActionBatch m;
  m.run_id(run_id);
  m.tick(tick);
  m.actions(std::move(a));
  return m;
}

TEST(BadMessages, AreCountedAndDroppedWithoutDesynchronisingTheLockstep) {
  const std::string run_id = "badmsg" + std::to_string(getpid());
  const test::HeldDomain held(200, 30);
  const int domain = held.id();
  const fs::path dir = fs::temp_directory_path() / run_id;
  fs::create_directories(dir);
  const std::string bin = SKYROUTE_BIN_DIR;
  const std::vector<std::string> common = {
      kSmall, "--run-id", run_id, "--domain", std::to_string(domain), "--timeout", "20"};
  std::vector<std::string> channel_args = {bin + "/skyroute-channel"};
  channel_args.insert(channel_args.end(), common.begin(), common.end());
  std::vector<std::string> world_args = {bin + "/skyroute-world"};
  world_args.insert(world_args.end(), common.begin(), common.end());
  world_args.insert(world_args.end(), {"--algo", "qlearning", "--seeds", "1"});  // one slot

  std::atomic<bool> stop{false};
  DdsNode node("test-learner", domain, qosFilePath());
  auto* action_writer =
      node.makeWriter<msg::ActionBatchPubSubType>(topic::kAction, profile::kLockstep);
  auto* fake_report_writer =
      node.makeWriter<msg::LinkReportPubSubType>(topic::kLinkReport, profile::kLockstep);
  auto* observation_reader =
      node.makeReader<msg::ObservationBatchPubSubType>(topic::kObservation, profile::kLockstep);
  auto* control_writer =
      node.makeWriter<msg::ControlPubSubType>(topic::kControl, profile::kRecords);
  // A foreign tool's writer, which knows nothing of skyroute's run id filter.
  test::ForeignWriter<msg::ActionBatchPubSubType> foreign(domain, topic::kAction);

  ChildProcess channel("skyroute-channel", channel_args, (dir / "channel.log").string());
  ChildProcess world("skyroute-world", world_args, (dir / "world.log").string());
  ASSERT_TRUE(waitForReaders(action_writer, 1, std::chrono::seconds(20), stop));
  ASSERT_TRUE(waitForWriters(observation_reader, 1, std::chrono::seconds(20), stop));
  for (int i = 0; i < 200 && test::readFile(dir / "world.log").find("ready") == std::string::npos;
       ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }

  DataWaiter waiter;
  waiter.attach(observation_reader);
  const auto nextObservation = [&](std::uint32_t tick) {
    std::optional<msg::ObservationBatch> got;
    while (!got && waiter.wait(std::chrono::seconds(10), stop)) {
      takeAll<msg::ObservationBatch>(observation_reader,
                                     [&](const msg::ObservationBatch& m, const auto&) {
                                       EXPECT_EQ(m.tick(), tick);
                                       got = m;
                                     });
    }
    return got;
  };

  // Five bad action batches: another run's (from the foreign tool and from a skyroute
  // writer), a step out of order, the wrong batch size, a move outside the action set.
  // None may produce an observation.
  ASSERT_TRUE(waitForReaders(foreign.writer(), 1, std::chrono::seconds(20), stop));
  auto bad1 = actions("someone-else", 0, {kActionReset});
  auto bad2 = actions(run_id, 5, {kActionReset});
  auto bad3 = actions(run_id, 0, {kActionReset, kActionReset});
  auto bad4 = actions(run_id, 0, {99});
  foreign.writer()->write(&bad1);
  for (msg::ActionBatch* m : {&bad1, &bad2, &bad3, &bad4}) action_writer->write(m);
  // Discovery is not symmetric: the foreign writer may know the world's reader before the
  // reader knows the writer, and then drops the first sending; the writer's heartbeat (every
  // 3 s by default) would resend it after the world has shut down. Its acknowledgement says
  // the world has it.
  ASSERT_EQ(foreign.writer()->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(20, 0)),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);

  auto reset = actions(run_id, 0, {kActionReset});
  action_writer->write(&reset);
  const auto first = nextObservation(0);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->cell(), std::vector<std::int32_t>{12});  // start (0, 1) on 12 columns
  EXPECT_EQ(first->flags()[0] & kAfterReset, kAfterReset);

  // A forged link report with a NaN races the channel's own: it is dropped either way.
  auto step = actions(run_id, 1, {0});
  action_writer->write(&step);
  msg::LinkReport forged;
  forged.run_id(run_id);
  forged.tick(1);
  forged.neighbours(1);
  forged.serving_site({0});
  forged.reliable({1});
  forged.link_site({0});
  forged.link_rsrp_dbm({std::nan("")});
  forged.link_rsrq_db({-10.0});
  forged.link_distance_m({100.0});
  fake_report_writer->write(&forged);
  const auto second = nextObservation(1);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->cell(), std::vector<std::int32_t>{13});  // one cell east
  EXPECT_TRUE(std::isfinite(second->link_rsrp_dbm()[0]));

  sendControl(control_writer, run_id, "test-learner", command::kShutdown);
  for (int i = 0; i < 200 && (world.running() || channel.running()); ++i) {
    world.poll();
    channel.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  ASSERT_TRUE(world.poll());
  EXPECT_TRUE(exitedCleanly(*world.poll())) << describeWaitStatus(*world.poll());
  const std::string log = test::readFile(dir / "world.log");
  EXPECT_THAT(log, HasSubstr("6 bad messages dropped"));
  EXPECT_THAT(log, HasSubstr("[skyroute_action: unknown run id] x2"));
  EXPECT_THAT(log, HasSubstr("skyroute_action: step number out of order"));
  EXPECT_THAT(log, HasSubstr("skyroute_action: action batch of 2 slots, expected 1"));
  EXPECT_THAT(log, HasSubstr("skyroute_action: slot 0: action 99 is outside the action set"));
  EXPECT_THAT(log, HasSubstr("skyroute_link_report:"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace skyroute
