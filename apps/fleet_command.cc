#include "apps/fleet_command.h"

#include <filesystem>
#include <ostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "apps/cli_checks.h"
#include "cellular_channel/channel_model.h"
#include "common/error.h"
#include "common/exit_status.h"
#include "common/file_io.h"
#include "fleet_learning/fleet_learning.h"
#include "launcher/fleet_launch.h"
#include "launcher/run_failed.h"
#include "mission/fleet_plans.h"
#include "planner/fleet_cbs.h"
#include "planner/fleet_interference.h"
#include "results/fleet_figures.h"
#include "results/fleet_table.h"

namespace skyroute {

CLI::App* addFleetCommand(CLI::App& app, FleetOptions& options) {
  CLI::App* fleet = app.add_subcommand(
      "fleet",
      "Plan a scenario's fleet (its fleet: block) and report every UAV against its own optimum");
  fleet->add_option("scenario", options.scenario, "Scenario YAML file with a fleet: block")
      ->required();
  fleet
      ->add_option("--algo", options.algorithms,
                   "Comma-separated fleet planners: fleet_independent, fleet_prioritised, "
                   "fleet_cbs, fleet_interference, fleet_learned (every UAV a learner, by "
                   "best responses in the others' sky) and fleet_learned_together (all "
                   "learning at once)")
      ->capture_default_str();
  fleet
      ->add_option("--out", options.out,
                   "Directory for the fleet table (fleet.md, fleet.csv, summary.json), the "
                   "routes in time, the figures and each planner's flight plans")
      ->required();
  fleet
      ->add_option("--start-time", options.start_time,
                   "The fleet's time 0 in the timed GeoJSON and KML, as YYYY-MM-DDTHH:MM:SSZ")
      ->default_str(kDefaultFleetStart);
  fleet
      ->add_option("--cbs-max-nodes", options.cbs_max_nodes,
                   "fleet_cbs: stop after this many search nodes with its best plan and bound")
      ->check(CLI::Range(1LL, 100'000'000LL))
      ->capture_default_str();
  fleet
      ->add_option("--cbs-time-limit", options.cbs_time_limit_s,
                   "fleet_cbs: stop after this many seconds with its best plan and bound")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  fleet
      ->add_option("--learner", options.learner,
                   "fleet_learned: every UAV's learner (a tabular one of --algo's table)")
      ->capture_default_str();
  fleet->add_option("--learner-seed", options.learner_seed, "fleet_learned: the learners' seed")
      ->capture_default_str();
  fleet
      ->add_option("--episodes-per-turn", options.episodes_per_turn,
                   "fleet_learned: each UAV's episodes in each of its turns; "
                   "fleet_learned_together: every UAV's episodes (default: the scenario's "
                   "learning.episodes)")
      ->check(CLI::Range(1, 100'000'000));
  fleet
      ->add_option("--worlds", options.worlds,
                   "Fly every plan through the shared network in processes: skyroute-channel and "
                   "this many skyroute-world, UAV u in world u mod K (0: in this process; the "
                   "same bits); their logs in OUT/logs/<planner>/")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  fleet
      ->add_option("--timeout", options.timeout_s,
                   "With --worlds: seconds to wait for a process before giving up")
      ->check(finiteRange(0.1, 86400.0))
      ->capture_default_str();
  fleet->add_flag("--record", options.record,
                  "With --worlds: record each planner's flight (every fleet topic) into "
                  "OUT/<planner>/run.db, for skyroute info, replay and export");
  fleet->add_flag("--quiet", options.quiet, "Print only the files written");
  return fleet;
}

namespace {

std::vector<std::string> plannerNames(const std::string& list) {
  std::vector<std::string> names;
  std::stringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    if (name != kFleetIndependentName && name != kFleetPrioritisedName && name != kFleetCbsName &&
        name != kFleetInterferenceName && name != kFleetLearnedName &&
        name != kFleetLearnedTogetherName) {
      throw UsageError("--algo: unknown fleet planner '" + name +
                       "' (expected fleet_independent, fleet_prioritised, fleet_cbs, "
                       "fleet_interference, fleet_learned or fleet_learned_together)");
    }
    names.push_back(name);
  }
  if (names.empty()) throw UsageError("--algo: name at least one fleet planner");
  return names;
}

int planFleet(const FleetOptions& options, std::ostream& out, std::ostream& err) {
  const std::vector<std::string> names = plannerNames(options.algorithms);
  Scenario scenario = loadScenario(options.scenario);
  if (scenario.fleet.empty()) throw InputError(options.scenario + ": has no fleet: block to plan");
  scenario.rewards.handover = scenario.rewards.rlf = 0.0;  // the fleet plans on cells
  checkOutputDirectory(options.out, "--out");
  if (options.record && options.worlds == 0)
    throw UsageError("--record records a flight by processes: give --worlds too");
  if (options.worlds > 0) checkFleetWorlds(options.worlds, scenario.fleet.missions.size());
  parseUtcTime(options.start_time.empty() ? kDefaultFleetStart : options.start_time);
  const auto model = makeChannelModel(scenario);
  const RadioMap radio = buildRadioMap(scenario, *model);
  const NetworkMap network = buildNetworkMap(scenario, *model);
  const FleetPlan independent = planFleetIndependent(scenario, radio);
  std::vector<FleetPlan> plans;
  for (const std::string& name : names) {
    if (name == kFleetIndependentName) {
      plans.push_back(independent);
    } else if (name == kFleetPrioritisedName) {
      plans.push_back(planFleetPrioritised(scenario, radio));
    } else if (name == kFleetInterferenceName) {
      plans.push_back(planFleetInterference(scenario, radio, network));
    } else if (name == kFleetLearnedName || name == kFleetLearnedTogetherName) {
      const FleetLearningSpec spec{options.learner, options.learner_seed,
                                   options.episodes_per_turn};
      plans.push_back(name == kFleetLearnedName
                          ? learnFleet(scenario, radio, network, spec)
                          : learnFleetTogether(scenario, radio, network, spec));
    } else {
      plans.push_back(
          planFleetCbs(scenario, radio, {options.cbs_max_nodes, options.cbs_time_limit_s}));
    }
  }
  std::vector<FleetNetworkTimeline> networks;
  for (const FleetPlan& plan : plans) {
    if (options.worlds == 0) {
      networks.push_back(networkOver(scenario, network, plan.routes));
      continue;
    }
    const std::string planner_dir = options.out + "/" + plan.algorithm;
    const FleetLaunchOptions launch{options.scenario,
                                    options.worlds,
                                    options.out + "/logs/" + plan.algorithm,
                                    options.timeout_s,
                                    0.0,
                                    !options.quiet,
                                    options.record ? planner_dir + "/run.db" : ""};
    std::filesystem::create_directories(planner_dir);
    networks.push_back(flyFleet(launch, scenario, network, plan, err));
    out << plan.algorithm << ": flown by skyroute-channel and " << options.worlds
        << " world process" << (options.worlds > 1 ? "es" : "")
        << (options.record ? ", recorded in " + launch.record : std::string()) << "\n";
  }
  const FleetTable table = fleetTable(scenario, plans, independent, networks);
  const std::string md = fleetMarkdown(table, scenario.name);
  const std::string dir = options.out + "/";
  std::vector<std::pair<std::string, std::string>> files = {
      {dir + "fleet.md", md},
      {dir + "fleet.csv", fleetCsv(table)},
      {dir + "summary.json", fleetJson(table, scenario.name)},
      {dir + "fleet_routes.csv", fleetRoutesCsv(scenario, plans)}};
  for (auto& [name, png] : fleetFigures(scenario, *model, radio, plans, networks))
    files.push_back({dir + name, std::move(png)});
  if (scenario.geo_origin) {  // on the earth: the flight plans too
    for (const FleetPlan& plan : plans) {
      for (auto& [name, text] : fleetPlanFiles(scenario, *model, plan, options.start_time))
        files.push_back({dir + plan.algorithm + "/" + name, std::move(text)});
    }
  }
  try {
    for (const FleetPlan& plan : plans) std::filesystem::create_directories(dir + plan.algorithm);
    writeFilesAtomically(files);
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return kExitFailed;
  }
  if (!options.quiet) out << md;
  out << "wrote " << files.size() << " files in " << options.out
      << ": fleet.md, fleet.csv, summary.json, fleet_routes.csv, separation.png, "
         "rise_over_thermal.png, and per planner "
         "routes.png, site_load.png"
      << (scenario.geo_origin ? ", <id>.plan, <id>.waypoints, fleet.geojson, fleet.kml" : "")
      << "\n";
  return kExitOk;
}

}  // namespace

int runFleetCommand(const FleetOptions& options, std::ostream& out, std::ostream& err) {
  try {
    return reportingBadInput(err, [&] { return planFleet(options, out, err); });
  } catch (const RunFailed& e) {
    if (!e.reported()) err << "error: " << e.what() << "\n";
    return e.status();
  }
}

}  // namespace skyroute
