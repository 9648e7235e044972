#include "apps/replay_command.h"

#include <CLI/CLI.hpp>

#include "apps/cli_checks.h"
#include "apps/process_cli.h"

#include "common/error.h"
#include "recorder/playback/resimulation.h"
#include "recorder/sqlite_run_storage.h"

namespace skyroute {

CLI::App* addReplayCommand(CLI::App& app, ReplayOptions& options) {
  CLI::App* replay = app.add_subcommand(
      "replay", "Republish a recorded run on DDS, or resimulate it and check it");
  replay->add_option("run_file", options.run_file, "Run file (SQLite) written by --record")
      ->required();
  replay->add_option("--rate", options.play.rate, "Speed relative to the recording")
      ->check(finiteRange(1e-3, 1e6));
  replay->add_flag("--fast", options.play.fast,
                   "As fast as possible, ignoring the recorded timing");
  replay->add_option("--topics", options.play.topics,
                     "Comma-separated topics to replay (default: all)");
  replay
      ->add_option("--start", options.play.start_s, "Start at this many seconds into the recording")
      ->check(finiteRange(0.0, 1e7));
  replay->add_option("--end", options.play.end_s, "Stop at this many seconds into the recording")
      ->check(finiteRange(0.0, 1e7));
  replay->add_option("--domain", options.play.domain, "DDS domain to publish on")
      ->check(CLI::Range(0, 232));
  addSecurityOption(*replay, options.play.security_dir);
  replay->add_flag("--resimulate", options.resimulate,
                   "Feed the recorded actions into a fresh world and channel and check every "
                   "observation bit for bit (no DDS)");
  return replay;
}

int runReplay(const ReplayOptions& options, std::ostream& out, std::ostream& err) {
  return reportingBadInput(err, [&] {
    const SqliteRunReader reader(options.run_file);
    const RunFileContents run = readRunFile(reader, options.run_file);
    return options.resimulate ? resimulate(run, reader, out, err)
                              : republish(options.play, run, reader, out);
  });
}

}  // namespace skyroute
