#include "apps/train_command.h"

#include <unistd.h>

#include <iostream>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>

#include "apps/bad_input.h"
#include "apps/experiment.h"
#include "apps/render_command.h"
#include "apps/report.h"
#include "cellular_channel/channel_model.h"
#include "common/error.h"
#include "common/seeds.h"

namespace skyroute {
namespace {

void addDistributedOptions(CLI::App& command, TrainOptions& options) {
  command.add_flag("--quiet", options.quiet, "No progress line");
  command.add_option("--figures", options.figures,
                     "Also draw the run's figures and Table II files into this directory "
                     "(as skyroute render)");
  command
      .add_option("--parallel-envs", options.parallel_envs,
                  "Environments per learner (default: the scenario's parallel_envs)")
      ->check(CLI::Range(1, 4096));
  command
      .add_option("--domain", options.domain,
                  "DDS domain of a distributed run (default: one per run)")
      ->check(CLI::Range(0, 232));
  command.add_option("--run-id", options.run_id,
                     "Run id of a distributed run (default: generated)");
  command
      .add_option("--timeout", options.timeout_s, "Seconds a distributed process waits for a peer")
      ->check(CLI::Range(0.1, 86400.0))
      ->capture_default_str();
  command.add_option("--record", options.record,
                     "Record every topic of the distributed run into this SQLite run file");
  command.add_option("--via", options.via,
                     "PROCESS=COMMAND: start world, channel or learner through COMMAND, e.g. "
                     "'world=ssh host2' or 'channel=ip netns exec ns1' (repeatable)");
  command.add_option("--channel-exe", options.channel_exe,
                     "Channel process to run instead of skyroute-channel (any program that "
                     "speaks the topics)");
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
                  "Run every component in this process instead of as DDS processes");
  train
      ->add_option("--jobs", options.jobs,
                   "Worker threads of an in-process run (default: one per core)")
      ->check(CLI::Range(0, 1024));
  addDistributedOptions(*train, options);
  return train;
}

CLI::App* addLaunchCommand(CLI::App& app, TrainOptions& options) {
  CLI::App* launch = app.add_subcommand(
      "launch",
      "Run the experiment as separate DDS processes (world, channel, learner) and "
      "supervise them");
  launch->add_option("scenario", options.scenario, "Scenario YAML file")->required();
  launch
      ->add_option("--algo", options.algorithms,
                   "Comma-separated algorithms: qlearning, sarsa, expected_sarsa, optimal")
      ->capture_default_str();
  launch->add_option("--seeds", options.seeds,
                     "Seeds, e.g. 1-30 or 1,2,5 (default: the scenario's `seeds`)");
  launch->add_option("--out", options.out,
                     "Directory for summary.json, curves.csv, paths.csv and logs/ (created)");
  addDistributedOptions(*launch, options);
  return launch;
}

int drawFigures(const TrainOptions& options, const Scenario& scenario, const Experiment& experiment,
                const std::vector<std::string>& algorithms, const std::vector<std::uint64_t>& seeds,
                std::ostream& out, std::ostream& err) {
  RenderCommandOptions render;
  render.out = options.figures;
  render.quiet = options.quiet;
  return renderRun(runContentsOf(scenario, experiment, algorithms, seeds), render,
                   /*from_file=*/false, out, err);
}

int runTrain(const TrainOptions& options, std::ostream& out, std::ostream& err) {
  if (!options.inproc) return runLaunch(options, out, err);
  try {
    return reportingBadInput(err, [&] {
      Scenario scenario = loadScenario(options.scenario);
      if (options.parallel_envs > 0) scenario.parallel_envs = options.parallel_envs;
      const auto model = makeChannelModel(scenario);
      ExperimentOptions experiment_options;
      experiment_options.algorithms = parseNameList(options.algorithms);
      experiment_options.seeds =
          options.seeds.empty() ? scenario.seeds : parseSeedList(options.seeds);
      const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
      experiment_options.jobs = options.jobs > 0 ? options.jobs : static_cast<int>(cores);
      experiment_options.progress = !options.quiet && isatty(STDERR_FILENO);
      const RadioMap radio = buildRadioMap(scenario, *model);
      const Experiment experiment =
          runExperiment(scenario, radio, model->name(), experiment_options, err);
      auto rows = summarise(experiment, experiment_options.algorithms);
      HandoverCounter handovers(scenario, *model);
      addHandovers(rows, handovers);
      printTable(out, scenario, experiment, rows);
      if (!options.out.empty()) {
        writeOutputs(options.out, scenario, experiment, rows);
        out << "wrote " << options.out << "/summary.json, curves.csv, paths.csv\n";
      }
      if (!options.figures.empty()) {
        return drawFigures(options, scenario, experiment, experiment_options.algorithms,
                           experiment_options.seeds, out, err);
      }
      return 0;
    });
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace skyroute
