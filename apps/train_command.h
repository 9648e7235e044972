// `skyroute train`: load and check a scenario, train the requested algorithms for the
// requested seeds, print Table II and write the run's result files.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace skyroute {

struct TrainOptions {
  std::string scenario;  // path of the scenario YAML
  std::string algorithms = "qlearning,sarsa,optimal";
  std::string seeds;    // empty: the scenario's `seeds`
  std::string out;      // empty: print only
  bool inproc = false;  // everything in this process instead of the DDS processes
  int jobs = 0;         // 0: one per core (in-process runs)
  bool quiet = false;   // no progress line
  // Distributed runs (launch, or train without --inproc):
  int parallel_envs = 0;    // 0: the scenario's
  int domain = -1;          // -1: chosen per run from the launcher's pid
  std::string run_id;       // empty: chosen per run
  double timeout_s = 30.0;  // longest wait for a peer
  std::string channel_exe;  // empty: skyroute-channel beside this binary
  // "world=ssh host2" / "channel=ip netns exec ns1": run that process through the
  // command (on another host, in another namespace); the binary path stays the same.
  std::vector<std::string> via;
  std::string record;   // run file to record every topic into (empty: no recording)
  std::string figures;  // directory for the figures and tables (empty: none)
};

// Registers the subcommands and their options on `app`.
CLI::App* addTrainCommand(CLI::App& app, TrainOptions& options);
CLI::App* addLaunchCommand(CLI::App& app, TrainOptions& options);

// Return the process exit status: 0, 2 for bad input (nothing written), 1 otherwise
// (130 when interrupted).
int runTrain(const TrainOptions& options, std::ostream& out, std::ostream& err);
int runLaunch(const TrainOptions& options, std::ostream& out, std::ostream& err);

struct Experiment;
struct Scenario;
// --figures: draws `experiment` as `skyroute render` would draw its run file.
int drawFigures(const TrainOptions& options, const Scenario& scenario, const Experiment& experiment,
                const std::vector<std::string>& algorithms, const std::vector<std::uint64_t>& seeds,
                std::ostream& out, std::ostream& err);

}  // namespace skyroute
