// `skyroute export RUN.db --format mcap | csv` on a recorded distributed run, read back
// by readers someone else wrote: Foxglove's @mcap/core (the structure, the CRCs, the
// counts) and @foxglove/omgidl-serialization (one message of every channel decoded
// against the IDL schema in the file), compared with `skyroute info --json`; the CSV of
// episode_stats against the run's curves.csv.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/apps/process_test_util.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::readFile;
using test::runCommand;
using test::skyroute;
using ::testing::HasSubstr;

const fs::path kReaders = fs::path(SKYROUTE_SOURCE_DIR) / "tests" / "node";

// One recorded run of the small map (Q-learning and the optimum, one seed) for every test.
class RunExport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("skyroute_run_export_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const auto launch =
        runCommand(skyroute("launch " + test::smallScenario(dir_, 100) +
                            " --algo qlearning,optimal --seeds 1 --record " + run().string() +
                            " --record-topics all --answer-every-query --out " + out().string()));
    ASSERT_EQ(launch.status, 0) << launch.output;
    const auto info = runCommand(skyroute("info " + run().string() + " --json"));
    ASSERT_EQ(info.status, 0) << info.output;
    info_ = json::parse(info.output);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path run() { return dir_ / "run.db"; }
  static fs::path out() { return dir_ / "out"; }

  // The readers need node and tests/node/node_modules (scripts/install-deps.sh).
  static std::string readersMissing() {
    if (std::system("command -v node > /dev/null 2>&1") != 0)
      return "node is not installed: run scripts/install-deps.sh";
    if (!fs::exists(kReaders / "node_modules" / "@mcap" / "core"))
      return "tests/node/node_modules is missing: run scripts/install-deps.sh";
    return "";
  }

  static inline fs::path dir_;
  static inline json info_;
};

TEST_F(RunExport, FoxgloveReadsTheMcapAndDecodesEveryChannel) {
  if (const std::string why = readersMissing(); !why.empty()) GTEST_SKIP() << why;
  const fs::path mcap = dir_ / "run.mcap";
  const auto exported =
      runCommand(skyroute("export " + run().string() + " --format mcap --out " + mcap.string()));
  ASSERT_EQ(exported.status, 0) << exported.output;
  const auto read = runCommand("node " + (kReaders / "read_mcap.js").string() + " " +
                               mcap.string() + " 2>/dev/null");
  ASSERT_EQ(read.status, 0) << read.output;
  const json m = json::parse(read.output);

  // Every recorded topic is a cdr channel with its type's omgidl schema, and holds as many
  // messages as info counts, in the summary's statistics and read back one by one.
  std::map<int, std::string> schema_names;
  for (const json& s : m["schemas"]) {
    EXPECT_EQ(s["encoding"], "omgidl");
    schema_names[s["id"].get<int>()] = s["name"].get<std::string>();
  }
  std::map<std::string, std::string> type_of;
  std::uint64_t total = 0;
  for (const json& t : info_["topics"]) {
    type_of[t["name"].get<std::string>()] = t["type"].get<std::string>();
    EXPECT_EQ(m["counts"][t["name"].get<std::string>()], t["count"]) << t["name"];
    total += t["count"].get<std::uint64_t>();
  }
  ASSERT_EQ(m["channels"].size(), info_["topics"].size());
  for (const json& c : m["channels"]) {
    const std::string topic = c["topic"];
    EXPECT_EQ(c["messageEncoding"], "cdr");
    EXPECT_EQ(schema_names[c["schemaId"].get<int>()], type_of[topic]) << topic;
    EXPECT_EQ(m["statistics"]["channelMessageCounts"][std::to_string(c["id"].get<int>())],
              std::to_string(m["counts"][topic].get<int>()));
  }
  EXPECT_EQ(m["statistics"]["messageCount"], std::to_string(total));
  EXPECT_GE(m["chunks"].get<int>(), 1);
  EXPECT_TRUE(m["log_time_ordered"].get<bool>());
  ASSERT_EQ(m["metadata"].size(), 1u);
  EXPECT_EQ(m["metadata"][0]["name"], "skyroute_run");
  EXPECT_EQ(m["metadata"][0]["metadata"]["run_id"], info_["metadata"]["run_id"]);
  EXPECT_EQ(m["metadata"][0]["metadata"]["complete"], "1");

  // The first message of every channel, decoded by Foxglove against the IDL, says what
  // info says.
  const json& first = m["first"];
  ASSERT_EQ(first.size(), info_["topics"].size());
  for (const auto& [topic, message] : first.items()) {
    EXPECT_EQ(message["run_id"], info_["metadata"]["run_id"]) << topic;
  }
  const json& scenario = info_["scenario"];
  EXPECT_EQ(first["skyroute_radio_map"]["cols"], scenario["grid"]["cols"]);
  EXPECT_EQ(first["skyroute_radio_map"]["rows"], scenario["grid"]["rows"]);
  EXPECT_EQ(first["skyroute_radio_map"]["cell_size_m"], scenario["grid"]["cell_size_m"]);
  EXPECT_EQ(first["skyroute_radio_map"]["model"], scenario["channel_model"]);
  EXPECT_EQ(
      first["skyroute_radio_map"]["serving_site"].size(),
      scenario["grid"]["cols"].get<std::size_t>() * scenario["grid"]["rows"].get<std::size_t>());
  EXPECT_EQ(first["skyroute_scenario"]["algorithms"], "qlearning,optimal");
  EXPECT_EQ(first["skyroute_scenario"]["seeds"], json::array({"1"}));
  const json& policy = first["skyroute_policy"];
  const json& learner = info_["algorithms"][policy["algorithm"].get<std::string>()];
  EXPECT_EQ(policy["path_return"], learner["return"]);
  EXPECT_EQ(policy["path_steps"], learner["steps"]);
  EXPECT_EQ(policy["curve_return"].size(), 100u);  // one per episode
  EXPECT_EQ(first["skyroute_action"]["tick"], 0);
  EXPECT_EQ(first["skyroute_link_report"]["neighbours"], first["skyroute_radio_map"]["neighbours"]);
}

// Lines of a CSV without quoted newlines, split at commas.
std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> cells;
    std::istringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

// The CSV of episode_stats holds curves.csv: the same episodes with the same values,
// character for character, in reception order instead of by learner.
TEST_F(RunExport, TheEpisodeStatsCsvEqualsCurvesCsv) {
  const fs::path csv = dir_ / "episode_stats.csv";
  const auto exported =
      runCommand(skyroute("export " + run().string() +
                          " --format csv --topics skyroute_episode_stats --out " + csv.string()));
  ASSERT_EQ(exported.status, 0) << exported.output;
  EXPECT_THAT(exported.output, HasSubstr("100 rows from "));
  const auto stats = csvRows(readFile(csv)), curves = csvRows(readFile(out() / "curves.csv"));
  ASSERT_EQ(stats.front(), (std::vector<std::string>{
                               "run_id", "tick", "algorithm", "seed", "episode", "episode_return",
                               "steps", "coverage_reliability", "epsilon", "reached_goal"}));
  ASSERT_EQ(curves.front(), (std::vector<std::string>{"algorithm", "seed", "episode", "return",
                                                      "steps", "coverage_reliability", "epsilon"}));
  ASSERT_EQ(stats.size(), curves.size());
  std::vector<std::vector<std::string>> projected;
  for (std::size_t r = 1; r < stats.size(); ++r) {
    const auto& row = stats[r];
    ASSERT_EQ(row.size(), 10u);
    EXPECT_EQ(row[0], info_["metadata"]["run_id"]);
    projected.push_back({row[2], row[3], row[4], row[5], row[6], row[7], row[8]});
  }
  std::vector<std::vector<std::string>> expected(curves.begin() + 1, curves.end());
  const auto byLearnerAndEpisode = [](const auto& a, const auto& b) {
    return std::make_tuple(a[0], std::stoull(a[1]), std::stol(a[2])) <
           std::make_tuple(b[0], std::stoull(b[1]), std::stol(b[2]));
  };
  std::sort(projected.begin(), projected.end(), byLearnerAndEpisode);
  std::sort(expected.begin(), expected.end(), byLearnerAndEpisode);
  EXPECT_EQ(projected, expected);
}

TEST_F(RunExport, BadTopicsAndBadRunFilesExitTwo) {
  const auto topic = runCommand(skyroute("export " + run().string() +
                                         " --format mcap --topics skyroute_nothing --out " +
                                         (dir_ / "x.mcap").string()));
  EXPECT_EQ(topic.status, 2);
  EXPECT_THAT(topic.output, HasSubstr("the run has no topic skyroute_nothing (it has: "));
  const fs::path not_run = dir_ / "not_a_run.db";
  std::ofstream(not_run) << "hello";
  const auto bad = runCommand(skyroute("export " + not_run.string() + " --format mcap --out " +
                                       (dir_ / "y.mcap").string()));
  EXPECT_EQ(bad.status, 2);
  const auto two = runCommand(
      skyroute("export " + run().string() + " --format csv --out " + (dir_ / "z.csv").string()));
  EXPECT_EQ(two.status, 2);
  EXPECT_THAT(two.output, HasSubstr("csv writes one topic: give --topics NAME"));
  const auto rows = runCommand(skyroute(
      "export " + run().string() + " --format csv --topics skyroute_policy --rows nope --out " +
      (dir_ / "z.csv").string()));
  EXPECT_EQ(rows.status, 2);
  EXPECT_THAT(rows.output, HasSubstr("--rows: skyroute::msg::Policy has no sequence nope (it has: "
                                     "q_values, curve_episode"));
  EXPECT_FALSE(fs::exists(dir_ / "z.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "x.mcap"));
  EXPECT_FALSE(fs::exists(dir_ / "y.mcap"));
}

// Found by the second hostile sweep: `export RUN.db --format mcap --out RUN.db` replaced
// the run file with the MCAP (exit 0), `export DIR --out DIR/summary.json` the results;
// `--all --out FILE` gave a raw filesystem error and a missing folder failed only after
// the work. Every output is checked before any work.
TEST_F(RunExport, AnOutputThatIsAnInputOrNoFileIsRefusedFirst) {
  const fs::path copy = dir_ / "mine.db";
  fs::copy_file(run(), copy, fs::copy_options::overwrite_existing);
  const auto size = fs::file_size(copy);
  auto o =
      runCommand(skyroute("export " + copy.string() + " --format mcap --out " + copy.string()));
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr("error: --out " + copy.string() + ": is also an input (" +
                                  copy.string() + "); writing it would destroy what is read"));
  EXPECT_EQ(fs::file_size(copy), size);
  const fs::path summary = out() / "summary.json";
  const std::string before = test::readFile(summary);
  o = runCommand(skyroute("export " + out().string() + " --format plan --out " + summary.string()));
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr("is also an input"));
  EXPECT_EQ(test::readFile(summary), before);
  o = runCommand(skyroute("export " + copy.string() + " --all --out " + summary.string()));
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr("error: --out " + summary.string() + ": " + summary.string() +
                                  " is a file, not a folder"));
  o = runCommand(skyroute("export " + copy.string() + " --format mcap --out /dev/full"));
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr("error: --out /dev/full: is not a regular file"));
  const fs::path deeper = dir_ / "new" / "folder" / "policy.csv";
  o = runCommand(skyroute("export " + copy.string() +
                          " --format csv --topics skyroute_policy --out " + deeper.string()));
  EXPECT_EQ(o.status, 0) << o.output;
  EXPECT_TRUE(fs::is_regular_file(deeper));
  o = runCommand(skyroute("export " + copy.string() + " --format plan --seed -1 --out " +
                          (dir_ / "s.plan").string()));
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr("error: --seed"));
}

}  // namespace
}  // namespace skyroute
