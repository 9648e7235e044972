#include "apps/train_command.h"

#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <thread>

#include <CLI/CLI.hpp>

#include "apps/cli_checks.h"
#include "apps/process_cli.h"

#include "common/algorithm_table.h"
#include "common/error.h"
#include "common/file_io.h"
#include "experiment/in_process_run.h"
#include "results/run_report.h"
#include "run_request/run_request.h"

namespace skyroute {
namespace {

std::string algorithmsHelp() {
  std::string names;
  for (const std::string& name : algorithmNames()) names += (names.empty() ? "" : ", ") + name;
  return "Comma-separated algorithms: " + names;
}
constexpr const char* kSeedsHelp = "Seeds, e.g. 1-30 or 1,2,5 (default: the scenario's `seeds`)";

void addRunOptions(CLI::App& command, TrainOptions& options, const char* out_help) {
  command.add_option("scenario", options.run.scenario, "Scenario YAML file")->required();
  command.add_option("--algo", options.run.algorithms, algorithmsHelp())->capture_default_str();
  command.add_option("--seeds", options.run.seeds, kSeedsHelp);
  command.add_option("--out", options.run.out, out_help);
}

void addDistributedOptions(CLI::App& command, TrainOptions& options) {
  LaunchOptions& run = options.run;
  command.add_flag("--quiet", options.quiet, "No progress line");
  command.add_option("--figures", options.figures,
                     "Also draw the run's figures and Table II files into this directory "
                     "(as skyroute render)");
  command
      .add_option("--parallel-envs", run.parallel_envs,
                  "Environments per learner (default: the scenario's parallel_envs)")
      ->check(CLI::Range(1, 4096));
  command
      .add_option("--learners", run.learners,
                  "Train each algorithm and seed as a federation of this many learners "
                  "(default: the scenario's learning.federation.learners); distributed, each "
                  "a skyroute-learner process with skyroute-aggregator combining their models")
      ->check(CLI::Range(1, 1024));
  command
      .add_option("--domain", run.domain, "DDS domain of a distributed run (default: one per run)")
      ->check(CLI::Range(0, 232));
  command.add_option("--run-id", run.run_id, "Run id of a distributed run (default: generated)");
  command.add_option("--timeout", run.timeout_s, "Seconds a distributed process waits for a peer")
      ->check(finiteRange(0.1, 86400.0))
      ->capture_default_str();
  command
      .add_option("--peer-timeout", run.peer_timeout_s,
                  "Seconds a silent process is waited for (a network partition, a stopped "
                  "process) before it is named as lost; the run resumes with the same bits if "
                  "it answers sooner (default: 3 on one host, 10 with --via)")
      ->check(finiteRange(1.0, 3600.0));
  command.add_option("--record", run.record,
                     "Record the distributed run into this SQLite run file (by default every "
                     "topic but the heartbeat and the derived link_report and observation; "
                     "--record-topics / --record-exclude choose)");
  command
      .add_option("--record-topics", run.record_topics,
                  "With --record: only these topics, comma-separated, or 'all' for every one "
                  "(control is always recorded)")
      ->delimiter(',');
  command.add_option("--record-exclude", run.record_exclude,
                     "With --record: not the topics this regular expression finds in their "
                     "names, e.g. 'link_report|observation'");
  addSecurityOption(command, run.security);
  command.add_option("--via", run.via,
                     "PROCESS=COMMAND: start world, channel or learner through COMMAND, e.g. "
                     "'world=ssh host2' or 'channel=ip netns exec ns1' (repeatable); a "
                     "federation's: channel, aggregator, learner (every one) or learner-N");
  command.add_option("--channel-exe", run.channel_exe,
                     "Channel process to run instead of skyroute-channel (any program that "
                     "speaks the topics)");
  command.add_option("--aggregator-exe", run.aggregator_exe,
                     "A federation's aggregator process to run instead of skyroute-aggregator "
                     "(any program that speaks the federation's topics)");
  command.add_flag("--answer-every-query", run.answer_every_query,
                   "The channel process answers every step's link queries (link_query / "
                   "link_report each tick, recorded with --record-topics) instead of the world "
                   "answering them from the radio map the channel says they are: slower, the "
                   "same bits");
  command.add_option("--learner-exe", run.learner_exe,
                     "Learner process to run instead of skyroute-learner, as words, e.g. "
                     "'python3 my_learner.py' (a skyroute.LearnerNode, docs/python.md); --algo "
                     "may then name the learners it serves");
}

// Outputs are checked before any work, so a bad path never costs a training.
void checkOutputs(const TrainOptions& options) {
  if (!options.run.out.empty()) checkOutputDirectory(options.run.out, "--out");
  if (!options.figures.empty()) checkOutputDirectory(options.figures, "--figures");
}

ReportOptions reportOptions(const TrainOptions& options) {
  ReportOptions report;
  report.out = options.run.out;
  report.figures = options.figures;
  report.quiet = options.quiet;
  return report;
}

// Options of the DDS processes mean nothing in one process: refused, not ignored.
void refuseDistributedOnlyOptions(const LaunchOptions& run) {
  const std::pair<const char*, bool> given[] = {{"--security", !run.security.empty()},
                                                {"--record", !run.record.empty()},
                                                {"--via", !run.via.empty()},
                                                {"--channel-exe", !run.channel_exe.empty()},
                                                {"--learner-exe", !run.learner_exe.empty()},
                                                {"--aggregator-exe", !run.aggregator_exe.empty()},
                                                {"--answer-every-query", run.answer_every_query}};
  for (const auto& [name, set] : given) {
    if (set)
      throw UsageError(std::string(name) + " is for the DDS processes of a distributed run; " +
                       "--inproc has none");
  }
}

int runInProcess(const TrainOptions& options, std::ostream& out, std::ostream& err) {
  refuseDistributedOnlyOptions(options.run);
  InProcessSettings settings;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  settings.jobs = options.jobs > 0 ? options.jobs : static_cast<int>(cores);
  settings.progress = !options.quiet && isatty(STDERR_FILENO);
  const InProcessRun run(requestRun(runAsked(options.run)), settings);
  checkOutputs(options);
  run.announce(err, !options.quiet);
  const Experiment experiment = run.run(err);
  const RunRequest& request = run.request();
  return reportExperiment(request.scenario, *request.model, experiment, request.algorithms,
                          request.runSeeds(), reportOptions(options), out, err);
}

int runDistributed(const TrainOptions& options, std::ostream& out, std::ostream& err) {
  LaunchOptions launch_options = options.run;
  launch_options.progress = !options.quiet && isatty(STDERR_FILENO);
  std::optional<Launch> launch;
  if (const int status = reportingBadInput(err, [&] {
        launch.emplace(requestRun(runAsked(launch_options)), launch_options);
        checkOutputs(options);
        return 0;
      }))
    return status;
  try {
    const Experiment experiment = launch->run(err);
    ReportOptions report = reportOptions(options);
    report.notes.push_back("distributed run " + launch->runId() + " on DDS domain " +
                           std::to_string(launch->domain()) + "; process logs in " +
                           launch->logDirectory().string());
    if (!options.run.record.empty())
      report.notes.push_back("recorded the run in " + options.run.record);
    const RunRequest& request = launch->request();
    const int status = reportExperiment(request.scenario, *request.model, experiment,
                                        request.algorithms, request.seeds, report, out, err);
    if (const auto& failure = launch->recordingFailure()) {
      err << "error: the run ended and its results are written, but its recording failed: "
          << *failure << "\n"
          << options.run.record << " holds what was stored until then, marked incomplete\n";
      return status == kExitOk ? kExitStorageFailed : status;
    }
    return status;
  } catch (const RunFailed& e) {
    if (!e.reported()) err << "\nerror: " << e.what() << "\n";
    return e.status();
  } catch (const std::exception& e) {
    err << "\nerror: " << e.what() << "\n";
    return kExitFailed;
  }
}

}  // namespace

CLI::App* addTrainCommand(CLI::App& app, TrainOptions& options) {
  CLI::App* train = app.add_subcommand(
      "train", "Train learners on a scenario and compare them with the exact optimum");
  addRunOptions(*train, options, "Directory for summary.json, curves.csv, paths.csv (created)");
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
  addRunOptions(*launch, options,
                "Directory for summary.json, curves.csv, paths.csv and logs/ (created)");
  addDistributedOptions(*launch, options);
  return launch;
}

int runTrain(const TrainOptions& options, std::ostream& out, std::ostream& err) {
  if (!options.inproc) return runDistributed(options, out, err);
  try {
    return reportingBadInput(err, [&] { return runInProcess(options, out, err); });
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return kExitFailed;
  }
}

int runLaunch(const TrainOptions& options, std::ostream& out, std::ostream& err) {
  return runDistributed(options, out, err);
}

}  // namespace skyroute
