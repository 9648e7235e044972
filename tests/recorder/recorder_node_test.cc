// The recorder process's logic with a fake RunWriter, through the RunWriter interface it
// is handed: what it stores of a run, when it finishes the file, and what it does when
// the storage fails. DDS is real (a domain of this test's own), the storage is not.
#include "recorder/node/recorder_node.h"

#include <unistd.h>

#include <future>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/exit_status.h"
#include "idl/skyroute_runPubSubTypes.h"
#include "tests/test_domain.h"
#include "transport/control.h"
#include "transport/dds_node.h"
#include "transport/payload_codec.h"

namespace skyroute {
namespace {

using ::testing::HasSubstr;

// Keeps what the recorder stores; with `fail_at`, the write of that sample throws as a
// full disk would.
class FakeRunWriter : public RunWriter {
 public:
  explicit FakeRunWriter(int fail_at = -1) : fail_at_(fail_at) {}
  void setMetadata(const std::string& key, const std::string& value) override {
    metadata[key] = value;
  }
  using RunWriter::write;  // the moving overload forwards here
  void write(const StoredSample& sample) override {
    if (static_cast<int>(samples.size()) == fail_at_) throw RunStorageError("disk full (fake)");
    samples.push_back(sample);
  }
  void commit() override { ++commits; }
  void finish() override { finished = true; }

  std::map<std::string, std::string> metadata;
  std::vector<StoredSample> samples;
  int commits = 0;
  bool finished = false;

 private:
  int fail_at_;
};

int testDomain() {
  static const test::HeldDomain held(170, 50);
  return held.id();
}

RecorderOptions options() {
  RecorderOptions o;
  o.out = "fake.db";
  o.run_id = "fake-run";
  o.domain = testDomain();
  o.timeout_s = 5.0;
  return o;
}

// A peer of the run that sends control messages once the recorder reads them.
class Peer {
 public:
  Peer() : node_("test-peer", testDomain(), qosFilePath()) {
    writer_ = node_.makeWriter<msg::ControlPubSubType>(topic::kControl, profile::kRecords);
    reader_ = node_.makeReader<msg::ControlPubSubType>(topic::kControl, profile::kRecords);
  }
  bool recorderListens() {
    // Our own reader, and the raw reader the recorder makes once it discovers us.
    return waitForReaders(writer_, 2, std::chrono::seconds(10), never_);
  }
  void send(const char* command) { sendControl(writer_, "fake-run", "test-peer", command); }
  // The first abort on the control topic, and who sent it.
  std::optional<msg::Control> abortSeen() {
    for (int i = 0; i < 100; ++i) {
      std::optional<msg::Control> seen;
      takeAll<msg::Control>(reader_, [&](const msg::Control& m, const auto&) {
        if (m.command() == command::kAbort) seen = m;
      });
      if (seen) return seen;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return std::nullopt;
  }

 private:
  std::atomic<bool> never_{false};
  DdsNode node_;
  eprosima::fastdds::dds::DataWriter* writer_;
  eprosima::fastdds::dds::DataReader* reader_;
};

TEST(RecorderNode, StoresEverySampleAndFinishesTheFileWhenTheRunHasGone) {
  const RecorderOptions o = options();
  FakeRunWriter storage;
  RecorderNode recorder(o, storage);
  auto status = std::async(std::launch::async, [&] { return recorder.run(); });
  {
    Peer peer;
    ASSERT_TRUE(peer.recorderListens());
    peer.send(command::kReady);
    peer.send(command::kShutdown);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }  // the run's last writer leaves: the recorder finishes
  ASSERT_EQ(status.get(), kExitOk);
  EXPECT_TRUE(storage.finished);
  EXPECT_EQ(storage.metadata.count("ended_at"), 1u);
  ASSERT_EQ(storage.samples.size(), 2u);
  std::vector<std::string> commands;
  for (const StoredSample& s : storage.samples) {
    EXPECT_EQ(s.topic, topic::kControl);
    EXPECT_EQ(s.type, "skyroute::msg::Control");
    msg::Control m;
    ASSERT_TRUE(decodePayload<msg::ControlPubSubType>(s.payload, m));
    commands.push_back(m.command());
  }
  EXPECT_EQ(commands, (std::vector<std::string>{command::kReady, command::kShutdown}));
  EXPECT_LT(storage.samples[0].sequence, storage.samples[1].sequence);
}

TEST(RecorderNode, AStorageFailureAbortsTheRunNamingTheCause) {
  const RecorderOptions o = options();
  FakeRunWriter storage(/*fail_at=*/0);
  RecorderNode recorder(o, storage);
  auto status = std::async(std::launch::async, [&] { return recorder.run(); });
  Peer peer;
  ASSERT_TRUE(peer.recorderListens());
  peer.send(command::kReady);
  EXPECT_EQ(status.get(), kExitStorageFailed);
  EXPECT_FALSE(storage.finished);
  const auto abort = peer.abortSeen();
  ASSERT_TRUE(abort.has_value());
  EXPECT_EQ(abort->sender(), "skyroute-recorder");
  EXPECT_EQ(abort->run_id(), "fake-run");
  EXPECT_THAT(abort->reason(), HasSubstr("disk full (fake)"));
}

}  // namespace
}  // namespace skyroute
