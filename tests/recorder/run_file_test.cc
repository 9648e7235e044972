// Reading a run back: what the payloads of a run file say, and payloads that decode but
// do not hold together (counted as undecodable, never a crash), and what `skyroute info`
// says of a complete file none of whose results decode.
#include "recorder/playback/run_file.h"

#include <unistd.h>

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "idl/skyroute_runPubSubTypes.h"
#include "recorder/sqlite_run_storage.h"
#include "tests/apps/process_test_util.h"
#include "transport/dds_node.h"
#include "transport/messages.h"
#include "transport/payload_codec.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;

StoredSample policySample(const msg::Policy& policy, std::int64_t sequence) {
  StoredSample s;
  s.topic = topic::kPolicy;
  s.type = "skyroute::msg::Policy";
  s.payload = encodePayload<msg::PolicyPubSubType>(policy);
  s.writer_guid = "test";
  s.sequence = sequence;
  s.receive_time_ns = sequence;
  return s;
}

TEST(RunFile, APolicyWhoseLengthsDisagreeIsCountedNotFatal) {
  const fs::path path =
      fs::temp_directory_path() / ("skyroute_run_file_" + std::to_string(getpid()) + ".db");
  fs::remove(path);
  RunResult good;
  good.algorithm = "qlearning";
  good.seed = 3;
  good.curve = {{0, -5.0, 5, 0.5, 1.0, true}};
  good.greedy.path = {{0, 0}, {1, 0}};
  msg::Policy bad = toPolicyMsg("r", good);
  bad.seed(4);
  bad.curve_return().push_back(1.0);  // two returns for one episode
  {
    SqliteRunWriter writer(path.string());
    writer.setMetadata("run_id", "r");
    writer.write(policySample(toPolicyMsg("r", good), 1));
    writer.write(policySample(bad, 2));
    writer.finish();
  }
  const RunFileContents run = readRunFile(SqliteRunReader(path.string()), path.string());
  EXPECT_EQ(run.undecodable, 1);
  ASSERT_EQ(run.policies.size(), 1u);
  const RunResult& read = run.policies.at({"qlearning", 3});
  EXPECT_EQ(read.greedy.path, good.greedy.path);
  EXPECT_EQ(read.curve.size(), 1u);
  EXPECT_EQ(run.runId(), "r");
  EXPECT_TRUE(run.complete);
  fs::remove(path);
}

// Issue 30 item 14: a complete file whose policies do not decode said "the run did not
// get as far", as if the run had stopped early.
TEST(RunFile, InfoSaysHowManySamplesDoNotDecode) {
  const fs::path path =
      fs::temp_directory_path() / ("skyroute_run_info_" + std::to_string(getpid()) + ".db");
  fs::remove(path);
  {
    SqliteRunWriter writer(path.string());
    writer.setMetadata("run_id", "r");
    for (std::int64_t sequence : {1, 2}) {
      StoredSample s = policySample(msg::Policy(), sequence);
      s.payload = {0x01, 0x02, 0x6e, 0x6f};  // not a Policy in CDR
      writer.write(s);
    }
    writer.finish();
  }
  const auto info = test::runCommand(test::skyroute("info " + path.string()));
  EXPECT_EQ(info.status, 0) << info.output;
  EXPECT_THAT(info.output, ::testing::HasSubstr("(complete)"));
  EXPECT_THAT(info.output,
              ::testing::HasSubstr("results: none: 2 samples of the scenario, radio map and "
                                   "policy topics do not decode"));
  fs::remove(path);
}

}  // namespace
}  // namespace skyroute
