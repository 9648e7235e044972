// Scenario loading: the defaults of the paper, and one located message per kind of
// bad input (file, line, column, key path).
#include "common/scenario.h"
#include "common/yaml_node.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/test_scenarios.h"

namespace skyroute {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string errorOf(const std::string& yaml) {
  try {
    parseScenario(yaml, "bad.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

std::string tinyWith(const std::string& extra) {
  return std::string(test::kTinyYaml) + extra;
}

TEST(Scenario, TinyScenarioGetsThePapersDefaults) {
  const Scenario s = test::tinyScenario();
  EXPECT_EQ(s.name, "tiny");
  EXPECT_EQ(s.grid.cols(), 4);
  EXPECT_EQ(s.grid.rows(), 3);
  EXPECT_EQ(s.grid.cellSize(), 250.0);
  EXPECT_EQ(s.start, (Cell{0, 0}));
  EXPECT_EQ(s.goal, (Cell{3, 2}));
  EXPECT_EQ(s.rewards.goal, 10.0);
  EXPECT_EQ(s.rewards.move, -1.0);
  EXPECT_EQ(s.rewards.invalid, -10.0);
  EXPECT_EQ(s.rewards.reliable_move, -0.3);
  EXPECT_EQ(s.channel.reliable_zone.max_distance_m, 500.0);
  EXPECT_EQ(s.channel.reliable_zone.max_altitude_m, 85.0);
  EXPECT_FALSE(s.channel.reliable_zone.min_rsrp_dbm.has_value());
  EXPECT_EQ(s.actions, ActionSet::kStandard);
  ASSERT_EQ(s.sites.size(), 1u);
  EXPECT_EQ(s.sites[0].tx_power_dbm, 46.0);
  EXPECT_EQ(s.seeds, (std::vector<std::uint64_t>{1}));
}

TEST(Scenario, ReadsEveryKey) {
  const Scenario s = test::tinyScenario(R"(seeds: [3, 5]
flight: {altitude_m: 60, speed_mps: 12}
no_fly:
  - [1, 1]
  - {from: [2, 0], to: [2, 1]}
actions: kings
rewards: {goal: 5, move: -2, invalid: -20, reliable_move: -0.5}
episode: {max_steps: 50}
channel:
  neighbours: 1
  reliable_zone: {max_distance_m: 300, max_altitude_m: 70, min_rsrp_dbm: -90, min_rsrq_db: -12}
learning:
  alpha: 0.5
  gamma: 0.9
  episodes: 10
  q_init: 1.5
  state: cell_heading
  epsilon: {start: 0.5, end: 0.1, schedule: linear, decay_episodes: 4}
)");
  EXPECT_EQ(s.seeds, (std::vector<std::uint64_t>{3, 5}));
  EXPECT_EQ(s.altitude_m, 60.0);
  EXPECT_EQ(s.speed_mps, 12.0);
  EXPECT_EQ(s.no_fly, (std::vector<Cell>{{1, 1}, {2, 0}, {2, 1}}));
  EXPECT_EQ(s.actions, ActionSet::kKings);
  EXPECT_EQ(s.rewards.goal, 5.0);
  EXPECT_EQ(s.rewards.move, -2.0);
  EXPECT_EQ(s.rewards.invalid, -20.0);
  EXPECT_EQ(s.rewards.reliable_move, -0.5);
  EXPECT_EQ(s.max_steps, 50);
  EXPECT_EQ(s.channel.neighbours, 1);
  EXPECT_EQ(s.channel.reliable_zone.max_distance_m, 300.0);
  EXPECT_EQ(s.channel.reliable_zone.max_altitude_m, 70.0);
  EXPECT_EQ(*s.channel.reliable_zone.min_rsrp_dbm, -90.0);
  EXPECT_EQ(*s.channel.reliable_zone.min_rsrq_db, -12.0);
  EXPECT_EQ(s.learning.alpha, 0.5);
  EXPECT_EQ(s.learning.gamma, 0.9);
  EXPECT_EQ(s.learning.episodes, 10);
  EXPECT_EQ(s.learning.q_init, 1.5);
  EXPECT_EQ(s.learning.state, StateEncoding::kCellHeading);
  EXPECT_EQ(s.learning.epsilon.start, 0.5);
  EXPECT_EQ(s.learning.epsilon.end, 0.1);
  EXPECT_EQ(s.learning.epsilon.schedule, EpsilonSchedule::kLinear);
  EXPECT_EQ(s.learning.epsilon.decay_episodes, 4);
}

TEST(ScenarioErrors, UnknownTopLevelKey) {
  EXPECT_THAT(errorOf(tinyWith("speed: 3\n")),
              StartsWith("bad.yaml:10:1: speed: unknown key (expected one of: name, "));
}

TEST(ScenarioErrors, UnknownNestedKeyNamesItsPath) {
  EXPECT_EQ(errorOf(tinyWith("rewards:\n  gaol: 1\n")),
            "bad.yaml:11:3: rewards.gaol: unknown key (expected one of: goal, move, invalid, "
            "reliable_move, climb_per_m, descend_per_m, energy_per_kj, outage_per_s, handover, "
            "rlf)");
}

// The energy keys: read, and refused with their line where they make no sense (a
// reward for spending energy, a reserve of the whole battery, an unknown policy).
TEST(ScenarioErrors, EnergyAndBatteryKeys) {
  const Scenario s = parseScenario(std::string(test::kTinyYaml) +
                                       "rewards: {energy_per_kj: -0.25, outage_per_s: -2}\n"
                                       "vehicle: {battery_wh: 50, battery_reserve: 0.3, "
                                       "over_battery: fail, turn_hover_s: 1.5, climb_mps: 2}\n",
                                   "ok.yaml");
  EXPECT_EQ(s.rewards.energy_per_kj, -0.25);
  EXPECT_EQ(s.rewards.outage_per_s, -2.0);
  EXPECT_EQ(*s.vehicle.battery_wh, 50.0);
  EXPECT_EQ(s.vehicle.battery_reserve, 0.3);
  EXPECT_EQ(s.vehicle.over_battery, OverBattery::kFail);
  EXPECT_EQ(s.vehicle.turn_hover_s, 1.5);
  EXPECT_EQ(s.vehicle.climb_mps, 2.0);
  EXPECT_FALSE(test::tinyScenario().vehicle.battery_wh);
  EXPECT_EQ(errorOf(tinyWith("rewards: {energy_per_kj: 0.5}\n")),
            "bad.yaml:10:26: rewards.energy_per_kj: must be in [-1e+06, 0], got 0.5");
  EXPECT_EQ(errorOf(tinyWith("rewards: {outage_per_s: 1}\n")),
            "bad.yaml:10:25: rewards.outage_per_s: must be in [-1e+06, 0], got 1");
  EXPECT_EQ(errorOf(tinyWith("rewards: {handover: 0.5}\n")),
            "bad.yaml:10:21: rewards.handover: must be in [-1e+06, 0], got 0.5");
  EXPECT_EQ(errorOf(tinyWith("rewards: {handover: -1, rlf: 2}\n")),
            "bad.yaml:10:30: rewards.rlf: must be in [-1e+06, 0], got 2");
  EXPECT_EQ(
      parseScenario(std::string(test::kTinyYaml) + "rewards: {handover: -1, rlf: -5}\n", "ok.yaml")
          .rewards.rlf,
      -5.0);
  EXPECT_EQ(errorOf(tinyWith("vehicle: {battery_reserve: 1}\n")),
            "bad.yaml:10:28: vehicle.battery_reserve: must be in [0, 0.99], got 1");
  EXPECT_THAT(errorOf(tinyWith("vehicle: {over_battery: land}\n")),
              StartsWith("bad.yaml:10:25: vehicle.over_battery: unknown value 'land'"));
}

TEST(ScenarioErrors, WrongType) {
  EXPECT_EQ(errorOf(tinyWith("learning:\n  alpha: fast\n")),
            "bad.yaml:11:10: learning.alpha: expected a number, got 'fast'");
  EXPECT_EQ(errorOf(tinyWith("episode:\n  max_steps: 2.5\n")),
            "bad.yaml:11:14: episode.max_steps: expected an integer, got '2.5'");
  EXPECT_EQ(errorOf(tinyWith("rewards: [1, 2]\n")),
            "bad.yaml:10:10: rewards: expected a map of keys, got a list");
}

TEST(ScenarioErrors, NotANumber) {
  EXPECT_EQ(errorOf(tinyWith("learning:\n  gamma: .nan\n")),
            "bad.yaml:11:10: learning.gamma: expected a finite number, got '.nan'");
}

TEST(ScenarioErrors, OutOfRange) {
  EXPECT_EQ(errorOf(tinyWith("learning:\n  alpha: 1.5\n")),
            "bad.yaml:11:10: learning.alpha: must be in (0, 1], got 1.5");
  EXPECT_EQ(errorOf(tinyWith("learning:\n  alpha: 0\n")),
            "bad.yaml:11:10: learning.alpha: must be in (0, 1], got 0");
  EXPECT_EQ(errorOf(tinyWith("episode: {max_steps: 0}\n")),
            "bad.yaml:10:22: episode.max_steps: must be in [1, 100000000], got 0");
}

// channel.mobility (common/mobility_spec.h): ns-3 3.37's defaults, every key read, and
// each bad value refused where it stands.
TEST(Scenario, MobilityDefaultsAreNs3sAndEveryKeyIsRead) {
  const MobilitySpec d = parseScenario(test::kTinyYaml, "tiny.yaml").channel.mobility;
  EXPECT_EQ(d.measurement_period_s, 0.2);
  EXPECT_EQ(d.filter_k, 4);
  EXPECT_EQ(d.a3.hysteresis_db, 3.0);
  EXPECT_EQ(d.a3.time_to_trigger_s, 0.256);
  EXPECT_EQ(d.qout_db, -5.0);
  EXPECT_EQ(d.qin_db, -3.9);
  EXPECT_EQ(d.n310, 6);
  EXPECT_EQ(d.t310_s, 1.0);
  EXPECT_EQ(d.n311, 2);
  EXPECT_EQ(d.interruption_s, 0.05);
  const MobilitySpec m =
      parseScenario(tinyWith("channel:\n  mobility: {measurement_period_s: 0.04, filter_k: 8, "
                             "algorithm: a2a4_rsrq, a3: {hysteresis_db: 1, offset_db: 2, "
                             "time_to_trigger_s: 0.1}, height_threshold_m: 60, a3_above: "
                             "{hysteresis_db: 6}, triggering_cells: 2, n310: 1, t310_s: 2}\n"),
                    "m.yaml")
          .channel.mobility;
  EXPECT_EQ(m.measurement_period_s, 0.04);
  EXPECT_EQ(m.filter_k, 8);
  EXPECT_EQ(m.algorithm, HandoverAlgorithm::kA2A4Rsrq);
  EXPECT_EQ(m.a3.offset_db, 2.0);
  ASSERT_TRUE(m.a3_above.has_value());
  EXPECT_EQ(m.a3_above->hysteresis_db, 6.0);
  EXPECT_EQ(m.a3_above->time_to_trigger_s, 0.1);  // the rest as below the threshold
  EXPECT_EQ(m.a3At(50.0).hysteresis_db, 1.0);
  EXPECT_EQ(m.a3At(70.0).hysteresis_db, 6.0);
  EXPECT_EQ(m.triggering_cells, 2);
  EXPECT_EQ(m.t310_s, 2.0);
}

TEST(ScenarioErrors, BadMobilityValuesAreRefusedWhereTheyStand) {
  const auto mobility = [](const std::string& block) {
    return errorOf(tinyWith("channel:\n  mobility:\n    " + block + "\n"));
  };
  EXPECT_EQ(mobility("t310_s: -1"),
            "bad.yaml:12:13: channel.mobility.t310_s: must be in [0, 60], got -1");
  EXPECT_EQ(mobility("filter_k: 20"),
            "bad.yaml:12:15: channel.mobility.filter_k: must be in [0, 19], got 20");
  EXPECT_EQ(mobility("qin_db: -6"),
            "bad.yaml:12:13: channel.mobility.qin_db: Qin must not be below Qout (in-sync needs "
            "a better link than out-of-sync)");
  EXPECT_EQ(mobility("measurement_period_s: 0.015"),
            "bad.yaml:12:27: channel.mobility.measurement_period_s: must be a whole number of "
            "10 ms radio frames");
  EXPECT_THAT(mobility("a3: {time_to_trigger_s: -0.1}"),
              StartsWith("bad.yaml:12:29: channel.mobility.a3.time_to_trigger_s: must be in"));
  EXPECT_THAT(mobility("a3_above: {hysteresis_db: 5}"),
              StartsWith("bad.yaml:12:15: channel.mobility.a3_above: needs height_threshold_m"));
  EXPECT_THAT(mobility("algorithm: a5"), HasSubstr("expected one of: a3_rsrp, a2a4_rsrq"));
  EXPECT_THAT(mobility("n311: 0"), StartsWith("bad.yaml:12:11: channel.mobility.n311: must be"));
  EXPECT_THAT(mobility("handover_margin: 3"),
              StartsWith("bad.yaml:12:5: channel.mobility.handover_margin: unknown key"));
}

// learning.deep is kept as written for the deep learners' module, which reads its keys
// (tests/deep_learner/deep_spec_test.cc); here it must be a map. A predicted model with
// headings is refused whichever order the keys come in.
TEST(ScenarioErrors, TheDeepBlockIsKeptAndThePredictedModelWithHeadingsRefused) {
  const Scenario s = test::tinyScenario("learning:\n  deep: {hidden: 32, layers: 3}\n");
  ASSERT_TRUE(s.learning.deep);
  EXPECT_EQ(s.learning.deep->keyPath(), "learning.deep");
  EXPECT_FALSE(test::tinyScenario().learning.deep);
  EXPECT_THAT(errorOf(tinyWith("learning:\n  deep: 3\n")),
              StartsWith("bad.yaml:11:9: learning.deep: "));
  EXPECT_THAT(errorOf(tinyWith("learning: {model: predicted, state: cell_heading}\n")),
              HasSubstr("learning.model: 'predicted' needs learning.state: cell"));
  EXPECT_THAT(errorOf(tinyWith("learning: {state: cell_heading, model: predicted}\n")),
              HasSubstr("learning.model: 'predicted' needs learning.state: cell"));
}

TEST(ScenarioErrors, UnknownEnumValues) {
  EXPECT_EQ(errorOf(tinyWith("actions: queens\n")),
            "bad.yaml:10:10: actions: unknown value 'queens' (expected one of: standard, kings, "
            "standard_3d, kings_3d)");
  EXPECT_EQ(errorOf(tinyWith("learning:\n  epsilon: {schedule: cosine}\n")),
            "bad.yaml:11:23: learning.epsilon.schedule: unknown value 'cosine' (expected one of: "
            "constant, linear, exponential)");
  EXPECT_EQ(errorOf(tinyWith("learning: {state: grid}\n")),
            "bad.yaml:10:19: learning.state: unknown value 'grid' (expected one of: cell, "
            "cell_heading)");
}

TEST(ScenarioErrors, StartOffTheGrid) {
  std::string yaml = test::kTinyYaml;
  yaml.replace(yaml.find("start: [0, 0]"), 13, "start: [4, 0]");
  EXPECT_EQ(errorOf(yaml),
            "bad.yaml:8:8: start: cell [4, 0] is off the grid (columns 0..3, rows 0..2)");
}

// Numbers are bounded to what the model represents, and the key that is wrong is named:
// a cell index no longer wraps (4294967297 was cell 1), a huge map or a tiny cell no
// longer blames another key, a site a light-year away no longer gives full coverage.
TEST(ScenarioErrors, NumbersBeyondWhatTheModelRepresents) {
  const auto with = [](const char* from, const char* to) {
    std::string yaml = test::kTinyYaml;
    yaml.replace(yaml.find(from), std::string(from).size(), to);
    return errorOf(yaml);
  };
  EXPECT_EQ(with("start: [0, 0]", "start: [4294967297, 1]"),
            "bad.yaml:8:9: start[0]: must be a cell index in 0..3999999, got 4294967297");
  EXPECT_EQ(with("width_m: 1000", "width_m: 4611686018427388928"),
            "bad.yaml:3:12: area.width_m: must be in (0, 1e+07], got 4.61169e+18");
  EXPECT_EQ(with("width_m: 1000", "width_m: 1e308"),
            "bad.yaml:3:12: area.width_m: must be in (0, 1e+07], got 1e+308");
  EXPECT_EQ(with("cell_size_m: 250", "cell_size_m: 1e-320"),
            "bad.yaml:5:16: area.cell_size_m: must be in [0.01, 100000], got 9.99989e-321");
  EXPECT_EQ(with("x_m: 125", "x_m: 1e153"),
            "bad.yaml:7:20: sites[0].x_m: must be in [-1e+07, 1e+07], got 1e+153");
}

// What used to pass in silence or without a line: an empty file, a second document
// (ignored), a key without a value (taken as the default).
TEST(ScenarioErrors, EmptyFileSecondDocumentAndKeyWithoutValue) {
  EXPECT_EQ(errorOf(""), "bad.yaml:1:1: the file is empty: expected a YAML map of keys");
  EXPECT_EQ(errorOf(tinyWith("---\nname: other\n")),
            "bad.yaml:11:1: a second YAML document: a file holds one (remove the '---')");
  EXPECT_EQ(errorOf(tinyWith("learning: {episodes: ~}\n")),
            "bad.yaml:10:22: learning.episodes: has no value (leave the key out for its default)");
}

// Found by fuzz/fuzz_scenario.cc: yaml-cpp 0.7's LoadAll looped for ever (memory
// growing) on a stream that starts with ',' (jbeder/yaml-cpp#1319); it reads it as an
// empty document, which is a syntax error at the first line with content.
TEST(ScenarioErrors, TextThatYamlCppReadsAsNothingIsASyntaxErrorNotAHang) {
  EXPECT_EQ(errorOf("\n,\n"),
            "bad.yaml:2:1: YAML syntax error: no YAML map of keys could be read here");
  EXPECT_EQ(errorOf(", height_m: 25}\nstart: [0, 0]\n"),
            "bad.yaml:1:1: YAML syntax error: no YAML map of keys could be read here");
  EXPECT_EQ(errorOf("# a comment\n---\n"),
            "bad.yaml:1:1: the file is empty: expected a YAML map of keys");
}

TEST(ScenarioErrors, GoalOnANoFlyCell) {
  EXPECT_EQ(errorOf(tinyWith("no_fly: [[3, 2]]\n")),
            "bad.yaml:9:7: goal: the destination cell is a no-fly cell");
}

TEST(ScenarioErrors, UnreachableGoal) {
  // A wall down column 2 cuts the grid in two.
  EXPECT_EQ(errorOf(tinyWith("no_fly:\n  - {from: [2, 0], to: [2, 2]}\n")),
            "bad.yaml:9:7: goal: unreachable from the take-off cell with the 'standard' action "
            "set: no-fly cells block every route");
}

TEST(ScenarioErrors, DiagonalMovesSlipThroughACornerGap) {
  // Blocks (1,0), (0,1): no standard route, but the kings move (0,0) -> (1,1) exists.
  const std::string blocked = "no_fly: [[1, 0], [0, 1]]\n";
  EXPECT_THAT(errorOf(tinyWith(blocked)), HasSubstr("goal: unreachable"));
  EXPECT_NO_THROW(parseScenario(tinyWith(blocked + "actions: kings\n"), "ok.yaml"));
}

TEST(ScenarioErrors, MissingRequiredKey) {
  std::string yaml = test::kTinyYaml;
  yaml.erase(yaml.find("sites:"), yaml.find("start:") - yaml.find("sites:"));
  EXPECT_EQ(errorOf(yaml), "bad.yaml:1:1: sites: missing required key");
}

TEST(ScenarioErrors, AreaNotAWholeNumberOfCells) {
  std::string yaml = test::kTinyYaml;
  yaml.replace(yaml.find("width_m: 1000"), 13, "width_m: 1100");
  EXPECT_EQ(errorOf(yaml),
            "bad.yaml:3:12: area.width_m: must be a whole number of cells of cell_size_m = 250 m");
}

TEST(ScenarioErrors, YamlSyntaxError) {
  EXPECT_THAT(errorOf(tinyWith("learning: {alpha: 0.1\n")),
              StartsWith("bad.yaml:11:1: YAML syntax error: "));
}

TEST(ScenarioErrors, DuplicateSiteName) {
  std::string yaml = test::kTinyYaml;
  yaml.insert(yaml.find("start:"), "  - {name: A, x_m: 500, y_m: 500}\n");
  EXPECT_EQ(errorOf(yaml), "bad.yaml:8:12: sites[1].name: site name 'A' is used twice");
}

TEST(ScenarioErrors, EpsilonEndAboveStart) {
  EXPECT_EQ(errorOf(tinyWith("learning:\n  epsilon: {start: 0.1, end: 0.5}\n")),
            "bad.yaml:11:30: learning.epsilon.end: must not exceed epsilon.start");
}

TEST(Scenario, LearningFederationBlock) {
  const Scenario s = parseScenario(
      std::string(test::kTinyYaml) +
          "learning:\n  federation: {learners: 4, round_steps: 50, rule: median, trim: 0.25}\n",
      "tiny.yaml");
  EXPECT_EQ(s.learning.federation.learners, 4);
  EXPECT_EQ(s.learning.federation.round_episodes, 10);  // the default
  EXPECT_EQ(s.learning.federation.round_steps, 50);
  EXPECT_EQ(s.learning.federation.rule, AggregationKind::kMedian);
  EXPECT_EQ(s.learning.federation.trim, 0.25);
  EXPECT_EQ(test::tinyScenario().learning.federation.learners, 1);  // no federation
  EXPECT_EQ(errorOf(tinyWith("learning:\n  federation: {trim: 0.5}\n")),
            "bad.yaml:11:22: learning.federation.trim: must be below 0.5 (half cut from each "
            "end)");
  EXPECT_EQ(errorOf(tinyWith("learning:\n  federation: {learners: 0}\n")),
            "bad.yaml:11:26: learning.federation.learners: must be in [1, 1024], got 0");
  EXPECT_EQ(errorOf(tinyWith("learning:\n  federation: {round_steps: -1}\n")),
            "bad.yaml:11:29: learning.federation.round_steps: must be in [0, 100000000], got -1");
  EXPECT_EQ(errorOf(tinyWith("learning:\n  federation: {rule: krum}\n")),
            "bad.yaml:11:22: learning.federation.rule: unknown value 'krum' (expected one of: "
            "fedavg, visit_weighted, trimmed_mean, median, minimum)");
  EXPECT_EQ(s.learning.federation.missions, FederationMissions::kScenario);
  EXPECT_EQ(errorOf(tinyWith("learning:\n  federation: {missions: fleet}\n")),
            "bad.yaml:11:26: learning.federation.missions: fleet needs a fleet: block (its "
            "missions are the learners')");
  EXPECT_EQ(test::tinyScenario("learning:\n  federation: {missions: fleet}\n"
                               "fleet:\n  generate: {count: 2}\n")
                .learning.federation.missions,
            FederationMissions::kFromFleet);
}

TEST(ScenarioErrors, BadSeedList) {
  EXPECT_EQ(errorOf(tinyWith("seeds: 5-2\n")),
            "bad.yaml:10:8: seeds: bad seed list '5-2': range '5-2' is reversed");
}

TEST(ScenarioErrors, DuplicateKey) {
  EXPECT_EQ(errorOf(tinyWith("learning:\n  alpha: 0.1\n  alpha: 0.2\n")),
            "bad.yaml:12:3: learning.alpha: duplicate key");
}

TEST(ScenarioErrors, MissingFile) {
  try {
    loadScenario("/nonexistent/scenario.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/scenario.yaml: the scenario file does not exist");
  }
}

}  // namespace
}  // namespace skyroute

namespace skyroute {
namespace {

TEST(ScenarioLayers, AltitudesGiveLayersAndTheTakeOffLayer) {
  const Scenario s = parseScenario(
      std::string(test::kTinyYaml) +
          "flight: {altitudes_m: [40, 80, 120], start_altitude_m: 120}\nactions: kings_3d\n"
          "rewards: {climb_per_m: -0.02}\n",
      "layers.yaml");
  EXPECT_EQ(s.altitudes_m, (std::vector<double>{40.0, 80.0, 120.0}));
  EXPECT_EQ(s.start_layer, 2);
  EXPECT_EQ(s.altitude_m, 120.0);
  EXPECT_EQ(s.rewards.climb_per_m, -0.02);
  EXPECT_EQ(s.rewards.descend_per_m, -0.004);
  EXPECT_EQ(actionCount(s.actions), 10);
  EXPECT_EQ(verticalMove(s.actions, 8), Vertical::kClimb);
  EXPECT_EQ(verticalMove(s.actions, 9), Vertical::kDescend);
  EXPECT_EQ(verticalMove(s.actions, 7), Vertical::kNone);
  EXPECT_STREQ(actionName(s.actions, 9), "DOWN");
  // One altitude: one layer, as before.
  const Scenario flat = parseScenario(std::string(test::kTinyYaml), "flat.yaml");
  EXPECT_EQ(flat.altitudes_m, std::vector<double>{flat.altitude_m});
  EXPECT_EQ(flat.start_layer, 0);
}

TEST(ScenarioLayers, BadLayersAreClearErrors) {
  const auto with = [](const std::string& extra) {
    return errorOf(std::string(test::kTinyYaml) + extra);
  };
  EXPECT_THAT(with("flight: {altitudes_m: [80, 40]}\nactions: kings_3d\n"),
              HasSubstr("flight.altitudes_m[1]: altitudes must ascend"));
  EXPECT_THAT(with("flight: {altitudes_m: [80]}\nactions: kings_3d\n"),
              HasSubstr("flight.altitudes_m: two or more layers"));
  EXPECT_THAT(with("flight: {altitudes_m: [40, 80], altitude_m: 80}\nactions: kings_3d\n"),
              HasSubstr("flight.altitude_m: give altitude_m (one altitude) or altitudes_m"));
  EXPECT_THAT(with("flight: {altitudes_m: [40, 80], start_altitude_m: 60}\nactions: kings_3d\n"),
              HasSubstr("flight.start_altitude_m: must be one of flight.altitudes_m"));
  EXPECT_THAT(with("flight: {altitudes_m: [40, 80]}\nactions: kings\n"),
              HasSubstr("actions: flight.altitudes_m gives layers"));
  EXPECT_THAT(with("actions: standard_3d\n"),
              HasSubstr("actions: standard_3d climbs and descends between layers"));
}

}  // namespace
}  // namespace skyroute
