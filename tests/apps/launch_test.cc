// The distributed run as users start it: `skyroute launch` with real processes. Same
// bits as the in-process run, a killed process named within 5 s with nothing left
// behind, two runs at once apart, bad input refused before anything starts.
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cellular_channel/channel_model.h"
#include "planner/fleet_network.h"
#include "planner/fleet_planner.h"
#include "tests/apps/process_test_util.h"
#include "tests/cellular_channel/drive_test_log.h"
#include "tests/test_domain.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;
using test::readFile;
using test::runCommand;
using test::skyroute;
using ::testing::HasSubstr;

const std::string kSmall = std::string(SKYROUTE_SOURCE_DIR) + "/tests/data/small.yaml";

class Launch : public test::TempDirTest {
 protected:
  // The small test map with `episodes` episodes per learner.
  std::string small(int episodes) { return test::smallScenario(dir_, episodes); }

  // expectSameBitsBothWays for `common`, and the launch names channel model `model`.
  void runModel(const std::string& model, const std::string& common);
  // `launch` and `train --inproc` of `common` into `tag`_dist and `tag`_inproc give the
  // same files; the launch's output into `launch_output` when given.
  void expectSameBitsBothWays(const std::string& tag, const std::string& common,
                              std::string* launch_output = nullptr);

  void expectSameFiles(const fs::path& a, const fs::path& b) { test::expectSameResultFiles(a, b); }

  // Waits until the run's world process is stepping.
  void waitForWorld() {
    ASSERT_TRUE(
        test::waitForLogLine(dir_ / "o" / "logs" / "skyroute-world.log", "environments ready"));
  }
};

TEST_F(Launch, DistributedRunGivesTheSameBitsAsTheInProcessRun) {
  const std::string scenario = small(200);
  for (const char* envs : {"1", "4"}) {
    const fs::path dist = dir_ / (std::string("dist") + envs);
    const fs::path inproc = dir_ / (std::string("inproc") + envs);
    const std::string common =
        scenario + " --algo qlearning,sarsa,optimal --seeds 1-3 --parallel-envs " + envs;
    const auto d = runCommand(skyroute("launch " + common + " --out " + dist.string()));
    ASSERT_EQ(d.status, 0) << d.output;
    EXPECT_THAT(d.output, HasSubstr("distributed run"));
    const auto i = runCommand(skyroute("train " + common + " --inproc --out " + inproc.string()));
    ASSERT_EQ(i.status, 0) << i.output;
    expectSameFiles(dist, inproc);
    EXPECT_TRUE(fs::exists(dist / "logs" / "skyroute-world.log"));
  }
}

TEST_F(Launch, TrainWithoutInprocIsTheDistributedRun) {
  const std::string scenario = small(50);
  const auto o = runCommand(
      skyroute("train " + scenario + " --algo qlearning --seeds 1 --out " + (dir_ / "o").string()));
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("distributed run"));
}

TEST_F(Launch, KillingTheChannelStopsTheRunWithin5sNamingIt) {
  const std::string scenario = small(20000);  // long enough to be killed mid-run
  const std::string run_id = "killtest" + std::to_string(::getpid());
  auto launched = std::async(std::launch::async, [&] {
    return runCommand(skyroute("launch " + scenario + " --algo qlearning --seeds 1-4 --run-id " +
                               run_id + " --out " + (dir_ / "o").string()));
  });
  waitForWorld();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto killed_at = std::chrono::steady_clock::now();
  ASSERT_EQ(
      runCommand("pkill -KILL -f -- '" + test::pgrepPattern("skyroute-channel .*" + run_id) + "'")
          .status,
      0);
  const auto result = launched.get();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - killed_at).count();
  EXPECT_NE(result.status, 0);
  // The promise of the docs: a dead process is named within 5 s (polled every 20 ms).
  EXPECT_LT(seconds, 5.0);
  EXPECT_THAT(result.output, HasSubstr("skyroute-channel was killed by signal 9"));
  EXPECT_THAT(result.output, HasSubstr("Last lines of"));
  EXPECT_EQ(test::processesMentioning(run_id), 0) << "processes left behind";
}

// A stray participant named skyroute-world on the run's domain, of another run id, and
// then killed is not the run's process: its lease expiring must not abort the run (the
// launcher watches the participants that announced its run id, not names). The stray has
// no endpoints: a whole stray skyroute-world killed while the run's writers still held
// its readers left Fast DDS 2.9 sending GAPs to a reader that never acknowledged, which
// slowed the run to a crawl (docs/reliability.md, "A stray killed on the run's domain").
TEST_F(Launch, AStrayProcessOfTheSameNameDoesNotAbortTheRun) {
  const std::string scenario = small(2500);  // about 15 s distributed
  const test::HeldDomain held(180, 40);
  const std::string domain = std::to_string(held.id());
  const std::string stray = "stray" + std::to_string(::getpid());
  auto launched = std::async(std::launch::async, [&] {
    return runCommand(skyroute("launch " + scenario + " --algo qlearning --seeds 1 --domain " +
                               domain + " --out " + (dir_ / "o").string()));
  });
  waitForWorld();
  ASSERT_EQ(runCommand("(" + std::string(SKYROUTE_BIN_DIR) + "/stray_participant skyroute-world " +
                       domain + " " + stray + " > /dev/null 2>&1 &)")
                .status,
            0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));  // discovered by then
  ASSERT_EQ(runCommand("pkill -KILL -f -- '" +
                       test::pgrepPattern("stray_participant skyroute-world .*" + stray) + "'")
                .status,
            0);
  // The stray's 3 s lease expires while the run goes on (it used to abort the run then).
  ASSERT_EQ(launched.wait_for(std::chrono::seconds(4)), std::future_status::timeout)
      << "the run ended before the stray's lease expired: make it longer";
  const auto result = launched.get();
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output, ::testing::Not(HasSubstr("stopped answering")));
  EXPECT_THAT(result.output, HasSubstr("Table II"));
}

TEST_F(Launch, CtrlCStopsEverythingCleanly) {
  const std::string scenario = small(20000);
  const std::string run_id = "sigint" + std::to_string(::getpid());
  auto launched = std::async(std::launch::async, [&] {
    return runCommand("exec " +
                      skyroute("launch " + scenario + " --algo qlearning --seeds 1-4 --run-id " +
                               run_id + " --out " + (dir_ / "o").string()));
  });
  waitForWorld();
  ASSERT_EQ(
      runCommand("pkill -INT -f -- '" + test::pgrepPattern("skyroute launch .*" + run_id) + "'")
          .status,
      0);
  const auto result = launched.get();
  EXPECT_EQ(result.status, 130);
  EXPECT_THAT(result.output, HasSubstr("interrupted"));
  EXPECT_EQ(test::processesMentioning(run_id), 0) << "processes left behind";
  // The processes were stopped with SIGTERM and cleaned up: they say so and exit 130.
  EXPECT_THAT(readFile(dir_ / "o" / "logs" / "skyroute-world.log"), HasSubstr("slot steps;"));
}

TEST_F(Launch, KillingTheLauncherLeavesNoOrphans) {
  const std::string scenario = small(20000);
  const std::string run_id = "orphantest" + std::to_string(::getpid());
  auto launched = std::async(std::launch::async, [&] {
    return runCommand("exec " +
                      skyroute("launch " + scenario + " --algo qlearning --seeds 1-4 --run-id " +
                               run_id + " --out " + (dir_ / "o").string()));
  });
  waitForWorld();
  ASSERT_EQ(
      runCommand("pkill -KILL -f -- '" + test::pgrepPattern("skyroute launch .*" + run_id) + "'")
          .status,
      0);
  launched.get();
  int left = -1;
  for (int i = 0; i < 50 && left != 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    left = test::processesMentioning(run_id);
  }
  EXPECT_EQ(left, 0) << "processes left behind after the launcher was killed";
}

TEST_F(Launch, TwoConcurrentRunsDoNotInterfere) {
  const std::string scenario = small(200);
  auto first = std::async(std::launch::async, [&] {
    return runCommand(skyroute("launch " + scenario + " --algo qlearning --seeds 1-2 --out " +
                               (dir_ / "a").string()));
  });
  auto second = std::async(std::launch::async, [&] {
    return runCommand(skyroute("launch " + scenario + " --algo sarsa --seeds 3-4 --out " +
                               (dir_ / "b").string()));
  });
  const auto a = first.get();
  const auto b = second.get();
  ASSERT_EQ(a.status, 0) << a.output;
  ASSERT_EQ(b.status, 0) << b.output;
  ASSERT_EQ(
      runCommand(skyroute("train " + scenario + " --algo qlearning --seeds 1-2 --inproc --out " +
                          (dir_ / "ia").string()))
          .status,
      0);
  ASSERT_EQ(runCommand(skyroute("train " + scenario + " --algo sarsa --seeds 3-4 --inproc --out " +
                                (dir_ / "ib").string()))
                .status,
            0);
  expectSameFiles(dir_ / "a", dir_ / "ia");
  expectSameFiles(dir_ / "b", dir_ / "ib");
}

// Above 85 m the empirical model has no reliable zone at all, so every path has coverage 0
// and the optimum is a shortest route (14 moves, around the no-fly column: 13 at -1,
// then +10 = -3). The
// idealised disc model covers 500 m around each site at any height, so the same run
// against it finds covered routes with a higher return.
TEST_F(Launch, SwappingTheChannelModelChangesTheResultsAccordingly) {
  std::string text = readFile(small(200));
  text.replace(text.find("altitude_m: 80"), 14, "altitude_m: 100");
  const std::string empirical = (dir_ / "empirical.yaml").string();
  const std::string disc = (dir_ / "disc.yaml").string();
  std::ofstream(empirical) << text;
  std::ofstream(disc) << text << "channel: {model: ideal_disc, parameters: {radius_m: 500}}\n";
  const auto e =
      runCommand(skyroute("launch " + empirical + " --algo qlearning,optimal --seeds 1-2 --out " +
                          (dir_ / "e").string()));
  const auto d = runCommand(skyroute(
      "launch " + disc + " --algo qlearning,optimal --seeds 1-2 --out " + (dir_ / "d").string()));
  ASSERT_EQ(e.status, 0) << e.output;
  ASSERT_EQ(d.status, 0) << d.output;
  EXPECT_THAT(e.output, HasSubstr("channel empirical"));
  EXPECT_THAT(d.output, HasSubstr("channel ideal_disc"));
  const std::string e_summary = readFile(dir_ / "e" / "summary.json");
  const std::string d_summary = readFile(dir_ / "d" / "summary.json");
  EXPECT_THAT(e_summary, HasSubstr("\"optimal_return\": -3.0"));
  EXPECT_THAT(e_summary, HasSubstr("\"coverage_reliability\": 0.0,"));
  EXPECT_THAT(d_summary, ::testing::Not(HasSubstr("\"optimal_return\": -3.0")));
  EXPECT_THAT(d_summary, ::testing::Not(HasSubstr("\"coverage_reliability\": 0.0,")));
}

// Each channel model behind the channel process gives the in-process bits (shadowing,
// interference and fit files included): the empirical model in the tests above, every
// other one here.
TEST_F(Launch, EveryChannelModelRunsDistributedWithTheInProcessBits) {
  const std::string base = readFile(small(60));
  for (const char* model : {"empirical_disc", "ideal_disc", "empirical_fit", "tr36777_rma_av",
                            "tr36777_uma_av", "tr36777_umi_av"}) {
    SCOPED_TRACE(model);
    const std::string scenario = (dir_ / (std::string(model) + ".yaml")).string();
    // The disc models take no thresholds and have no shadowing.
    const bool disc = std::string(model) == "empirical_disc" || std::string(model) == "ideal_disc";
    std::ofstream(scenario) << base << "channel:\n  model: " << model << "\n"
                            << (disc ? ""
                                     : "  reliable_zone: {max_distance_m: 700, min_rsrp_dbm: -80}\n"
                                       "  parameters: {shadowing: {enabled: true}}\n");
    const std::string common = scenario + " --algo qlearning,optimal --seeds 1-2";
    runModel(model, common);
  }
  // The measured map over a generated drive-test log.
  test::writeDriveTestLogs(dir_ / "logs");
  const std::string measured = (dir_ / "measured_map.yaml").string();
  std::ofstream(measured) << test::withMeasuredMap(base, dir_ / "logs");
  runModel("measured_map", measured + " --algo qlearning,optimal --seeds 1-2");
}

// The learners with eligibility traces keep a trace per environment: the same bits.
TEST_F(Launch, TracedLearnersRunDistributedWithTheInProcessBits) {
  expectSameBitsBothWays("traces",
                         small(100) + " --algo qlambda,sarsa_lambda --seeds 1-2 --parallel-envs 4");
}

// The model-based learners keep one model, one radio estimate and one queue for all
// their environments, with shaping and predictions on: the same bits.
TEST_F(Launch, ModelBasedLearnersRunDistributedWithTheInProcessBits) {
  std::string yaml = readFile(small(100));
  yaml.replace(yaml.find("learning:"), 9,
               "learning:\n  shaping: distance\n  model: predicted\n  planning_steps: 20");
  const std::string scenario = (dir_ / "small_shaped.yaml").string();
  std::ofstream(scenario) << yaml;
  expectSameBitsBothWays(
      "model",
      scenario + " --algo dyna_q,prioritized_sweeping,qlearning --seeds 1-2 --parallel-envs 4");
}

#ifdef SKYROUTE_HAVE_TORCH
// The deep learners over DDS, two environments each: the same curves, paths, values and
// networks, byte for byte.
TEST_F(Launch, DeepLearnersRunDistributedWithTheInProcessBits) {
  expectSameBitsBothWays("deep", small(40) + " --algo dqn,ppo --seeds 1-2 --parallel-envs 2");
  for (const char* file : {"dqn-seed1.pt", "dqn-seed2.pt", "ppo-seed1.pt", "ppo-seed2.pt"}) {
    const std::string weights = readFile(dir_ / "deep_dist" / "weights" / file);
    EXPECT_FALSE(weights.empty()) << file;
    EXPECT_TRUE(weights == readFile(dir_ / "deep_inproc" / "weights" / file)) << file;
  }
}
#endif

// Three altitude layers: the radio map, the link queries and the paths carry layers.
TEST_F(Launch, AltitudeLayersRunDistributedWithTheInProcessBits) {
  std::string yaml = readFile(fs::path(SKYROUTE_SOURCE_DIR) / "scenarios" / "altitude_layers.yaml");
  yaml.replace(yaml.find("episodes: 3000"), 14, "episodes: 300");
  const std::string scenario = (dir_ / "altitude_layers.yaml").string();
  std::ofstream(scenario) << yaml;
  runModel("tr36777_uma_av",
           scenario + " --algo qlearning,sarsa,optimal --seeds 1-2 --parallel-envs 16");
  // The optimum climbs from the take-off layer: some path row is in layer 1.
  EXPECT_THAT(readFile(dir_ / "tr36777_uma_av_dist" / "paths.csv"), HasSubstr(",1\n"));
}

// rewards.outage_per_s over DDS: the outage probabilities travel in the radio map and in
// every link report (TR 36.777 shadowing with Rician fading, so they are fractions).
TEST_F(Launch, OutageRewardRunsDistributedWithTheInProcessBits) {
  std::string yaml = readFile(fs::path(SKYROUTE_SOURCE_DIR) / "scenarios" / "outage.yaml");
  yaml.replace(yaml.find("episodes: 3000"), 14, "episodes: 300");
  // Unfinished flights stop at 200 steps: each one's expected outage is measured.
  yaml.replace(yaml.find("max_steps: 1000"), 15, "max_steps: 200");
  yaml.replace(yaml.find("model: empirical"), 16,
               "model: tr36777_uma_av\n  fading: {rician_k_db: 9}\n"
               "  parameters: {shadowing: {enabled: true, seed: 1}}");
  const std::string scenario = (dir_ / "outage.yaml").string();
  std::ofstream(scenario) << yaml;
  runModel("tr36777_uma_av", scenario + " --algo qlearning,optimal --seeds 1-2 --parallel-envs 16");
}

// rewards.handover over DDS: the mobility legs travel in the radio map, and the world
// process pays them as the in-process world does (the paper's map, where the optimum
// changes with the reward).
TEST_F(Launch, HandoverRewardRunsDistributedWithTheInProcessBits) {
  std::string yaml = readFile(fs::path(SKYROUTE_SOURCE_DIR) / "scenarios" / "paper.yaml");
  yaml.replace(yaml.find("episodes: 3000"), 14, "episodes: 300");
  yaml.replace(yaml.find("max_steps: 1000"), 15, "max_steps: 200");
  yaml.replace(yaml.find("reliable_move: -0.3"), 19, "reliable_move: -0.3\n  handover: -1");
  const std::string scenario = (dir_ / "handover.yaml").string();
  std::ofstream(scenario) << yaml;
  expectSameBitsBothWays("handover",
                         scenario + " --algo qlearning,optimal --seeds 1-2 --parallel-envs 16");
  // The optimum of the augmented MDP: 50 steps (52 without the reward).
  EXPECT_THAT(readFile(dir_ / "handover_dist" / "summary.json"), HasSubstr("\"handovers\": 7.0"));
}

void Launch::expectSameBitsBothWays(const std::string& tag, const std::string& common,
                                    std::string* launch_output) {
  const fs::path dist = dir_ / (tag + "_dist"), inproc = dir_ / (tag + "_inproc");
  const auto d = runCommand(skyroute("launch " + common + " --out " + dist.string()));
  ASSERT_EQ(d.status, 0) << d.output;
  if (launch_output) *launch_output = d.output;
  ASSERT_EQ(runCommand(skyroute("train " + common + " --inproc --out " + inproc.string())).status,
            0);
  expectSameFiles(dist, inproc);
}

void Launch::runModel(const std::string& model, const std::string& common) {
  std::string output;
  expectSameBitsBothWays(model, common, &output);
  EXPECT_THAT(output, HasSubstr(std::string("channel ") + model));
}

TEST_F(Launch, BadScenarioExitsTwoBeforeStartingAnything) {
  const std::string bad = (dir_ / "bad.yaml").string();
  std::ofstream(bad) << readFile(kSmall) << "unexpected: 1\n";
  const auto o = runCommand(skyroute("launch " + bad + " --out " + (dir_ / "o").string()));
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr("unexpected: unknown key"));
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

TEST_F(Launch, EveryProcessHasHelpAndRefusesABadScenario) {
  const std::string bad = (dir_ / "bad.yaml").string();
  std::ofstream(bad) << "name: x\n";
  for (const char* process :
       {"skyroute-world", "skyroute-channel", "skyroute-learner", "skyroute-aggregator"}) {
    const std::string exe = std::string(SKYROUTE_BIN_DIR) + "/" + process;
    EXPECT_EQ(runCommand(exe + " --help").status, 0) << process;
    const auto o = runCommand(exe + " " + bad + " --timeout 1");
    EXPECT_EQ(o.status, 2) << process << ": " << o.output;
    EXPECT_THAT(o.output, HasSubstr("bad.yaml:1:1: area: missing required key")) << process;
    EXPECT_EQ(runCommand(exe + " /nonexistent.yaml").status, 2) << process;
  }
}

// The fleet flown by processes (skyroute fleet --worlds K): the channel process solves
// the shared network from the states of K world processes, each flying its share of the
// UAVs, and the fleet's files are those of the in-process flight, byte for byte.
TEST_F(Launch, TheFleetFlownByOneTwoOrFourWorldProcessesGivesTheInProcessBits) {
  const std::string fleet =
      std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/paper_fleet.yaml --algo fleet_prioritised";
  const auto inproc =
      runCommand(skyroute("fleet " + fleet + " --quiet --out " + (dir_ / "inproc").string()));
  ASSERT_EQ(inproc.status, 0) << inproc.output;
  for (const char* worlds : {"1", "2", "4"}) {
    const fs::path out = dir_ / (std::string("worlds") + worlds);
    const auto dist = runCommand(
        skyroute("fleet " + fleet + " --quiet --worlds " + worlds + " --out " + out.string()));
    ASSERT_EQ(dist.status, 0) << dist.output;
    EXPECT_THAT(dist.output, HasSubstr("flown by skyroute-channel and " + std::string(worlds) +
                                       " world process"));
    for (const char* file : {"fleet.csv", "summary.json", "fleet_routes.csv",
                             "rise_over_thermal.png", "fleet_prioritised/site_load.png"}) {
      const std::string left = readFile(dir_ / "inproc" / file);
      EXPECT_FALSE(left.empty()) << file;
      EXPECT_TRUE(left == readFile(out / file)) << file << " differs with --worlds " << worlds;
    }
    // Every world process flew its own UAVs and said so in its log.
    const std::string log =
        readFile(out / "logs" / "fleet_prioritised" /
                 (std::string(worlds) == "1" ? "skyroute-world.log"
                                             : "skyroute-world-" + std::string(worlds) + ".log"));
    EXPECT_THAT(log, HasSubstr("UAV samples in the air"));
  }
}

// The states a fleet's world processes send for `scenario_file`'s prioritised plan (as
// `skyroute fleet` plans it): each UAV's state at the samples where it differs from the
// sample before, every UAV starting not in the air.
long long stateChanges(const std::string& scenario_file) {
  Scenario scenario = loadScenario(scenario_file);
  scenario.rewards.handover = scenario.rewards.rlf = 0.0;
  const auto model = makeChannelModel(scenario);
  const FleetPlan plan = planFleetPrioritised(scenario, buildRadioMap(scenario, *model));
  const double sample_s = scenario.fleet.network.sample_s;
  const std::uint32_t samples = flightSamples(sample_s, flightEnd(scenario, plan.routes));
  long long changes = 0;
  for (const TimedRoute& route : plan.routes) {
    int last = -1;
    for (std::uint32_t k = 0; k < samples; ++k) {
      const int state = stateAt(route, scenario, static_cast<double>(k) * sample_s);
      changes += state != last;
      last = state;
    }
  }
  return changes;
}

// The flight recorded (--record): every fleet topic in the run file, a state per UAV and
// sample, a link per airborne UAV sample, the sites per sample; and Foxglove's own reader
// takes its MCAP export and decodes the keyed topics against their IDL.
TEST_F(Launch, AFleetFlightIsRecordedAndFoxgloveReadsItsExport) {
  const fs::path out = dir_ / "recorded";
  const auto flown = runCommand(skyroute("fleet " + std::string(SKYROUTE_SOURCE_DIR) +
                                         "/scenarios/paper_fleet.yaml --algo fleet_prioritised "
                                         "--quiet --worlds 2 --record --out " +
                                         out.string()));
  ASSERT_EQ(flown.status, 0) << flown.output;
  const fs::path run = out / "fleet_prioritised" / "run.db";
  const auto info = runCommand(skyroute("info --json " + run.string()));
  ASSERT_EQ(info.status, 0) << info.output;
  const nlohmann::json j = nlohmann::json::parse(info.output);
  EXPECT_TRUE(j["complete"].get<bool>());
  std::map<std::string, long long> count;
  for (const auto& t : j["topics"]) count[t["name"]] = t["count"].get<long long>();
  // 8 UAVs over the plan's 947 samples of 1 s (the last lands at 946.67 s), a UAV's state
  // at each sample where it changed (counted here from the same plan), each world's count
  // of them at every sample, and a link at each of a UAV's samples in the air.
  const nlohmann::json summary = nlohmann::json::parse(readFile(out / "summary.json"));
  double airborne_s = 0.0;
  for (const auto& uav : summary["planners"]["fleet_prioritised"]["uavs"])
    airborne_s += uav["airborne_s"].get<double>();
  EXPECT_EQ(count["skyroute_fleet_plan"], 1);
  EXPECT_EQ(count["skyroute_fleet_sites"], 947);
  const long long changes = stateChanges(SKYROUTE_SOURCE_DIR "/scenarios/paper_fleet.yaml");
  EXPECT_GT(changes, 8 * 2);  // more than each UAV's take-off and landing
  EXPECT_LT(changes, 8 * 947 / 4);
  EXPECT_EQ(count["skyroute_fleet_state"], changes);
  EXPECT_EQ(count["skyroute_fleet_states_sent"], 2 * 947);
  EXPECT_EQ(count["skyroute_fleet_link"], static_cast<long long>(airborne_s));

  if (std::system("command -v node > /dev/null 2>&1") != 0 ||
      !fs::exists(fs::path(SKYROUTE_SOURCE_DIR) / "tests/node/node_modules/@mcap/core"))
    GTEST_SKIP() << "node or tests/node/node_modules missing: run scripts/install-deps.sh";
  const fs::path mcap = dir_ / "fleet.mcap";
  const auto exported =
      runCommand(skyroute("export " + run.string() + " --format mcap --out " + mcap.string()));
  ASSERT_EQ(exported.status, 0) << exported.output;
  const auto read = runCommand("node " + std::string(SKYROUTE_SOURCE_DIR) +
                               "/tests/node/read_mcap.js " + mcap.string() + " 2>/dev/null");
  ASSERT_EQ(read.status, 0) << read.output;
  const nlohmann::json m = nlohmann::json::parse(read.output);
  EXPECT_EQ(m["counts"]["skyroute_fleet_state"], changes);
  EXPECT_EQ(m["first"]["skyroute_fleet_state"]["tick"], 0);
  EXPECT_EQ(m["first"]["skyroute_fleet_plan"]["uav_id"].size(), 8u);
  EXPECT_EQ(m["first"]["skyroute_fleet_plan"]["samples"], 947);
}

}  // namespace
}  // namespace skyroute
