// The `fleet:` block: missions listed, from a CSV, or drawn; and every bad one refused
// with its file, line and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/scenario.h"
#include "tests/test_scenarios.h"

namespace skyroute {
namespace {

// tiny: 4 x 3 cells of 250 m.
const char* const kTwo =
    "fleet:\n"
    "  separation_m: 200\n"
    "  missions:\n"
    "    - {id: U1, start: [0, 0], goal: [3, 2]}\n"
    "    - {id: U2, start: [3, 0], goal: [0, 2], departure_s: 12.5}\n";

std::string errorOf(const std::string& extra) {
  try {
    test::tinyScenario(extra);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Fleet, MissionsAreReadWithTheirDefaults) {
  const Scenario s = test::tinyScenario(kTwo);
  ASSERT_EQ(s.fleet.missions.size(), 2u);
  EXPECT_EQ(s.fleet.missions[1].id, "U2");
  EXPECT_EQ(s.fleet.missions[1].start, (Cell{3, 0}));
  EXPECT_EQ(s.fleet.missions[1].goal, (Cell{0, 2}));
  EXPECT_EQ(s.fleet.missions[1].departure_s, 12.5);
  EXPECT_EQ(s.fleet.separation_m, 200.0);
  EXPECT_EQ(s.fleet.vertical_separation_m, 30.0);
  EXPECT_EQ(s.fleet.c2_rate_kbps, 100.0);
  EXPECT_FALSE(s.fleet.ground_hold_cost);  // the planners take -rewards.reliable_move
  EXPECT_EQ(test::tinyScenario("fleet:\n  ground_hold_cost: 0\n  generate: {count: 2}\n")
                .fleet.ground_hold_cost,
            0.0);
  EXPECT_TRUE(test::tinyScenario().fleet.empty());
}

// (0, 2) walled in by no-fly (0, 1) and (1, 2): cut off with the standard moves (each
// mission asks the map's regions, labelled once), reached by the kings' diagonal.
TEST(Fleet, AMissionIntoAnotherRegionOfTheMapIsRefused) {
  const std::string walled = "no_fly: [[0, 1], [1, 2]]\n";
  const std::string fleet =
      "fleet:\n  missions:\n    - {id: A, start: [0, 0], goal: [3, 2]}\n"
      "    - {id: B, start: [0, 2], goal: [3, 0]}\n";
  EXPECT_EQ(errorOf(walled + fleet),
            "tiny.yaml:14:7: fleet.missions[1]: mission B: the destination is unreachable from "
            "the take-off");
  EXPECT_EQ(test::tinyScenario(walled + "actions: kings\n" + fleet).fleet.missions.size(), 2u);
  // Drawn missions keep to one region: none starts or ends in the walled-in cell.
  const Scenario drawn =
      test::tinyScenario(walled + "fleet: {separation_m: 0, generate: {count: 40}}\n");
  for (const Mission& m : drawn.fleet.missions) {
    EXPECT_FALSE(m.start.x == 0 && m.start.y == 2) << m.id;
    EXPECT_FALSE(m.goal.x == 0 && m.goal.y == 2) << m.id;
  }
}

TEST(Fleet, BadMissionsAreNamedWhereTheyAre) {
  EXPECT_EQ(errorOf("fleet:\n  missions:\n    - {id: A, start: [0, 0], goal: [3, 2]}\n"
                    "    - {id: A, start: [3, 0], goal: [0, 2]}\n"),
            "tiny.yaml:13:7: fleet.missions[1]: mission id 'A' is used twice");
  EXPECT_EQ(errorOf("no_fly: [[1, 1]]\nfleet:\n  missions:\n"
                    "    - {id: A, start: [1, 1], goal: [3, 2]}\n"),
            "tiny.yaml:13:7: fleet.missions[0]: mission A: the take-off cell is a no-fly cell");
  EXPECT_EQ(errorOf("fleet:\n  missions:\n    - {id: A, start: [0, 0], goal: [0, 0]}\n"),
            "tiny.yaml:12:7: fleet.missions[0]: mission A: the destination must differ from "
            "the take-off cell");
  EXPECT_EQ(errorOf("fleet:\n  separation_m: 300\n  missions:\n"
                    "    - {id: A, start: [0, 0], goal: [3, 2]}\n"
                    "    - {id: B, start: [1, 0], goal: [3, 1]}\n"),
            "tiny.yaml:14:7: fleet.missions[1]: missions A and B take off at the same time "
            "250.0 m apart, closer than fleet.separation_m");
  EXPECT_EQ(errorOf("fleet:\n  missions:\n    - {id: A, start: [0, 0], goal: [9, 2]}\n"),
            "tiny.yaml:12:36: fleet.missions[0].goal: cell [9, 2] is off the grid (columns 0..3, "
            "rows 0..2)");
  EXPECT_EQ(errorOf("fleet:\n  missions: []\n  generate: {count: 2}\n"),
            "tiny.yaml:11:3: fleet: give exactly one of missions, missions_from and generate");
  EXPECT_EQ(errorOf("fleet:\n  separation_m: -1\n  generate: {count: 2}\n"),
            "tiny.yaml:11:17: fleet.separation_m: must be in [0, 100000], got -1");
  EXPECT_EQ(errorOf("fleet:\n  ground_hold_cost: -0.5\n  generate: {count: 2}\n"),
            "tiny.yaml:11:21: fleet.ground_hold_cost: must be in [0, 100000], got -0.5");
  EXPECT_EQ(errorOf("fleet:\n  network: {alpha: 1.5}\n  generate: {count: 2}\n"),
            "tiny.yaml:11:20: fleet.network.alpha: must be in [0, 1], got 1.5");
  EXPECT_EQ(errorOf("fleet:\n  interference: {rise_db: -1}\n  generate: {count: 2}\n"),
            "tiny.yaml:11:18: fleet.interference.rise_db: unknown key (expected one of: "
            "outage_per_s, rise_per_db_s, max_rounds)");
}

TEST(Fleet, TheSharedNetworkAndItsPricesAreReadWithTheirDefaults) {
  const Scenario d = test::tinyScenario("fleet:\n  generate: {count: 2}\n");
  EXPECT_EQ(d.fleet.network.bandwidth_mhz, 10.0);
  EXPECT_EQ(d.fleet.network.resourceBlocks(), 50);
  EXPECT_EQ(d.fleet.network.p0_dbm, -80.0);
  EXPECT_EQ(d.fleet.network.alpha, 0.8);
  EXPECT_EQ(d.fleet.interference.max_rounds, 10);
  const Scenario s = test::tinyScenario(
      "fleet:\n  network: {bandwidth_mhz: 20, p0_dbm: -90, sample_s: 0.5}\n"
      "  interference: {rise_per_db_s: -0.1, max_rounds: 3}\n  generate: {count: 2}\n");
  EXPECT_EQ(s.fleet.network.resourceBlocks(), 100);
  EXPECT_EQ(s.fleet.network.p0_dbm, -90.0);
  EXPECT_EQ(s.fleet.network.sample_s, 0.5);
  EXPECT_EQ(s.fleet.interference.rise_per_db_s, -0.1);
  EXPECT_EQ(s.fleet.interference.max_rounds, 3);
}

TEST(Fleet, AMissionListIsReadAndItsBadRowNamedByLine) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "skyroute_fleet";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "m.csv") << "id,start_x_m,start_y_m,goal_x_m,goal_y_m,departure_s\n"
                               << "U1,125,125,875,625,0\nU2,900,100,100,600,30\n";
  std::ofstream(dir / "bad.csv") << "id,start_x_m,start_y_m,goal_x_m,goal_y_m\n"
                                 << "U1,125,125,875,625\nU2,900,x,100,600\n";
  const auto load = [&](const char* csv) {
    std::ofstream(dir / "f.yaml") << test::kTinyYaml << "fleet: {missions_from: " << csv << "}\n";
    return loadScenario((dir / "f.yaml").string());
  };
  const Scenario s = load("m.csv");
  ASSERT_EQ(s.fleet.missions.size(), 2u);
  EXPECT_EQ(s.fleet.missions[0].goal, (Cell{3, 2}));
  EXPECT_EQ(s.fleet.missions[1].start, (Cell{3, 0}));
  EXPECT_EQ(s.fleet.missions[1].departure_s, 30.0);
  try {
    load("bad.csv");
    ADD_FAILURE() << "a bad row was read";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "bad.csv").string() + ":3: a mission row needs 4 numbers for its ends");
  }
}

TEST(Fleet, GeneratedMissionsAreApartAndTheSameForTheSameSeed) {
  const std::string yaml =
      "fleet: {separation_m: 100, generate: {count: 5, seed: 3, min_trip_m: 500}}\n";
  const Scenario a = test::tinyScenario(yaml), b = test::tinyScenario(yaml);
  ASSERT_EQ(a.fleet.missions.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const Mission& m = a.fleet.missions[i];
    EXPECT_EQ(m.start, b.fleet.missions[i].start);
    EXPECT_EQ(m.goal, b.fleet.missions[i].goal);
    EXPECT_GE(distance(a.grid.center(m.start), a.grid.center(m.goal)), 500.0);
  }
}

}  // namespace
}  // namespace skyroute
