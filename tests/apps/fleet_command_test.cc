// `skyroute fleet`: the paper's fleet of 8 planned, the prioritised plan clear of every
// other UAV where the independent optima are not, and bad input refused with exit 2
// and nothing written.
#include "apps/fleet_command.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/mission_commands.h"
#include "common/exit_status.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("skyroute_fleet_" + name);
  fs::remove_all(dir);
  return dir;
}

// `skyroute fleet` of scenarios/<name>.yaml into `dir`.
FleetOptions fleetInto(const std::string& name, const fs::path& dir) {
  FleetOptions options;
  options.scenario = SKYROUTE_SOURCE_DIR "/scenarios/" + name + ".yaml";
  options.out = dir.string();
  return options;
}

FleetOptions paperFleetInto(const fs::path& dir) {
  return fleetInto("paper_fleet", dir);
}

// `skyroute evaluate FOLDER SCENARIO`'s report: the plans read back from their files and
// flown together in continuous time.
std::string evaluatedFolder(const std::string& scenario, const fs::path& folder) {
  EvaluateOptions evaluate;
  evaluate.scenario = scenario;
  evaluate.mission = folder.string();
  std::ostringstream out, err;
  EXPECT_EQ(runEvaluate(evaluate, out, err), kExitOk) << err.str();
  return out.str();
}

TEST(FleetCommand, ThePapersFleetIsPlannedClearOfEveryOtherUav) {
  const fs::path dir = freshDir("paper");
  std::ostringstream out, err;
  FleetOptions options = paperFleetInto(dir);
  options.algorithms = "fleet_independent,fleet_prioritised,fleet_cbs";
  options.cbs_time_limit_s = 1e6;  // the node limit alone: the same answer on any machine
  options.cbs_max_nodes = 20'000;
  ASSERT_EQ(runFleetCommand(options, out, err), kExitOk) << err.str();
  // Conflict-based search keeps the prioritised plan and bounds the fleet's optimum
  // within 2.0 of it.
  EXPECT_THAT(out.str(), HasSubstr("| fleet_cbs | 81.50 | 79.50 | 81.50 | 946.7 |"));
  EXPECT_THAT(out.str(), HasSubstr("| stopped at 20001 nodes after "));
  // The independent optima cross the corridor into each other; the prioritised plan
  // keeps every pair at least 100 m apart, at a cost over each UAV's own optimum.
  EXPECT_THAT(out.str(),
              HasSubstr("| fleet_independent | 78.60 | 78.60 | 80.50 | 946.7 | 0.0 (U1-U4) | 14:"));
  EXPECT_THAT(
      out.str(),
      HasSubstr("| fleet_prioritised | 81.50 | 78.60 | 81.50 | 946.7 | 150.0 (U3-U7) | 0 | - |"));
  for (const char* file : {"fleet.md", "fleet.csv", "fleet_routes.csv", "fleet_prioritised/U1.plan",
                           "fleet_prioritised/U8.waypoints", "fleet_independent/fleet.geojson",
                           "fleet_independent/fleet.kml", "separation.png", "fleet_cbs/routes.png",
                           "rise_over_thermal.png", "fleet_cbs/site_load.png"})
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  EXPECT_THAT(out.str(), HasSubstr("wrote 66 files in "));
  const auto summary = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  EXPECT_EQ(summary["planners"]["fleet_independent"]["conflicts"].size(), 14u);
  EXPECT_NEAR(summary["planners"]["fleet_cbs"]["lower_bound"].get<double>(), 79.5, 1e-9);
  EXPECT_EQ(summary["planners"]["fleet_prioritised"]["uavs"][6]["departure_s"], 60.0);
  std::ifstream routes(dir / "fleet_routes.csv");
  std::string header;
  std::getline(routes, header);
  EXPECT_EQ(header, "algorithm,id,step,x,y,layer,x_m,y_m,time_s");
  // Conflict-based search's plans read back from their .plan files and flown in
  // continuous time: no pair closer than the separation.
  EXPECT_THAT(evaluatedFolder(options.scenario, dir / "fleet_cbs"),
              HasSubstr(", no pair closer\n"));
}

// The Challita-like fleet: the interference-aware plan puts less uplink interference on
// the ground sites than the shortest paths, and says how its best responses went.
TEST(FleetCommand, TheInterferenceAwarePlanRaisesTheGroundSitesLessThanShortestPaths) {
  const fs::path dir = freshDir("challita");
  std::ostringstream out, err;
  FleetOptions options = fleetInto("challita_fleet", dir);
  options.algorithms = "fleet_independent,fleet_interference";
  ASSERT_EQ(runFleetCommand(options, out, err), kExitOk) << err.str();
  const auto summary = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  const auto& shortest = summary["planners"]["fleet_independent"];
  const auto& aware = summary["planners"]["fleet_interference"];
  EXPECT_LT(aware["mean_rise_over_thermal_db"].get<double>(),
            shortest["mean_rise_over_thermal_db"].get<double>());
  EXPECT_EQ(aware["conflicts"].size(), 0u);
  EXPECT_GT(shortest["conflicts"].size(), 0u);
  ASSERT_GE(aware["rounds"].size(), 2u);
  EXPECT_EQ(aware["rounds"].back()["changed"], 0);
  EXPECT_THAT(aware["search"].get<std::string>(), HasSubstr("best responses settled after"));
  EXPECT_EQ(aware["uavs"][0]["outage_s"], 0.0);
  EXPECT_TRUE(fs::exists(dir / "fleet_interference" / "U5.plan"));
  // Its plans read back and flown in continuous time: no pair closer than the separation.
  EXPECT_THAT(evaluatedFolder(options.scenario, dir / "fleet_interference"),
              HasSubstr(", no pair closer\n"));
  fs::remove_all(dir);
}

// The learned fleet (fleet_learned) beside the interference-aware plan: every UAV lands,
// the routes read back keep the separation in continuous time, and the table says how the
// best responses settled; a deep learner is refused.
TEST(FleetCommand, TheLearnedFleetLandsEveryUavClearOfTheOthers) {
  const fs::path dir = freshDir("learned");
  std::ostringstream out, err;
  FleetOptions options = fleetInto("challita_fleet", dir);
  options.algorithms = "fleet_interference,fleet_learned";
  ASSERT_EQ(runFleetCommand(options, out, err), kExitOk) << err.str();
  const auto summary = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  const auto& learned = summary["planners"]["fleet_learned"];
  EXPECT_EQ(learned["conflicts"].size(), 0u);
  EXPECT_EQ(learned["rounds"].back()["changed"], 0);
  EXPECT_THAT(learned["search"].get<std::string>(),
              HasSubstr("learned by qlearning in turns: no route changed in round"));
  EXPECT_THAT(learned["search"].get<std::string>(), HasSubstr("5 of 5 UAVs landed"));
  EXPECT_GE(learned["summed_cost"].get<double>(),
            summary["planners"]["fleet_interference"]["lower_bound"].get<double>());
  EXPECT_THAT(evaluatedFolder(options.scenario, dir / "fleet_learned"),
              HasSubstr(", no pair closer\n"));
  fs::remove_all(dir);
  options.learner = "dqn";
  EXPECT_EQ(runFleetCommand(options, out, err), kExitBadInput);
  EXPECT_THAT(err.str(), HasSubstr("a fleet learns with a tabular learner"));
}

// The planned fleet's folders of plans evaluated back, as plans made elsewhere would be:
// the prioritised ones keep the separation, the independent ones are named pair by pair.
TEST(FleetCommand, EvaluateOfAFolderOfPlansChecksThemTogether) {
  const fs::path dir = freshDir("evaluate");
  std::ostringstream out, err;
  FleetOptions options = paperFleetInto(dir);
  options.quiet = true;
  ASSERT_EQ(runFleetCommand(options, out, err), kExitOk) << err.str();
  EvaluateOptions evaluate;
  evaluate.scenario = options.scenario;
  evaluate.mission = (dir / "fleet_prioritised").string();
  std::ostringstream clear;
  ASSERT_EQ(runEvaluate(evaluate, clear, err), kExitOk) << err.str();
  EXPECT_THAT(clear.str(), HasSubstr("UAV U8: "));
  EXPECT_THAT(clear.str(), HasSubstr("closest approach 150.0 m (U3 and U7 at "));
  EXPECT_THAT(clear.str(), HasSubstr(", no pair closer\n"));
  EXPECT_THAT(clear.str(), HasSubstr("the shared network, flown together:\n  U1: C2 outage 0.0 s"));
  evaluate.mission = (dir / "fleet_independent").string();
  evaluate.json = true;
  evaluate.out = (dir / "checked").string();
  std::ostringstream crossing;
  ASSERT_EQ(runEvaluate(evaluate, crossing, err), kExitOk) << err.str();
  const auto json = nlohmann::json::parse(crossing.str());
  EXPECT_EQ(json["plans"].size(), 8u);
  EXPECT_EQ(json["plans"][0]["id"], "U1");
  ASSERT_EQ(json["conflicts"].size(), 14u);
  EXPECT_EQ(json["conflicts"][0]["a"], "U1");
  EXPECT_EQ(json["conflicts"][0]["b"], "U4");
  EXPECT_NEAR(json["conflicts"][0]["distance_m"].get<double>(), 0.0, 1e-6);  // via lat / lon
  EXPECT_TRUE(fs::exists(dir / "checked" / "fleet_evaluation.json"));
  EXPECT_GT(json["plans"][0]["shared_network"]["airborne_s"].get<double>(), 900.0);
  EXPECT_GT(json["worst_rise_over_thermal_db"].get<double>(), 0.0);
  // A folder without plans.
  evaluate.mission = (dir / "checked").string();
  EXPECT_EQ(runEvaluate(evaluate, crossing, err), kExitBadInput);
  EXPECT_THAT(err.str(), HasSubstr("checked: holds no .plan or .waypoints files"));
  fs::remove_all(dir);
}

TEST(FleetCommand, BadInputIsRefusedAndNothingIsWritten) {
  const fs::path dir = freshDir("bad");
  std::ostringstream out, err;
  FleetOptions options = fleetInto("paper", dir);
  EXPECT_EQ(runFleetCommand(options, out, err), kExitBadInput);
  EXPECT_THAT(err.str(), HasSubstr("has no fleet: block to plan"));
  options.scenario = SKYROUTE_SOURCE_DIR "/scenarios/paper_fleet.yaml";
  options.algorithms = "fleet_magic";
  EXPECT_EQ(runFleetCommand(options, out, err), kExitBadInput);
  EXPECT_THAT(err.str(), HasSubstr("unknown fleet planner 'fleet_magic'"));
  options.algorithms = "fleet_prioritised";
  options.start_time = "tomorrow at noon";
  EXPECT_EQ(runFleetCommand(options, out, err), kExitBadInput);
  EXPECT_THAT(err.str(), HasSubstr("'tomorrow at noon' is not a UTC time"));
  options.start_time = "";
  options.worlds = 9;  // more world processes than the fleet's 8 UAVs
  EXPECT_EQ(runFleetCommand(options, out, err), kExitBadInput);
  EXPECT_THAT(err.str(), HasSubstr("--worlds 9: between 1 and the 8 UAVs of the fleet"));
  options.worlds = 0;
  options.record = true;
  EXPECT_EQ(runFleetCommand(options, out, err), kExitBadInput);
  EXPECT_THAT(err.str(), HasSubstr("--record records a flight by processes: give --worlds too"));
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
}  // namespace skyroute
