// The command-line options every skyroute process shares, and how its main reports a
// bad scenario (exit 2, the same message as `skyroute train`).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "common/scenario.h"

namespace CLI {
class App;
}

namespace skyroute {

struct ProcessOptions {
  std::string scenario_file;
  std::string run_id = "run";
  int domain = 0;
  std::string qos_file;  // empty: qosFilePath()
  std::string algorithms = "qlearning,sarsa,optimal";
  std::string seeds;             // empty: the scenario's
  double timeout_s = 30.0;       // longest wait for a peer before giving up
  int parallel_envs = 0;         // 0: the scenario's
  bool expect_recorder = false;  // lockstep writers wait for the recorder's readers too

  int lockstepReaders() const { return expect_recorder ? 2 : 1; }

  std::chrono::milliseconds timeout() const {
    return std::chrono::milliseconds(static_cast<long long>(timeout_s * 1000.0));
  }
};

// Adds the shared options; `with_learners` adds --algo and --seeds.
void addProcessOptions(CLI::App& app, ProcessOptions& options, bool with_learners);

// The resolved run: scenario, algorithms, seeds. Throws ConfigError / UsageError.
struct RunSpec {
  Scenario scenario;
  std::vector<std::string> algorithms;
  std::vector<std::uint64_t> seeds;
};
RunSpec resolveRun(const ProcessOptions& options);

// Runs `body` with the errors of bad input mapped to exit status 2 and a one-line
// message; any other exception is exit 1.
int runProcessMain(const std::string& process, int argc, char** argv, CLI::App& app,
                   int (*body)(const ProcessOptions&), ProcessOptions& options);

}  // namespace skyroute
