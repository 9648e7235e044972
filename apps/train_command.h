// `skyroute train`: load and check a scenario, train the requested algorithms for the
// requested seeds, print Table II and write the run's result files.
#pragma once

#include <iosfwd>
#include <string>

namespace CLI {
class App;
}

namespace skyroute {

struct TrainOptions {
  std::string scenario;  // path of the scenario YAML
  std::string algorithms = "qlearning,sarsa,optimal";
  std::string seeds;    // empty: the scenario's `seeds`
  std::string out;      // empty: print only
  bool inproc = false;  // one process (the only mode until DDS)
  int jobs = 0;         // 0: one per core
  bool quiet = false;   // no progress line
};

// Registers the subcommand and its options on `app`.
CLI::App* addTrainCommand(CLI::App& app, TrainOptions& options);

// Returns the process exit status: 0, 2 for bad input (nothing written), 1 otherwise.
int runTrain(const TrainOptions& options, std::ostream& out, std::ostream& err);

}  // namespace skyroute
