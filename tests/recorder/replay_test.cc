// `skyroute replay`: the recorded actions resimulate to the recorded observations bit
// for bit, a tampered recording is caught at its first difference, and a replay reaches
// any DDS subscriber like a live run.
#include <unistd.h>

#include <sqlite3.h>
#include <zlib.h>

#include <filesystem>
#include <future>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "idl/skyroute_runPubSubTypes.h"
#include "tests/apps/process_test_util.h"
#include "transport/dds_node.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;
using test::runCommand;
using test::skyroute;
using ::testing::HasSubstr;

const std::string kSmall = std::string(SKYROUTE_SOURCE_DIR) + "/tests/data/small.yaml";

class Replay : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("skyroute_replay_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    db_ = (dir_ / "run.db").string();
    const auto o = runCommand(skyroute("launch " + kSmall +
                                       " --algo qlearning,sarsa,optimal --seeds 1-2 "
                                       "--parallel-envs 3 --quiet --record " +
                                       db_));
    ASSERT_EQ(o.status, 0) << o.output;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
  static std::string db_;
};
fs::path Replay::dir_;
std::string Replay::db_;

TEST_F(Replay, ResimulatingTheRecordedActionsGivesTheRecordedObservations) {
  const auto o = runCommand(skyroute("replay --resimulate " + db_));
  EXPECT_EQ(o.status, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("every observation matches the recording bit for bit"));
}

TEST_F(Replay, ResimulatingATamperedRecordingNamesTheFirstDifference) {
  const std::string copy = (dir_ / "tampered.db").string();
  fs::copy_file(db_, copy, fs::copy_options::overwrite_existing);
  // The last byte of an observation is the top byte of its last link distance. The
  // stored payload is deflated: inflate, change that byte, deflate again.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(copy.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* q = nullptr;
  sqlite3_prepare_v2(
      db,
      "SELECT s.id, s.payload, s.size, s.encoding FROM samples s JOIN topics t ON "
      "t.id = s.topic_id WHERE t.name = 'skyroute_observation' ORDER BY s.id LIMIT 1 OFFSET 10",
      -1, &q, nullptr);
  ASSERT_EQ(sqlite3_step(q), SQLITE_ROW);
  const std::int64_t id = sqlite3_column_int64(q, 0);
  const auto* blob = static_cast<const Bytef*>(sqlite3_column_blob(q, 1));
  std::vector<std::uint8_t> payload(static_cast<std::size_t>(sqlite3_column_int64(q, 2)));
  ASSERT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(q, 3)), "cdr+zlib");
  uLongf size = payload.size();
  ASSERT_EQ(uncompress(payload.data(), &size, blob, static_cast<uLong>(sqlite3_column_bytes(q, 1))),
            Z_OK);
  sqlite3_finalize(q);
  payload.back() ^= 0x01;
  std::vector<std::uint8_t> deflated(compressBound(static_cast<uLong>(payload.size())));
  uLongf deflated_size = deflated.size();
  ASSERT_EQ(
      compress(deflated.data(), &deflated_size, payload.data(), static_cast<uLong>(payload.size())),
      Z_OK);
  sqlite3_prepare_v2(db, "UPDATE samples SET payload = ? WHERE id = ?", -1, &q, nullptr);
  sqlite3_bind_blob(q, 1, deflated.data(), static_cast<int>(deflated_size), SQLITE_STATIC);
  sqlite3_bind_int64(q, 2, id);
  ASSERT_EQ(sqlite3_step(q), SQLITE_DONE);
  sqlite3_finalize(q);
  sqlite3_close(db);
  const auto o = runCommand(skyroute("replay --resimulate " + copy));
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_THAT(o.output, HasSubstr("MISMATCH at tick 10 after 10 matching ticks: link_distance_m["));
}

TEST_F(Replay, ReplayReachesAnySubscriberLikeALiveRun) {
  const int domain = 180 + static_cast<int>(getpid() % 40);
  std::atomic<bool> stop{false};
  DdsNode node("test-subscriber", domain, qosFilePath());
  auto* policies = node.makeReader<msg::PolicyPubSubType>(topic::kPolicy, profile::kRecords);
  auto replayed = std::async(std::launch::async, [&] {
    return runCommand(
        skyroute("replay --fast --topics skyroute_policy,skyroute_scenario --domain " +
                 std::to_string(domain) + " " + db_));
  });
  DataWaiter waiter;
  waiter.attach(policies);
  std::vector<std::string> received;
  while (received.size() < 5 && waiter.wait(std::chrono::seconds(15), stop)) {
    takeAll<msg::Policy>(policies, [&](const msg::Policy& m, const auto&) {
      received.push_back(m.algorithm() + "/" + std::to_string(m.seed()));
    });
  }
  const auto result = replayed.get();
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("replayed 6 samples of 2 topics"));
  EXPECT_EQ(received, (std::vector<std::string>{"qlearning/1", "qlearning/2", "sarsa/1", "sarsa/2",
                                                "optimal/0"}));
}

TEST_F(Replay, StartAndEndSelectAWindowOfTheRecording) {
  const int domain = 180 + static_cast<int>((getpid() + 7) % 40);
  // Policies are published at the end of the run: a window that stops before the end
  // holds none of them, one that starts at 0 and runs to the end holds all five.
  const auto early =
      runCommand(skyroute("replay --fast --topics skyroute_policy --end 0.001 --domain " +
                          std::to_string(domain) + " " + db_));
  EXPECT_EQ(early.status, 0) << early.output;
  EXPECT_THAT(early.output, HasSubstr("replayed 0 samples of 1 topics"));
  const auto all =
      runCommand(skyroute("replay --fast --topics skyroute_policy --start 0 --domain " +
                          std::to_string(domain) + " " + db_));
  EXPECT_THAT(all.output, HasSubstr("replayed 5 samples of 1 topics"));
}

TEST_F(Replay, RefusesWhatIsNotARunFile) {
  EXPECT_EQ(runCommand(skyroute("replay --resimulate " + (dir_ / "none.db").string())).status, 2);
}

}  // namespace
}  // namespace skyroute
