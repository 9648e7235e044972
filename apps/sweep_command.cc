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
  const std::vector<SweepAxis> axes = parseSweepAxes(options.settings);
  std::vector<std::string> keys;
  for (const SweepAxis& axis : axes) keys.push_back(axis.key);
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
  const auto tableOf = [&](const std::vector<SweepPoint>& points, std::size_t planned) {
    std::vector<SweepPointTable> tables;
    for (const SweepPoint& p : points) tables.push_back({p.values, &p.table});
    SweepTable table = sweepTable(keys, tables);
    table.planned_points = planned;
    return table;
  };
  const std::string name = base.scenario.name;
  std::vector<std::string> written;
  try {
    // Each finished point rewrites the files, so Ctrl-C, SIGTERM or a crash keeps every
    // point before it (sweep.md says how many of how many).
    runSweep(base, axes, settings, options.quiet ? null_stream : err,
             [&](const std::vector<SweepPoint>& points, std::size_t planned) {
               const SweepTable table = tableOf(points, planned);
               written = writeSweepFiles(options.out, table, name);
               if (points.size() == planned) out << sweepMarkdown(table, name);
             });
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return kExitFailed;
  }
  for (const std::string& file : written) out << "wrote " << file << "\n";
  return kExitOk;
}

}  // namespace

int runSweepCommand(const SweepOptions& options, std::ostream& out, std::ostream& err) {
  return reportingBadInput(err, [&] { return sweep(options, out, err); });
}

}  // namespace skyroute
