#include "apps/mission_commands.h"

#include <cstdio>
#include <filesystem>
#include <ostream>

#include <CLI/CLI.hpp>

#include "apps/cli_checks.h"
#include "apps/run_export_command.h"
#include "cellular_channel/channel_model.h"
#include "common/error.h"
#include "common/file_io.h"
#include "mission/evaluation.h"
#include "mission/export_formats.h"
#include "mission/fleet_evaluation.h"
#include "mission/route_choice.h"
#include "recorder/playback/run_file.h"
#include "recorder/sqlite_run_storage.h"
#include "results/result_files.h"

namespace fs = std::filesystem;

namespace skyroute {
namespace {

RunContents readSource(const ExportOptions& options) {
  if (fs::is_directory(options.source))
    return readOutputDirectory(options.source, options.scenario_file);
  RunContents run = readRunFile(SqliteRunReader(options.source), options.source, false);
  if (!options.scenario_file.empty()) run.scenario = loadScenario(options.scenario_file);
  if (!run.scenario)
    throw InputError(options.source + " holds no readable scenario (give --scenario)");
  return run;
}

}  // namespace

CLI::App* addExportCommand(CLI::App& app, ExportOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Write a route of a run as a flight plan a ground station flies (QGroundControl .plan, "
      "QGC WPL waypoints) or as a map (GeoJSON, KML; the scenario must be placed on the "
      "earth, area.origin), or a whole run file as MCAP for Foxglove (--format mcap)");
  cmd->add_option("source", options.source, "Run file (--record) or a train/launch --out folder")
      ->required();
  cmd->add_option("--algo", options.algorithm,
                  "optimal, a learner of the run (qlearning, sarsa, ...), or best (the learner "
                  "whose shared greedy path has the highest return)")
      ->capture_default_str();
  cmd->add_option("--seed", options.seed,
                  "The seed whose greedy path to export (default: the path most seeds share)")
      ->check(CLI::NonNegativeNumber);  // CLI11 would read -1 as 2^64 - 1
  std::string formats;
  for (const ExportFormat& f : exportFormats())
    formats += std::string(formats.empty() ? "" : ", ") + f.name;
  cmd->add_option("--format", options.format,
                  "One of: " + formats + "; of a run file: " + runExportFormatNames());
  cmd->add_option("--topics", options.topics,
                  "mcap: the topics to write, comma-separated (default: every recorded one); "
                  "csv: the one topic to write");
  cmd->add_option("--rows", options.rows,
                  "csv: the sequence field whose elements are the rows (default: the type's "
                  "first sequence, a row per slot for the lockstep topics)");
  cmd->add_flag("--all", options.all, "Write every format into --out DIR as route.<format>");
  cmd->add_option("--out", options.out, "File to write (with --all: a folder)")->required();
  cmd->add_option("--scenario", options.scenario_file,
                  "Scenario file to use instead of the one the run names");
  cmd->add_option("--end", options.end, "After the destination: rtl (return to launch) or land")
      ->check(CLI::IsMember(namesOf(kMissionEndNames)))
      ->capture_default_str();
  cmd->add_option("--autopilot", options.autopilot, "px4 or ardupilot (the plan's firmwareType)")
      ->check(CLI::IsMember(namesOf(kAutopilotNames)))
      ->capture_default_str();
  cmd->add_option("--home-amsl", options.mission.home_amsl_m,
                  "Take-off height above mean sea level in metres, for plannedHomePosition")
      ->check(finiteRange(-500.0, 9000.0))
      ->capture_default_str();
  return cmd;
}

int runExport(const ExportOptions& options, std::ostream& out, std::ostream& err) {
  if (options.all == !options.format.empty()) {
    err << "error: give either --format NAME or --all\n";
    return kExitBadInput;
  }
  if (isRunExportFormat(options.format)) return runRunExport(options, out, err);
  std::vector<std::pair<std::string, std::string>> files;
  const int status = reportingBadInput(err, [&] {
    const std::vector<std::string> outputs = checkedExportOutputs(options);
    const RunContents run = readSource(options);
    const ChosenRoute route = chooseRoute(run, options.algorithm, options.seed);
    const auto model = makeChannelModel(*run.scenario);
    MissionLabels labels = route.labels;
    if (labels.channel_model.empty()) labels.channel_model = model->name();
    MissionOptions mission_options = options.mission;
    mission_options.end = valueNamed(kMissionEndNames, options.end, MissionEnd::kReturnToLaunch);
    mission_options.autopilot = valueNamed(kAutopilotNames, options.autopilot, Autopilot::kPx4);
    const MissionDocument mission =
        missionDocument(*run.scenario, *model, route.path, labels, mission_options);
    if (options.all) {
      for (std::size_t i = 0; i < exportFormats().size(); ++i)
        files.emplace_back(outputs[i], exportFormats()[i].write(mission));
    } else {
      files.emplace_back(options.out, exportFormat(options.format).write(mission));
    }
    char summary[160];
    std::snprintf(summary, sizeof summary, "%zu waypoints, %.3f km, %.1f %% in reliable coverage, ",
                  mission.waypoints.size(), mission.metrics.length_m / 1000.0,
                  100.0 * mission.metrics.coverageReliability());
    out << labels.algorithm << ", seed " << labels.seed << " (" << labels.route << "): " << summary
        << mobilityText(mission.metrics.mobility) << "\n";
    return 0;
  });
  if (status != 0) return status;
  try {
    // A folder that does not exist yet is made (checkedExportOutputs found it can be).
    const fs::path folder =
        options.all ? fs::path(options.out) : fs::path(options.out).parent_path();
    if (!folder.empty()) fs::create_directories(folder);
    writeFilesAtomically(files);
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return kExitFailed;
  }
  for (const auto& [path, text] : files) out << "wrote " << path << "\n";
  return 0;
}

CLI::App* addEvaluateCommand(CLI::App& app, EvaluateOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "Fly a mission made elsewhere (QGroundControl .plan, QGC WPL, GeoJSON LineString) "
      "through a scenario's channel model: length, coverage reliability, handovers, no-fly "
      "crossings, the longest stretch outside reliable coverage, and the exact optimum "
      "between its ends");
  cmd->add_option("mission", options.mission,
                  "The mission file, or a folder of them (one .plan or .waypoints per UAV, "
                  "checked together for separation in time)")
      ->required();
  cmd->add_option("scenario", options.scenario, "The scenario (placed on the earth)")->required();
  cmd->add_option("--out", options.out, "Folder for evaluation.json and evaluation.png");
  cmd->add_flag("--json", options.json, "Print the evaluation as JSON");
  cmd->add_option("--speed", options.speed_mps, "Cruise speed in m/s (default: the mission's)")
      ->check(finiteRange(0.1, 500.0));
  cmd->add_option("--size", options.width_px, "Width of the figure in pixels")
      ->check(CLI::Range(320, 12000))
      ->capture_default_str();
  return cmd;
}

namespace {

// A folder of plans, one per UAV: each evaluated, and all checked for separation.
int runFleetEvaluate(const EvaluateOptions& options, std::ostream& out, std::ostream& err) {
  FleetEvaluation fleet;
  if (const int status = reportingBadInput(err, [&] {
        fleet = evaluateFleet(loadScenario(options.scenario), options.mission, {options.speed_mps});
        return 0;
      })) {
    return status;
  }
  const nlohmann::ordered_json json = fleetEvaluationJson(fleet);
  out << (options.json ? json.dump(2) + "\n" : fleetEvaluationText(fleet));
  if (options.out.empty()) return 0;
  try {
    fs::create_directories(options.out);
    const std::string path = (fs::path(options.out) / "fleet_evaluation.json").string();
    writeFileAtomically(path, json.dump(2) + "\n");
    if (!options.json) out << "wrote " << path << "\n";
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return kExitFailed;
  }
  return 0;
}

}  // namespace

int runEvaluate(const EvaluateOptions& options, std::ostream& out, std::ostream& err) {
  if (fs::is_directory(options.mission)) return runFleetEvaluate(options, out, err);
  Evaluation evaluation;
  if (const int status = reportingBadInput(err, [&] {
        const Scenario scenario = loadScenario(options.scenario);
        evaluation =
            evaluateMission(scenario, readFlightPlan(options.mission), {options.speed_mps});
        return 0;
      })) {
    return status;
  }
  const nlohmann::ordered_json json = evaluationJson(evaluation);
  out << (options.json ? json.dump(2) + "\n" : evaluationText(evaluation));
  if (options.out.empty()) return 0;
  try {
    fs::create_directories(options.out);
    writeFileAtomically((fs::path(options.out) / "evaluation.json").string(), json.dump(2) + "\n");
    const std::string figure = drawEvaluation(evaluation, options.out, options.width_px);
    if (!options.json) out << "wrote " << figure << "\n";
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return kExitFailed;
  }
  return 0;
}

}  // namespace skyroute
