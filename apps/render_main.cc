// skyroute-render: draws a run's figures from its run file, or with --live from the run
// on a DDS domain when it ends. The same as `skyroute render`.
#include <iostream>

#include <CLI/CLI.hpp>

#include "apps/process_cli.h"
#include "apps/render_command.h"
#include "common/allocator.h"
#include "transport/process_support.h"

int main(int argc, char** argv) {
  skyroute::keepFreedMemoryForReuse();
  CLI::App app{
      "skyroute-render: draws a run's coverage heatmaps, greedy paths and learning curves as "
      "PNG (headless) and Table II as Markdown and CSV, from a run file or, with --live, from a "
      "running or replayed run when it ends"};
  skyroute::RenderCommandOptions options;
  skyroute::addRenderOptions(app, options, /*with_live=*/true);
  if (const int status = skyroute::parseCommandLine(app, argc, argv); status >= 0) return status;
  skyroute::installStopSignals();
  return skyroute::runRender(options, std::cout, std::cerr);
}
