#include "apps/sweep_command.h"

#include <unistd.h>

#include <algorithm>
#include <ostream>
#include <thread>

#include <CLI/CLI.hpp>

#include "common/error.h"
#include "common/file_io.h"
#include "experiment/sweep.h"
#include "results/sweep_table.h"
#include "run_request/run_request.h"

namespace skyroute {

CLI::App* addSweepCommand(CLI::App& app, SweepOptions& options) {
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "Run one experiment per value of scenario keys and draw the trade-off front, e.g. "
      "--set rewards.reliable_move=-1:0:0.1");
  sweep->add_option("scenario", options.scenario, "Scenario YAML file")->required();
  sweep
      ->add_option("--set", options.settings,
                   "KEY=A:B:STEP (A, A + STEP, ... B) or KEY=VALUE, a dotted scenario key "
                   "(repeatable: every combination runs)")
      ->required();
  sweep->add_option("--algo", options.algorithms, "Comma-separated algorithms")
      ->capture_default_str();
  sweep->add_option("--seeds", options.seeds, "Seeds, e.g. 1-10 (default: the scenario's `seeds`)");
  sweep->add_option("--out", options.out, "Directory for sweep.csv, sweep.md, welch.csv, front.png")
      ->required();
  sweep->add_option("--jobs", options.jobs, "Worker threads (default: one per core)")
      ->check(CLI::Range(0, 1024));
  sweep->add_flag("--quiet", options.quiet, "Print only the table and the files written");
  return sweep;
}

namespace {

int sweep(const SweepOptions& options, std::ostream& out, std::ostream& err) {
  std::vector<SweepAxis> axes;
  std::vector<std::string> keys;
  for (const std::string& setting : options.settings) {
    axes.push_back(parseSweepAxis(setting));
    keys.push_back(axes.back().key);
  }
  // The scenario as the file gives it: the names, the seeds (when --seeds is not given)
  // and the learners' needs are checked before the first point runs.
  const RunRequest base = requestRun(RunAsked{options.scenario, options.algorithms, options.seeds});
  checkOutputDirectory(options.out, "--out");
  InProcessSettings settings;
  settings.jobs = options.jobs > 0
                      ? options.jobs
                      : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  settings.progress = !options.quiet && isatty(STDERR_FILENO);
  std::ostream null_stream(nullptr);
  const std::vector<SweepPoint> points =
      runSweep(base, axes, settings, options.quiet ? null_stream : err);
  std::vector<SweepPointTable> tables;
  for (const SweepPoint& p : points) tables.push_back({p.values, &p.table});
  const SweepTable table = sweepTable(keys, tables);
  const std::string name = points.empty() ? options.scenario : points.front().scenario.name;
  out << sweepMarkdown(table, name);
  try {
    for (const std::string& file : writeSweepFiles(options.out, table, name))
      out << "wrote " << file << "\n";
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return kExitFailed;
  }
  return kExitOk;
}

}  // namespace

int runSweepCommand(const SweepOptions& options, std::ostream& out, std::ostream& err) {
  return reportingBadInput(err, [&] { return sweep(options, out, err); });
}

}  // namespace skyroute
