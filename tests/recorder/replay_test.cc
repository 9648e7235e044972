// `skyroute replay`: the recorded actions resimulate to the recorded observations bit
// for bit, a tampered recording is caught at its first difference, and a replay reaches
// any DDS subscriber like a live run.
#include <unistd.h>

#include <sqlite3.h>

#include <filesystem>
#include <future>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "idl/skyroute_runPubSubTypes.h"
#include "recorder/sample_chunk.h"
#include "tests/apps/process_test_util.h"
#include "tests/test_domain.h"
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
                                       "--parallel-envs 3 --quiet --record-topics all "
                                       "--record " +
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
  // observations are stored in zstd chunks: decode the chunk that holds the eleventh,
  // change that byte, encode and compress the chunk again.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(copy.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* q = nullptr;
  sqlite3_prepare_v2(db,
                     "SELECT c.id, c.count, c.size, c.data FROM chunks c JOIN topics t ON t.id = "
                     "c.topic_id WHERE t.name = 'skyroute_observation' ORDER BY c.first_sample",
                     -1, &q, nullptr);
  std::int64_t skip = 10;
  while (true) {
    ASSERT_EQ(sqlite3_step(q), SQLITE_ROW);
    if (skip < sqlite3_column_int64(q, 1)) break;
    skip -= sqlite3_column_int64(q, 1);
  }
  const std::int64_t id = sqlite3_column_int64(q, 0);
  const DecodedChunk chunk =
      decodeChunk(static_cast<const std::uint8_t*>(sqlite3_column_blob(q, 3)),
                  static_cast<std::size_t>(sqlite3_column_bytes(q, 3)), sqlite3_column_int64(q, 2),
                  sqlite3_column_int64(q, 1), "tampered", true);
  sqlite3_finalize(q);
  ChunkBuilder tampered;
  for (std::size_t i = 0; i < chunk.entries.size(); ++i) {
    const ChunkEntry& e = chunk.entries[i];
    StoredSample sample;
    sample.sequence = e.sequence;
    sample.source_time_ns = e.source_ns;
    sample.receive_time_ns = e.receive_ns;
    const std::uint8_t* payload = chunk.bytes.data() + e.payload_offset;
    sample.payload.assign(payload, payload + e.payload_size);
    if (static_cast<std::int64_t>(i) == skip) sample.payload.back() ^= 0x01;
    tampered.add(e.index, e.writer, sample);
  }
  const std::vector<std::uint8_t> stored = compressChunk(tampered.encode(), 1);
  sqlite3_prepare_v2(db, "UPDATE chunks SET data = ? WHERE id = ?", -1, &q, nullptr);
  sqlite3_bind_blob(q, 1, stored.data(), static_cast<int>(stored.size()), SQLITE_STATIC);
  sqlite3_bind_int64(q, 2, id);
  ASSERT_EQ(sqlite3_step(q), SQLITE_DONE);
  sqlite3_finalize(q);
  sqlite3_close(db);
  const auto o = runCommand(skyroute("replay --resimulate " + copy));
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_THAT(o.output, HasSubstr("MISMATCH at tick 10 after 10 matching ticks: link_distance_m["));
}

TEST_F(Replay, ReplayReachesAnySubscriberLikeALiveRun) {
  const test::HeldDomain held(180, 40);
  const int domain = held.id();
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
  const test::HeldDomain held(180, 40);
  const int domain = held.id();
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
