#include "apps/train_command.h"

#include <unistd.h>

#include <iostream>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>

#include "apps/experiment.h"
#include "apps/report.h"
#include "cellular_channel/channel_model.h"
#include "common/error.h"
#include "common/seeds.h"

namespace skyroute {
namespace {

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (item.empty()) throw UsageError("empty name in list '" + text + "'");
    items.push_back(item);
  }
  if (items.empty()) throw UsageError("no algorithm given");
  return items;
}

}  // namespace

CLI::App* addTrainCommand(CLI::App& app, TrainOptions& options) {
  CLI::App* train = app.add_subcommand(
      "train", "Train learners on a scenario and compare them with the exact optimum");
  train->add_option("scenario", options.scenario, "Scenario YAML file")->required();
  train
      ->add_option("--algo", options.algorithms,
                   "Comma-separated algorithms: qlearning, sarsa, expected_sarsa, optimal")
      ->capture_default_str();
  train->add_option("--seeds", options.seeds,
                    "Seeds, e.g. 1-30 or 1,2,5 (default: the scenario's `seeds`)");
  train->add_option("--out", options.out,
                    "Directory for summary.json, curves.csv, paths.csv (created)");
  train->add_flag("--inproc", options.inproc,
                  "Run every component in this process (currently the only mode)");
  train->add_option("--jobs", options.jobs, "Worker threads (default: one per core)")
      ->check(CLI::Range(0, 1024));
  train->add_flag("--quiet", options.quiet, "No progress line");
  return train;
}

int runTrain(const TrainOptions& options, std::ostream& out, std::ostream& err) {
  try {
    const Scenario scenario = loadScenario(options.scenario);
    const auto model = makeChannelModel(scenario.channel);
    ExperimentOptions experiment_options;
    experiment_options.algorithms = splitList(options.algorithms);
    experiment_options.seeds =
        options.seeds.empty() ? scenario.seeds : parseSeedList(options.seeds);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    experiment_options.jobs = options.jobs > 0 ? options.jobs : static_cast<int>(cores);
    experiment_options.progress = !options.quiet && isatty(STDERR_FILENO);
    const RadioMap radio = buildRadioMap(scenario, *model);
    const Experiment experiment =
        runExperiment(scenario, radio, model->name(), experiment_options, err);
    const auto rows = summarise(experiment, experiment_options.algorithms);
    printTable(out, scenario, experiment, rows);
    if (!options.out.empty()) {
      writeOutputs(options.out, scenario, experiment, rows);
      out << "wrote " << options.out << "/summary.json, curves.csv, paths.csv\n";
    }
    return 0;
  } catch (const ConfigError& e) {
    err << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const UsageError& e) {
    err << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace skyroute
