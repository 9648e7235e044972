// `skyroute render RUN.db --out DIR` and `skyroute-render [--live]`: the figures and the
// Table II files of a run, from its run file or from a run on the DDS domain as it ends
// (drawn by results/run_figures.h).
#pragma once

#include <iosfwd>
#include <string>

#include "results/run_figures.h"

namespace CLI {
class App;
}

namespace skyroute {

struct RenderCommandOptions {
  std::string run_file;
  RunFigureOptions figures;
  bool live = false;
  int domain = 0;
  std::string run_id;  // live: the run to wait for; empty: the first that appears
  double timeout_s = 600.0;
  std::string security_dir;  // live: DDS Security as the renderer role
};

// Adds the options to `app` (the subcommand or the skyroute-render program).
void addRenderOptions(CLI::App& app, RenderCommandOptions& options, bool with_live);
CLI::App* addRenderCommand(CLI::App& app, RenderCommandOptions& options);

// 0 when every figure was written; 2 for bad input (no such file, no scenario); 1 when
// a live run did not appear or a figure could not be written.
int runRender(const RenderCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace skyroute
