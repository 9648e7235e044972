// `skyroute export` and `skyroute evaluate` on a real run of the scenario placed on the
// earth: the same files from the run file and from the --out folder, an exported route
// evaluated back to its summary.json figures, and clear errors.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/apps/process_test_util.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;
using test::readFile;
using test::runCommand;
using test::skyroute;
using ::testing::HasSubstr;

const std::string kTowerList = std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/tower_list.yaml";

// scenarios/tower_list.yaml shortened for a distributed, recorded run of seconds: 400
// episodes in 16 UAVs side by side (every test of the suite runs it once, as ctest
// starts each test on its own).
std::string shortTowerList(const fs::path& dir) {
  std::string yaml = readFile(kTowerList);
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = yaml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    yaml.replace(at, from.size(), to);
  };
  replace("file: towers/", "file: " + std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/towers/");
  replace("episodes: 3000", "episodes: 400");
  replace("decay_episodes: 2000", "decay_episodes: 300");
  const std::string path = (dir / "tower_list.yaml").string();
  std::ofstream(path) << yaml;
  return path;
}

class MissionCommands : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("skyroute_mission_cmd_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scenario_ = shortTowerList(dir_);
    const auto o =
        runCommand(skyroute("launch " + scenario_ +
                            " --algo qlearning,sarsa,optimal --seeds 1-2 "
                            "--parallel-envs 16 --quiet --out " +
                            (dir_ / "out").string() + " --record " + (dir_ / "run.db").string()));
    ASSERT_EQ(o.status, 0) << o.output;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string path(const std::string& name) { return (dir_ / name).string(); }
  static fs::path dir_;
  static std::string scenario_;
};
fs::path MissionCommands::dir_;
std::string MissionCommands::scenario_;

TEST_F(MissionCommands, TheRunFileAndTheOutFolderExportTheSameFiles) {
  for (const std::string algo : {"optimal", "best", "sarsa"}) {
    const auto a = runCommand(skyroute("export " + path("run.db") + " --algo " + algo +
                                       " --all --out " + path("a-" + algo)));
    ASSERT_EQ(a.status, 0) << a.output;
    EXPECT_THAT(a.output, HasSubstr("wrote " + path("a-" + algo) + "/route.plan"));
    const auto b = runCommand(skyroute("export " + path("out") + " --algo " + algo +
                                       " --all --out " + path("b-" + algo)));
    ASSERT_EQ(b.status, 0) << b.output;
    for (const char* file : {"route.plan", "route.waypoints", "route.geojson", "route.kml"}) {
      EXPECT_EQ(readFile(path("a-" + algo) + "/" + file), readFile(path("b-" + algo) + "/" + file))
          << algo << " " << file;
    }
  }
}

TEST_F(MissionCommands, EvaluateOfAnExportedRouteGivesBackItsSummaryWithinHalfAPercent) {
  const nlohmann::json summary = nlohmann::json::parse(readFile(path("out") + "/summary.json"));
  for (const auto& [algo, seed] :
       {std::pair{"optimal", 1}, std::pair{"qlearning", 1}, std::pair{"sarsa", 2}}) {
    const std::string plan = path(std::string(algo) + ".plan");
    const auto e = runCommand(skyroute("export " + path("run.db") + " --algo " + algo + " --seed " +
                                       std::to_string(seed) + " --format plan --out " + plan));
    ASSERT_EQ(e.status, 0) << e.output;
    const auto o = runCommand(skyroute("evaluate " + plan + " " + scenario_ + " --json"));
    ASSERT_EQ(o.status, 0) << o.output;
    const nlohmann::json route = nlohmann::json::parse(o.output)["route"];
    const nlohmann::json& expected = summary["algorithms"][algo]["per_seed"][seed - 1];
    ASSERT_EQ(expected["seed"], seed);
    const auto within = [](double value, double reference) {
      return std::fabs(value - reference) <= 0.005 * std::fabs(reference);
    };
    EXPECT_TRUE(
        within(route["length_m"].get<double>() / 1000.0, expected["length_km"].get<double>()))
        << algo;
    EXPECT_TRUE(within(route["coverage_reliability"], expected["coverage_reliability"])) << algo;
    EXPECT_EQ(route["handovers"].get<double>(), expected["handovers"].get<double>()) << algo;
    // Energy and outage as Table II measures them (the legs move by the projection's
    // rounding only, so outage shares agree to a tenth of a point).
    EXPECT_TRUE(within(route["energy_wh"], expected["energy_wh"])) << algo;
    EXPECT_TRUE(within(route["energy_j_per_km"], expected["energy_j_per_km"])) << algo;
    EXPECT_EQ(route["outages"].get<double>(), expected["outages"].get<double>()) << algo;
    EXPECT_NEAR(route["outage_share"].get<double>(), expected["outage_share"].get<double>(), 1e-3)
        << algo;
    EXPECT_TRUE(within(route["longest_outage_m"], expected["longest_outage_m"])) << algo;
  }
}

TEST_F(MissionCommands, EvaluateDrawsTheMissionBesideTheOptimumAndWritesItsJson) {
  const std::string plan = path("drawn.plan");
  ASSERT_EQ(
      runCommand(skyroute("export " + path("out") + " --algo optimal --format plan --out " + plan))
          .status,
      0);
  const auto o =
      runCommand(skyroute("evaluate " + plan + " " + scenario_ + " --out " + path("evaluation")));
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("exact optimum between its ends: "));
  EXPECT_THAT(o.output, HasSubstr("then the return to launch: "));
  EXPECT_TRUE(fs::file_size(path("evaluation") + "/evaluation.png") > 10000);
  const auto json = nlohmann::json::parse(readFile(path("evaluation") + "/evaluation.json"));
  EXPECT_EQ(json["format"], "plan");
  // The optimum runs from the scenario's take-off to its destination, so the optimum
  // between its ends is the run's own.
  const auto summary = nlohmann::json::parse(readFile(path("out") + "/summary.json"));
  EXPECT_NEAR(json["optimum"]["length_m"].get<double>(),
              1000.0 * summary["algorithms"]["optimal"]["length_km"].get<double>(), 1e-6);
  EXPECT_NEAR(json["optimum"]["coverage_reliability"].get<double>(),
              summary["algorithms"]["optimal"]["coverage_reliability"].get<double>(), 1e-9);
  // Its energy and outages are Table II's, measured on the same cells.
  for (const char* key : {"energy_wh", "energy_j_per_km", "outage_share", "longest_outage_s"}) {
    EXPECT_NEAR(json["optimum"][key].get<double>(),
                summary["algorithms"]["optimal"][key].get<double>(), 1e-9)
        << key;
  }
  EXPECT_THAT(o.output, ::testing::ContainsRegex("[0-9.]+ Wh \\([0-9]+ J/km\\); C2 link out "));
}

TEST_F(MissionCommands, BadInputIsAClearErrorWithStatus2) {
  const std::string paper = std::string(SKYROUTE_SOURCE_DIR) + "/tests/data/small.yaml";
  const auto unknown = runCommand(
      skyroute("export " + path("run.db") + " --algo dqn --format plan --out " + path("x.plan")));
  EXPECT_EQ(unknown.status, 2);
  EXPECT_THAT(unknown.output,
              HasSubstr("holds no policy of 'dqn' (it has: qlearning, sarsa, optimal"));
  const auto format =
      runCommand(skyroute("export " + path("run.db") + " --format shp --out " + path("x.shp")));
  EXPECT_EQ(format.status, 2);
  EXPECT_THAT(
      format.output,
      HasSubstr("unknown export format 'shp' (expected one of: plan, waypoints, geojson, kml)"));
  const auto seed = runCommand(skyroute(
      "export " + path("run.db") + " --algo sarsa --seed 9 --format plan --out " + path("x.plan")));
  EXPECT_EQ(seed.status, 2);
  EXPECT_THAT(seed.output, HasSubstr("holds no policy of sarsa for seed 9"));
  const auto unplaced = runCommand(skyroute("export " + path("run.db") + " --scenario " + paper +
                                            " --format plan --out " + path("x.plan")));
  EXPECT_EQ(unplaced.status, 2);
  EXPECT_THAT(unplaced.output,
              HasSubstr("a flight plan needs the scenario placed on the earth: add area.origin"));
  EXPECT_FALSE(fs::exists(path("x.plan")));
}

}  // namespace
}  // namespace skyroute
