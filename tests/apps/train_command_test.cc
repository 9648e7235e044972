// `skyroute train` as a user runs it: the real binary, its exit status, its files.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/apps/process_test_util.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using test::Outcome;
using test::readFile;

Outcome run(const std::string& arguments) {
  return test::runCommand(test::skyroute(arguments));
}

class TrainCommand : public test::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    scenario_ = (dir_ / "tiny.yaml").string();
    std::ofstream(scenario_) << R"(name: tiny
area: {width_m: 1000, height_m: 750, cell_size_m: 250}
sites: [{name: A, x_m: 125, y_m: 125}]
start: [0, 0]
goal: [3, 2]
learning: {episodes: 50, alpha: 0.5}
)";
  }
  std::string scenario_;
};

TEST_F(TrainCommand, HelpExitsZero) {
  const Outcome top = run("--help");
  EXPECT_EQ(top.status, 0);
  EXPECT_THAT(top.output, HasSubstr("train"));
  const Outcome train = run("train --help");
  EXPECT_EQ(train.status, 0);
  EXPECT_THAT(train.output, HasSubstr("--seeds"));
}

TEST_F(TrainCommand, WritesTheTableAndTheThreeFiles) {
  const fs::path out = dir_ / "out";
  const Outcome o =
      run("train " + scenario_ + " --algo qlearning,sarsa,optimal --seeds 1-3 --inproc --out " +
          out.string());
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("Table II"));
  EXPECT_THAT(o.output, HasSubstr("qlearning"));

  const auto summary = nlohmann::json::parse(readFile(out / "summary.json"));
  EXPECT_EQ(summary["scenario"]["name"], "tiny");
  for (const char* algorithm : {"qlearning", "sarsa", "optimal"}) {
    const auto& a = summary["algorithms"][algorithm];
    ASSERT_TRUE(a.is_object()) << algorithm;
    EXPECT_EQ(a["per_seed"].size(), 3u);
    for (const char* key :
         {"steps", "length_km", "coverage_reliability", "handovers", "return", "optimal_return"})
      EXPECT_TRUE(a[key].is_number()) << algorithm << " " << key;
  }
  // The optimum on tiny: 5 moves from (0,0) to (3,2). The 500 m zone around (125,125)
  // holds the centres of (1,0), (2,0), (0,1), (1,1), (0,2) but none of (3,0), (2,1),
  // (3,1), (1,2), (2,2), so at most two of the four moves before the goal are reliable:
  // -0.3 - 0.3 - 1 - 1 + 10 = 7.4.
  EXPECT_NEAR(summary["algorithms"]["optimal"]["return"].get<double>(), 7.4, 1e-9);
  EXPECT_EQ(summary["algorithms"]["optimal"]["steps"].get<double>(), 5.0);
  EXPECT_EQ(summary["algorithms"]["optimal"]["handovers"].get<double>(), 0.0);  // one site

  // curves.csv: a header and one row per learner, seed and episode (2 x 3 x 50).
  const std::string curves = readFile(out / "curves.csv");
  EXPECT_EQ(std::count(curves.begin(), curves.end(), '\n'), 1 + 300);
  EXPECT_THAT(curves, ::testing::StartsWith(
                          "algorithm,seed,episode,return,steps,coverage_reliability,epsilon\n"));
  const std::string paths = readFile(out / "paths.csv");
  EXPECT_THAT(paths, ::testing::StartsWith("algorithm,seed,step,cell_x,cell_y,layer\n"));
  EXPECT_THAT(paths, HasSubstr("optimal,1,0,0,0,0\n"));
  EXPECT_THAT(paths, HasSubstr("optimal,1,5,3,2,0\n"));
}

// --jobs spreads the in-process runs (12 here) over threads; one UAV per learner or
// three side by side, the files are the same.
TEST_F(TrainCommand, SameSeedsGiveIdenticalFilesWhateverTheThreadCount) {
  for (const char* envs : {"1", "3"}) {
    const auto train = [&](const char* jobs) {
      const fs::path out = dir_ / (std::string(envs) + "_" + jobs);
      const Outcome o = run("train " + scenario_ + " --inproc --seeds 1-4 --parallel-envs " + envs +
                            " --jobs " + jobs + " --out " + out.string());
      EXPECT_EQ(o.status, 0) << o.output;
      return out;
    };
    const fs::path a = train("1"), b = train("3");
    for (const char* file : {"curves.csv", "paths.csv", "summary.json"}) {
      ASSERT_FALSE(readFile(a / file).empty()) << file;
      EXPECT_EQ(readFile(a / file), readFile(b / file)) << file << " with " << envs << " envs";
    }
  }
}

// learning.federation: each seed's K learners are runs of their own (seed k > 0 a stream
// of the seed), so the table, curves and paths list 3 x 2 runs; a federation of one is
// the learner alone, file for file; --learners overrides the scenario's (the distributed
// federation: tests/federated/federated_launch_test.cc).
TEST_F(TrainCommand, AFederationsLearnersAreRunsOfTheirOwnAndAFederationOfOneIsNone) {
  const auto train = [&](const std::string& federation, const std::string& name) {
    const std::string scenario = (dir_ / (name + ".yaml")).string();
    std::string text = readFile(scenario_);
    text.replace(text.find("learning: {episodes: 50, alpha: 0.5}"), std::string::npos,
                 "learning:\n  episodes: 50\n  alpha: 0.5\n" + federation);
    std::ofstream(scenario) << text;
    const fs::path out = dir_ / name;
    const Outcome o = run("train " + scenario +
                          " --algo prioritized_sweeping,optimal --seeds 1-2 "
                          "--inproc --out " +
                          out.string());
    EXPECT_EQ(o.status, 0) << o.output;
    return out;
  };
  const fs::path three =
      train("  federation: {learners: 3, round_steps: 7, rule: minimum}\n", "three");
  const auto summary = nlohmann::json::parse(readFile(three / "summary.json"));
  EXPECT_EQ(summary["algorithms"]["prioritized_sweeping"]["per_seed"].size(), 6u);
  const std::string curves = readFile(three / "curves.csv");
  EXPECT_EQ(std::count(curves.begin(), curves.end(), '\n'), 1 + 6 * 50);
  EXPECT_THAT(curves, HasSubstr("\nprioritized_sweeping,2,49,"));
  EXPECT_THAT(readFile(three / "paths.csv"), HasSubstr("optimal,1,5,3,2,0\n"));

  const fs::path one = train("  federation: {learners: 1, rule: median}\n", "one");
  const fs::path none = train("", "none");
  for (const char* file : {"curves.csv", "paths.csv"})
    EXPECT_EQ(readFile(one / file), readFile(none / file)) << file;

  const std::string bad_scenario = (dir_ / "bad.yaml").string();
  std::string text = readFile(scenario_);
  text.replace(text.find("learning: {episodes: 50, alpha: 0.5}"), std::string::npos,
               "learning:\n  federation: {learners: 2, rule: krum}\n");
  std::ofstream(bad_scenario) << text;
  const Outcome bad = run("train " + bad_scenario + " --inproc --out " + (dir_ / "bad").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.output, HasSubstr("learning.federation.rule"));
  // --learners K overrides the scenario's K: the three-learner federation again.
  const std::string overridden = (dir_ / "overridden.yaml").string();
  text = readFile(dir_ / "three.yaml");
  text.replace(text.find("learners: 3"), 11, "learners: 2");
  std::ofstream(overridden) << text;
  const Outcome o = run("train " + overridden +
                        " --algo prioritized_sweeping,optimal --seeds 1-2 --learners 3 --inproc "
                        "--out " +
                        (dir_ / "overridden").string());
  ASSERT_EQ(o.status, 0) << o.output;
  for (const char* file : {"curves.csv", "paths.csv"})
    EXPECT_EQ(readFile(dir_ / "overridden" / file), readFile(three / file)) << file;
  // In process only: a federation with options of the DDS processes is refused.
  const Outcome refused = run("train " + overridden + " --inproc --aggregator-exe /bin/true");
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.output, HasSubstr("--aggregator-exe is for the DDS processes"));
}

TEST_F(TrainCommand, BadScenarioExitsTwoNamingTheKeyAndWritesNothing) {
  std::ofstream(scenario_, std::ios::app) << "rewards:\n  gaol: 3\n";
  const fs::path out = dir_ / "out";
  const Outcome o = run("train " + scenario_ + " --out " + out.string());
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr(scenario_ + ":8:3: rewards.gaol: unknown key"));
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(TrainCommand, BadArgumentsExitTwo) {
  const fs::path out = dir_ / "out";
  EXPECT_EQ(run("train " + scenario_ + " --algo a2c --out " + out.string()).status, 2);
  EXPECT_EQ(run("train " + scenario_ + " --seeds 9-1 --out " + out.string()).status, 2);
  EXPECT_EQ(run("train").status, 2);
  EXPECT_EQ(run("fly").status, 2);
  EXPECT_EQ(run("train /nonexistent.yaml").status, 2);
  EXPECT_FALSE(fs::exists(out));
}

// --security, --record, --via, --channel-exe and --learner-exe are about DDS processes: in process
// they are refused by name, not silently ignored.
TEST_F(TrainCommand, DistributedOnlyOptionsAreRefusedInProcess) {
  const fs::path out = dir_ / "out";
  for (const std::string& option : std::vector<std::string>{
           "--security " + dir_.string(), "--record " + (dir_ / "r.db").string(), "--via world=env",
           "--channel-exe /bin/true", "--learner-exe /bin/true"}) {
    const Outcome o = run("train " + scenario_ + " --inproc --out " + out.string() + " " + option);
    EXPECT_EQ(o.status, 2) << option << ": " << o.output;
    EXPECT_THAT(o.output, HasSubstr("error: " + option.substr(0, option.find(' ')) +
                                    " is for the DDS processes of a distributed run"));
  }
  EXPECT_FALSE(fs::exists(out));
}

// Found before any work, in process and distributed: two runs under one name would
// share their results.
TEST_F(TrainCommand, AnAlgorithmGivenTwiceIsRefused) {
  for (const char* mode : {" --inproc", ""}) {
    const Outcome o = run("train " + scenario_ + " --algo sarsa,optimal,sarsa" + mode);
    EXPECT_EQ(o.status, 2) << o.output;
    EXPECT_THAT(o.output, HasSubstr("error: algorithm 'sarsa' is given twice"));
    EXPECT_THAT(o.output, ::testing::Not(HasSubstr("Table II")));
  }
}

// A learner process of the user's own (--learner-exe) may serve names the table has
// not; without one, or with a name that cannot key results, they are refused before
// anything starts, as is a learner program that is not there.
TEST_F(TrainCommand, OnlyALearnerExeServesNamesBeyondTheTable) {
  const std::pair<std::string, std::string> cases[] = {
      {"--algo my_learner", "error: unknown algorithm 'my_learner' (known: qlearning, "},
      {"--algo My-Learner --learner-exe /bin/true", "error: unknown algorithm 'My-Learner'"},
      {"--algo my_learner --learner-exe '/nonexistent/learner --fast'",
       "error: --learner-exe: '/nonexistent/learner' is not an executable"},
      {"--algo my_learner --learner-exe no_such_program_here",
       "error: --learner-exe: cannot find 'no_such_program_here' on PATH"},
  };
  for (const auto& [options, message] : cases) {
    const Outcome o = run("launch " + scenario_ + " " + options);
    EXPECT_EQ(o.status, 2) << options << ": " << o.output;
    EXPECT_THAT(o.output, HasSubstr(message)) << options;
  }
}

// A Latin-1 name is legal YAML text to a user; summary.json stays valid UTF-8 JSON, with
// U+FFFD for the byte that is not UTF-8.
TEST_F(TrainCommand, ANameThatIsNotUtf8StillGivesValidJson) {
  std::string yaml = readFile(scenario_);
  yaml.replace(yaml.find("name: tiny"), 10, "name: caf\xe9");
  std::ofstream(scenario_) << yaml;
  const fs::path out = dir_ / "out";
  const Outcome o = run("train " + scenario_ + " --inproc --seeds 1 --out " + out.string());
  ASSERT_EQ(o.status, 0) << o.output;
  const auto summary = nlohmann::json::parse(readFile(out / "summary.json"));
  EXPECT_EQ(summary["scenario"]["name"], "caf\xef\xbf\xbd");
}

// summary.json, curves.csv and paths.csv are one set: a disk that fills while the set is
// written leaves the previous run's set as it was, and no temporary file behind.
TEST_F(TrainCommand, AFullDiskLeavesThePreviousSetOfResultFilesWhole) {
  const fs::path tiny = dir_ / "tiny";
  fs::create_directories(tiny);
  if (test::runCommand("mount -t tmpfs -o size=64k tmpfs " + tiny.string()).status != 0) {
    GTEST_SKIP() << "cannot mount a small tmpfs here (needs root)";
  }
  const Outcome first = run("train " + scenario_ + " --inproc --seeds 1 --out " + tiny.string());
  std::map<std::string, std::string> before;
  for (const char* file : {"summary.json", "curves.csv", "paths.csv"})
    before[file] = readFile(tiny / file);
  // 4 seeds x 2 learners x 3000 episodes of curves do not fit in 64 kB.
  std::string yaml = readFile(scenario_);
  yaml.replace(yaml.find("episodes: 50"), 12, "episodes: 3000");
  std::ofstream(scenario_) << yaml;
  const Outcome second = run("train " + scenario_ + " --inproc --seeds 1-4 --out " + tiny.string());
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(tiny)) left.push_back(entry.path().filename());
  std::map<std::string, std::string> after;
  for (const char* file : {"summary.json", "curves.csv", "paths.csv"})
    after[file] = readFile(tiny / file);
  test::runCommand("umount " + tiny.string());
  ASSERT_EQ(first.status, 0) << first.output;
  EXPECT_EQ(second.status, 1) << second.output;
  EXPECT_THAT(second.output, HasSubstr("the files of the set are left as they were"));
  EXPECT_EQ(after, before);
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"curves.csv", "paths.csv", "summary.json"}));
}

// Files that would be read forever or are not files are refused before reading.
TEST_F(TrainCommand, AScenarioThatIsNotARegularFileIsRefused) {
  const Outcome device = run("train /dev/zero --inproc");
  EXPECT_EQ(device.status, 2);
  EXPECT_THAT(device.output,
              HasSubstr("/dev/zero: the scenario file is not a regular file (a device or a pipe)"));
  const Outcome folder = run("train " + dir_.string() + " --inproc");
  EXPECT_EQ(folder.status, 2);
  EXPECT_THAT(folder.output,
              HasSubstr(dir_.string() + ": the scenario file is a folder, not a file"));
  const fs::path big = dir_ / "big.yaml";
  std::ofstream(big) << std::string(4'000'001, '#');
  const Outcome huge = run("train " + big.string() + " --inproc");
  EXPECT_EQ(huge.status, 2);
  EXPECT_THAT(huge.output, HasSubstr("is 4 MB, more than the 4 MB such a file may have"));
}

// 30 seeds x 2 learners x 1e8 episodes of curves is 576 GB: refused before the training,
// in process and distributed, instead of growing until the machine kills it.
TEST_F(TrainCommand, ARunThatCannotFitInMemoryIsRefusedBeforeItStarts) {
  std::string yaml = readFile(scenario_);
  yaml.replace(yaml.find("episodes: 50"), 12, "episodes: 100000000");
  std::ofstream(scenario_) << yaml;
  for (const char* mode : {" --inproc", ""}) {
    const Outcome o = run("train " + scenario_ + " --seeds 1-30" + mode);
    EXPECT_EQ(o.status, 2) << o.output;
    EXPECT_THAT(
        o.output,
        HasSubstr("error: the run needs at least 576 GB (60 learner runs of "
                  "100000000 episodes with their tables and models, and the map), more than "
                  "this machine's"));
  }
}

// NaN passes every CLI11 range (it compares false), and the bound of PositiveNumber
// printed as 309 digits: every number option is checked to be finite and in range.
TEST_F(TrainCommand, NumbersOnTheCommandLineAreFiniteAndInRange) {
  const std::pair<std::string, std::string> cases[] = {
      {"train " + scenario_ + " --timeout nan",
       "--timeout: must be a number in [0.1, 86400], got 'nan'"},
      {"replay /nonexistent.db --rate 0", "--rate: must be a number in [0.001, 1e+06], got '0'"},
      {"replay /nonexistent.db --rate nan",
       "--rate: must be a number in [0.001, 1e+06], got 'nan'"},
      {"replay /nonexistent.db --start 1e300",
       "--start: must be a number in [0, 1e+07], got '1e300'"},
      {"render /nonexistent.db --scale nan", "--scale: must be a number in [0.25, 8], got 'nan'"},
  };
  for (const auto& [arguments, message] : cases) {
    const Outcome o = run(arguments);
    EXPECT_EQ(o.status, 2) << arguments;
    EXPECT_THAT(o.output, HasSubstr(message)) << arguments;
  }
  for (const char* timeout : {"0", "-5", "nan"}) {
    const Outcome o = test::runCommand(std::string(SKYROUTE_BIN_DIR) +
                                       "/skyroute-recorder --out x.db --timeout " + timeout);
    EXPECT_EQ(o.status, 2) << timeout;
    EXPECT_THAT(o.output, HasSubstr("--timeout: must be a number in [0.1, 86400]")) << timeout;
  }
}

// An output that cannot be written is found before the training, not after it.
TEST_F(TrainCommand, AnUnwritableOutputIsRefusedBeforeTraining) {
  const fs::path file = dir_ / "a_file";
  std::ofstream(file) << "x";
  for (const std::string& option : {std::string("--out"), std::string("--figures")}) {
    for (const fs::path& target : {file, file / "sub"}) {
      const Outcome o =
          run("train " + scenario_ + " --inproc --quiet " + option + " " + target.string());
      EXPECT_EQ(o.status, 2) << o.output;
      EXPECT_THAT(o.output, HasSubstr("error: " + option + " " + target.string() + ": " +
                                      file.string() + " is a file, not a folder"));
      EXPECT_THAT(o.output, ::testing::Not(HasSubstr("Table II")));
    }
  }
  EXPECT_EQ(readFile(file), "x");
}

}  // namespace
}  // namespace skyroute
