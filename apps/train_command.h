// `skyroute train` and `skyroute launch`: load and check a scenario, run the requested
// algorithms for the requested seeds (in this process, or as supervised DDS processes),
// print Table II and write the run's result files and figures. Both are thin: the
// experiment runner, the launcher and the results are the libraries below.
#pragma once

#include <iosfwd>
#include <string>

#include "launcher/launch.h"

namespace CLI {
class App;
}

namespace skyroute {

struct TrainOptions {
  LaunchOptions run;    // scenario, algorithms, seeds, --out and the distributed options
  bool inproc = false;  // everything in this process instead of the DDS processes
  int jobs = 0;         // 0: one per core (in-process runs)
  bool quiet = false;   // no progress line
  std::string figures;  // directory for the figures and tables (empty: none)
};

// Registers the subcommands and their options on `app`.
CLI::App* addTrainCommand(CLI::App& app, TrainOptions& options);
CLI::App* addLaunchCommand(CLI::App& app, TrainOptions& options);

// Return the process exit status: 0, 2 for bad input (nothing written), 1 otherwise
// (130 when interrupted).
int runTrain(const TrainOptions& options, std::ostream& out, std::ostream& err);
int runLaunch(const TrainOptions& options, std::ostream& out, std::ostream& err);

}  // namespace skyroute
