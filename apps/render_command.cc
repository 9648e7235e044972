#include "apps/render_command.h"

#include <unistd.h>

#include <ostream>

#include <CLI/CLI.hpp>

#include "apps/cli_checks.h"
#include "apps/process_cli.h"

#include "common/error.h"
#include "launcher/live_run.h"
#include "recorder/playback/run_file.h"
#include "recorder/sqlite_run_storage.h"

namespace skyroute {

void addRenderOptions(CLI::App& app, RenderCommandOptions& options, bool with_live) {
  app.add_option("run_file", options.run_file, "Run file (SQLite) written by --record");
  app.add_option("--out", options.figures.out, "Directory for the images and tables")
      ->capture_default_str();
  app.add_option("--size", options.figures.figure.width_px, "Width of every image in pixels")
      ->check(CLI::Range(320, 12000))
      ->capture_default_str();
  app.add_option("--scale", options.figures.figure.scale,
                 "Text and line size factor, like a dpi setting (1 = the default look)")
      ->check(finiteRange(0.25, 8.0))
      ->capture_default_str();
  app.add_option("--sample", options.figures.sample_m,
                 "Coverage raster spacing in metres (default: a tenth of a cell)")
      ->check(finiteRange(0.01, 1e6));
  app.add_flag("--quiet", options.figures.quiet, "Print only errors");
  if (!with_live) return;
  app.add_flag("--live", options.live,
               "Subscribe to a running (or replayed) run and draw it when it ends");
  app.add_option("--domain", options.domain, "DDS domain of the live run")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  app.add_option("--run-id", options.run_id, "Live run to wait for (default: the first seen)");
  addSecurityOption(app, options.security_dir);
  app.add_option("--timeout", options.timeout_s,
                 "Seconds to wait for a live run to appear and to end")
      ->check(finiteRange(0.1, 604800.0))
      ->capture_default_str();
}

CLI::App* addRenderCommand(CLI::App& app, RenderCommandOptions& options) {
  CLI::App* render = app.add_subcommand(
      "render",
      "Draw a run's coverage heatmaps (RSRP, RSRQ, SINR), greedy paths and learning curves "
      "as PNG, and Table II as Markdown and CSV");
  addRenderOptions(*render, options, /*with_live=*/true);
  return render;
}

int runRender(const RenderCommandOptions& options, std::ostream& out, std::ostream& err) {
  if (options.live == !options.run_file.empty()) {
    err << "error: give either a run file or --live\n";
    return kExitBadInput;
  }
  if (options.live) {
    RunContents run;
    try {
      run = collectLiveRun(
          {options.domain, options.run_id, options.timeout_s,
           !options.figures.quiet && isatty(STDERR_FILENO) != 0, options.security_dir},
          err);
    } catch (const ConfigError& e) {
      err << "error: the live run's scenario: " << e.what() << "\n";
      return kExitBadInput;
    } catch (const InputError& e) {
      err << "error: " << e.what() << "\n";
      return kExitBadInput;
    } catch (const std::runtime_error& e) {
      err << "error: " << e.what() << "\n";
      return kExitFailed;
    }
    return renderRun(run, options.figures, /*from_file=*/false, out, err);
  }
  RunFileContents run;
  if (const int status = reportingBadInput(err, [&] {
        return run = readRunFile(SqliteRunReader(options.run_file), options.run_file,
                                 /*with_topic_summaries=*/false),
               0;
      })) {
    return status;
  }
  return renderRun(run, options.figures, /*from_file=*/true, out, err);
}

}  // namespace skyroute
