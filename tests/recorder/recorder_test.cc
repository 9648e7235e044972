// Recording a distributed run as users do it (`skyroute launch --record`), and reading it
// back with `skyroute info`: nothing lost at batch 1 or 1024, a killed recorder leaves a
// sound file marked incomplete, bad paths and bad files are refused clearly.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <nlohmann/json.hpp>

#include "idl/skyroute_runPubSubTypes.h"
#include "tests/apps/process_test_util.h"
#include "tests/test_domain.h"
#include "transport/dds_node.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;
using test::readFile;
using test::runCommand;
using test::skyroute;
using ::testing::HasSubstr;

const std::string kSmall = std::string(SKYROUTE_SOURCE_DIR) + "/tests/data/small.yaml";

class Recording : public test::TempDirTest {
 protected:
  long long sentBy(const std::string& learner_log, const std::string& topic) {
    std::smatch match;
    const std::regex pattern(topic + "=([0-9]+)");
    if (!std::regex_search(learner_log, match, pattern)) return -1;
    return std::stoll(match[1]);
  }
};

TEST_F(Recording, NothingIsLostAtBatch1AndBatch1024) {
  // 4 learners x 1 env, then 4 learners x 256 envs = 1024 slots per message.
  for (const char* envs : {"1", "256"}) {
    const fs::path out = dir_ / (std::string("out") + envs);
    const std::string db = (dir_ / (std::string("run") + envs + ".db")).string();
    const auto o = runCommand(skyroute(
        "launch " + kSmall + " --algo qlearning,sarsa --seeds 1-2 --parallel-envs " + envs +
        " --record " + db + " --record-topics all --answer-every-query --out " + out.string()));
    ASSERT_EQ(o.status, 0) << o.output;
    const std::string learner_log = readFile(out / "logs" / "skyroute-learner.log");
    const long long actions = sentBy(learner_log, "skyroute_action");
    ASSERT_GT(actions, 0) << learner_log;

    const auto info = runCommand(skyroute("info --json " + db));
    ASSERT_EQ(info.status, 0) << info.output;
    const auto j = nlohmann::json::parse(info.output);
    EXPECT_TRUE(j["complete"].get<bool>());
    EXPECT_EQ(j["link_queries_answered_by"], "channel");  // --answer-every-query
    std::map<std::string, long long> recorded;
    for (const auto& t : j["topics"]) recorded[t["name"]] = t["count"];
    // Every action gets exactly one query, one report and one observation.
    EXPECT_EQ(recorded["skyroute_action"], actions) << envs;
    EXPECT_EQ(recorded["skyroute_link_query"], actions) << envs;
    EXPECT_EQ(recorded["skyroute_link_report"], actions) << envs;
    EXPECT_EQ(recorded["skyroute_observation"], actions) << envs;
    EXPECT_EQ(recorded["skyroute_episode_stats"], sentBy(learner_log, "skyroute_episode_stats"))
        << envs;
    EXPECT_EQ(recorded["skyroute_policy"], 5) << envs;  // 4 learners and the optimum
    EXPECT_EQ(recorded["skyroute_radio_map"], 1);
    EXPECT_EQ(recorded["skyroute_scenario"], 1);
    EXPECT_EQ(recorded["skyroute_control"], 3);  // world ready, channel ready, shutdown
    // The results in the file are the results of the run.
    const auto summary = nlohmann::json::parse(readFile(out / "summary.json"));
    EXPECT_EQ(j["algorithms"], summary["algorithms"]);
    for (const char* column : {"energy_wh", "energy_j_per_km", "outage_share", "outages",
                               "longest_outage_m", "longest_outage_s", "handovers"}) {
      EXPECT_TRUE(j["algorithms"]["qlearning"].contains(column)) << column;
    }
  }
}

// By default the channel says its answers are its radio map's and the world answers the
// link queries itself: no link_query or link_report sample flows, the run file's radio
// map says so, and the run resimulates to the bit as a run asked each step does.
TEST_F(Recording, ARunAnsweredFromTheMapRecordsNoLinkTopicsAndSaysSo) {
  const std::string scenario = test::smallScenario(dir_, 50);
  const std::string db = (dir_ / "map.db").string();
  const auto o =
      runCommand(skyroute("launch " + scenario + " --algo qlearning --seeds 1 " + "--record " + db +
                          " --record-topics all --out " + (dir_ / "map").string()));
  ASSERT_EQ(o.status, 0) << o.output;
  const auto info = runCommand(skyroute("info --json " + db));
  ASSERT_EQ(info.status, 0) << info.output;
  const auto j = nlohmann::json::parse(info.output);
  EXPECT_EQ(j["link_queries_answered_by"], "world");
  EXPECT_THAT(runCommand(skyroute("info " + db)).output,
              HasSubstr("link queries: answered by the world from the channel's radio map"));
  std::map<std::string, long long> recorded;
  for (const auto& t : j["topics"]) recorded[t["name"]] = t["count"];
  EXPECT_EQ(recorded.count("skyroute_link_query"), 0u);
  EXPECT_EQ(recorded.count("skyroute_link_report"), 0u);
  EXPECT_GT(recorded["skyroute_observation"], 0);
  EXPECT_EQ(recorded["skyroute_observation"], recorded["skyroute_action"]);
  const auto radio =
      runCommand(skyroute("export " + db + " --format csv --topics " + "skyroute_radio_map --out " +
                          (dir_ / "radio.csv").string()));
  ASSERT_EQ(radio.status, 0) << radio.output;
  // The run file says which way the run went: the radio map's answers_from_map column.
  std::istringstream csv(readFile(dir_ / "radio.csv"));
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  const auto columnOf = [](const std::string& line, std::size_t index) {
    std::istringstream cells(line);
    std::string cell;
    for (std::size_t i = 0; i <= index; ++i) std::getline(cells, cell, ',');
    return cell;
  };
  const std::string before = header.substr(0, header.find("answers_from_map"));
  ASSERT_NE(before.size(), header.size()) << header;
  EXPECT_EQ(columnOf(row, static_cast<std::size_t>(std::count(before.begin(), before.end(), ','))),
            "1");
  const auto resimulate = runCommand(skyroute("replay --resimulate " + db));
  EXPECT_EQ(resimulate.status, 0) << resimulate.output;
  const auto asked =
      runCommand(skyroute("launch " + scenario + " --algo qlearning --seeds 1 " +
                          "--answer-every-query --out " + (dir_ / "asked").string()));
  ASSERT_EQ(asked.status, 0) << asked.output;
  for (const char* file : {"curves.csv", "paths.csv", "summary.json"})
    EXPECT_EQ(readFile(dir_ / "map" / file), readFile(dir_ / "asked" / file)) << file;
  EXPECT_THAT(readFile(dir_ / "map" / "logs" / "skyroute-channel.log"),
              HasSubstr("its answers are the map's"));
  EXPECT_THAT(readFile(dir_ / "asked" / "logs" / "skyroute-channel.log"),
              HasSubstr("answering every link query"));
}

// --record-exclude and --record-topics choose what the file holds, as `ros2 bag record`'s
// --exclude and topic list do; control is always recorded; the run is the same run, and
// the processes wait only for the recorder's readers of what it records.
TEST_F(Recording, RecordTopicsAndRecordExcludeChooseWhatIsRecorded) {
  const std::string scenario = test::smallScenario(dir_, 50);
  const auto topicsOf = [&](const std::string& db) {
    const auto info = runCommand(skyroute("info --json " + db));
    EXPECT_EQ(info.status, 0) << info.output;
    const auto j = nlohmann::json::parse(info.output);
    EXPECT_TRUE(j["complete"].get<bool>());
    std::set<std::string> names;
    for (const auto& t : j["topics"]) names.insert(t["name"].get<std::string>());
    return names;
  };
  const std::string excluded = (dir_ / "excluded.db").string();
  const auto a = runCommand(
      skyroute("launch " + scenario + " --algo qlearning --seeds 1 --record " + excluded +
               " --out " + (dir_ / "a").string()));  // the default leaves the derived two out
  ASSERT_EQ(a.status, 0) << a.output;
  EXPECT_EQ(topicsOf(excluded),
            (std::set<std::string>{"skyroute_action", "skyroute_control", "skyroute_episode_stats",
                                   "skyroute_policy", "skyroute_radio_map", "skyroute_scenario"}));
  const std::string policies = (dir_ / "policies.db").string();
  const auto b = runCommand(
      skyroute("launch " + scenario + " --algo qlearning --seeds 1 --record " + policies +
               " --record-topics skyroute_policy --out " + (dir_ / "b").string()));
  ASSERT_EQ(b.status, 0) << b.output;
  EXPECT_EQ(topicsOf(policies), (std::set<std::string>{"skyroute_control", "skyroute_policy"}));
  EXPECT_EQ(readFile(dir_ / "a" / "curves.csv"), readFile(dir_ / "b" / "curves.csv"));
  const auto resimulate = runCommand(skyroute("replay --resimulate " + excluded));
  EXPECT_EQ(resimulate.status, 2);
  EXPECT_THAT(resimulate.output, HasSubstr("holds no skyroute_observation samples"));
  EXPECT_THAT(resimulate.output, HasSubstr("record with --record-topics all to resimulate"));

  const auto bad =
      runCommand(skyroute("launch " + scenario + " --record " + (dir_ / "c.db").string() +
                          " --record-topics skyroute_heartbeat --out " + (dir_ / "c").string()));
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.output, HasSubstr("--record-topics: no topic skyroute_heartbeat to record"));
  EXPECT_FALSE(fs::exists(dir_ / "c"));
  const auto mixed =
      runCommand(skyroute("launch " + scenario + " --record " + (dir_ / "d.db").string() +
                          " --record-topics all,skyroute_policy --out " + (dir_ / "d").string()));
  EXPECT_EQ(mixed.status, 2);
  EXPECT_THAT(mixed.output, HasSubstr("--record-topics: all stands alone (every topic)"));
}

TEST_F(Recording, AKilledRecorderLeavesASoundFileMarkedIncomplete) {
  std::string text = readFile(kSmall);
  text.replace(text.find("episodes: 200"), 13, "episodes: 20000");
  const std::string scenario = (dir_ / "long.yaml").string();
  std::ofstream(scenario) << text;
  const std::string db = (dir_ / "run.db").string();
  const std::string run_id = "reckill" + std::to_string(getpid());
  auto launched = std::async(std::launch::async, [&] {
    return runCommand(skyroute("launch " + scenario + " --algo qlearning --seeds 1-2 --run-id " +
                               run_id + " --record " + db + " --out " + (dir_ / "o").string()));
  });
  const fs::path world_log = dir_ / "o" / "logs" / "skyroute-world.log";
  for (int i = 0; i < 300 && readFile(world_log).find("environments ready") == std::string::npos;
       ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(runCommand("pkill -KILL -f -- '[s]kyroute-recorder .*" + run_id + "'").status, 0);
  const auto result = launched.get();
  EXPECT_NE(result.status, 0);
  EXPECT_THAT(result.output, HasSubstr("skyroute-recorder was killed by signal 9"));
  EXPECT_EQ(test::processesMentioning(run_id), 0);

  EXPECT_EQ(runCommand("sqlite3 " + db + " 'PRAGMA integrity_check'").output, "ok\n");
  const auto info = runCommand(skyroute("info " + db));
  EXPECT_EQ(info.status, 0) << info.output;
  EXPECT_THAT(info.output, HasSubstr("INCOMPLETE"));
  const auto j = nlohmann::json::parse(runCommand(skyroute("info --json " + db)).output);
  EXPECT_FALSE(j["complete"].get<bool>());
  long long actions = 0;
  for (const auto& t : j["topics"])
    if (t["name"] == "skyroute_action") actions = t["count"];
  EXPECT_GT(actions, 100);  // 1.5 s of stepping were committed before the kill
  // What the incomplete file holds still resimulates bit for bit; that it ends early is
  // said, and is not a difference (exit 0, not 1).
  const auto resimulated = runCommand(skyroute("replay --resimulate " + db));
  EXPECT_EQ(resimulated.status, 0) << resimulated.output;
  EXPECT_THAT(resimulated.output, HasSubstr("the recording is INCOMPLETE"));
  EXPECT_THAT(resimulated.output, HasSubstr("every observation it holds matches"));
}

// A reader holding a read transaction on the live file (`skyroute info` in a loop,
// sqlite3, pandas) when the recorder finishes must not cost the run: it used to fail the
// recorder with "database is locked" and the launcher wrote no results.
TEST_F(Recording, AReaderHoldingTheFileNeverStopsTheRun) {
  const std::string db = (dir_ / "run.db").string();
  auto launched = std::async(std::launch::async, [&] {
    return runCommand(skyroute("launch " + kSmall + " --algo qlearning --seeds 1-2 --record " + db +
                               " --out " + (dir_ / "o").string()));
  });
  // A read transaction, once the recorder has made its tables.
  sqlite3* reader = nullptr;
  for (int i = 0; i < 300 && !reader; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!fs::exists(db)) continue;
    sqlite3_open_v2(db.c_str(), &reader, SQLITE_OPEN_READONLY, nullptr);
    if (sqlite3_exec(reader, "BEGIN; SELECT COUNT(*) FROM chunks;", nullptr, nullptr, nullptr) !=
        SQLITE_OK) {
      sqlite3_close(reader);
      reader = nullptr;
    }
  }
  ASSERT_NE(reader, nullptr) << "no readable run file";
  const auto o = launched.get();  // the transaction is held all the while
  sqlite3_exec(reader, "COMMIT", nullptr, nullptr, nullptr);
  sqlite3_close(reader);
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_TRUE(fs::exists(dir_ / "o" / "summary.json"));
  const auto info = runCommand(skyroute("info --json " + db));
  ASSERT_EQ(info.status, 0) << info.output;
  EXPECT_TRUE(nlohmann::json::parse(info.output)["complete"].get<bool>());
}

TEST_F(Recording, AnUnwritableRecordPathIsRefusedBeforeAnythingStarts) {
  const auto o = runCommand(skyroute(
      "launch " + kSmall + " --record /nonexistent-dir/run.db --out " + (dir_ / "o").string()));
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output,
              HasSubstr("--record /nonexistent-dir/run.db: no directory /nonexistent-dir"));
  EXPECT_FALSE(fs::exists(dir_ / "o"));
  // Inside --out the directory is made with the results, as make demo does it.
  const auto inside = runCommand(
      skyroute("launch " + kSmall + " --algo qlearning --seeds 1 --out " + (dir_ / "new").string() +
               " --record " + (dir_ / "new" / "run.db").string()));
  EXPECT_EQ(inside.status, 0) << inside.output;
  EXPECT_TRUE(fs::exists(dir_ / "new" / "run.db"));
  const std::string existing = (dir_ / "exists.db").string();
  std::ofstream(existing) << "x";
  EXPECT_EQ(runCommand(skyroute("launch " + kSmall + " --record " + existing)).status, 2);
}

TEST_F(Recording, AFullDiskStopsTheRunNamingTheRecorderAndTheCause) {
  const fs::path tiny = dir_ / "tiny";
  fs::create_directories(tiny);
  if (runCommand("mount -t tmpfs -o size=300k tmpfs " + tiny.string()).status != 0) {
    GTEST_SKIP() << "cannot mount a small tmpfs here (needs root)";
  }
  const auto o =
      runCommand(skyroute("launch " + kSmall + " --algo qlearning --seeds 1-2 --record " +
                          (tiny / "run.db").string() + " --out " + (dir_ / "o").string()));
  runCommand("umount " + tiny.string());
  EXPECT_NE(o.status, 0);
  EXPECT_THAT(o.output, HasSubstr("skyroute-recorder aborted the run: "));
  EXPECT_THAT(o.output, HasSubstr("database or disk is full"));
}

// The recorder dies after the learner has ended the run: the results stand and are
// written, the run exits 4 naming the recorder, and the run file is sound and marked
// incomplete. A writer of the run's that the test keeps open holds the recorder (it
// waits for every writer of the run to leave), so it is surely alive when it is killed.
TEST_F(Recording, ARecorderLostAfterTheRunEndedLosesOnlyTheRecording) {
  const std::string run_id = "recfail" + std::to_string(getpid());
  const test::HeldDomain held(160, 20);
  const int domain = held.id();
  DdsNode lingering("test-lingering-writer", domain, qosFilePath(), nullptr, run_id);
  lingering.makeWriter<msg::EpisodeStatsPubSubType>(topic::kEpisodeStats, profile::kRecords);
  const std::string db = (dir_ / "run.db").string();
  auto launched = std::async(std::launch::async, [&] {
    return runCommand(skyroute("launch " + kSmall + " --algo qlearning --seeds 1 --run-id " +
                               run_id + " --domain " + std::to_string(domain) + " --record " + db +
                               " --out " + (dir_ / "o").string()));
  });
  ASSERT_TRUE(test::waitForLogLine(dir_ / "o" / "logs" / "skyroute-learner.log", "sent:"));
  ASSERT_EQ(
      runCommand("pkill -KILL -f -- '" + test::pgrepPattern("skyroute-recorder .*" + run_id) + "'")
          .status,
      0);
  const auto o = launched.get();
  EXPECT_EQ(o.status, 4) << o.output;
  EXPECT_THAT(o.output, HasSubstr("Table II"));
  EXPECT_THAT(o.output, HasSubstr("error: the run ended and its results are written, but its "
                                  "recording failed: skyroute-recorder was killed by signal 9"));
  for (const char* file : {"summary.json", "curves.csv", "paths.csv"})
    EXPECT_TRUE(fs::exists(dir_ / "o" / file)) << file;
  const auto info = runCommand(skyroute("info " + db));
  EXPECT_EQ(info.status, 0) << info.output;
  EXPECT_THAT(info.output, HasSubstr("INCOMPLETE: the recorder did not finish it"));
  EXPECT_EQ(test::processesMentioning(run_id), 0) << "processes left behind";
}

TEST_F(Recording, InfoRefusesWhatIsNotARunFile) {
  const std::string text = (dir_ / "notes.txt").string();
  std::ofstream(text) << "not a run\n";
  const auto o = runCommand(skyroute("info " + text));
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr(text + ": not a skyroute run file"));
  EXPECT_EQ(runCommand(skyroute("info " + (dir_ / "missing.db").string())).status, 2);
}

}  // namespace
}  // namespace skyroute
