// The command line every skyroute DDS process shares (skyroute-world, -channel,
// -learner), and its main: bad input is one line and exit 2, as in `skyroute train`.
#pragma once

#include <functional>
#include <string>

#include "transport/process_options.h"

namespace CLI {
class App;
}

namespace skyroute {

// Adds the shared options; `with_learners` adds --algo, --seeds and --parallel-envs.
void addProcessOptions(CLI::App& app, ProcessOptions& options, bool with_learners);
// --fleet and --worlds (and, for a world process, --world-index): a fleet flown by
// processes (docs/fleet.md, "Distributed"), as `skyroute fleet --worlds` starts them.
void addFleetProcessOptions(CLI::App& app, ProcessOptions& options, bool world);

// --learners K (and, for a learner process, --learner-index): federated training's
// processes, as `launch --learners K` starts them (README, "Learning as a federation").
void addFederationProcessOptions(CLI::App& app, ProcessOptions& options, bool learner);

// --security DIR: the deployment of `skyroute security init` whose role folder the
// process presents (DDS Security on); every DDS command takes it.
void addSecurityOption(CLI::App& app, std::string& directory);
// --peer-timeout SECONDS of a process that launch starts (its DDS lease).
void addPeerTimeoutOption(CLI::App& app, double& seconds);

// Parses the command line, then runs `body` with signals handled and the process tied
// to its parent; bad input becomes exit status 2 with one line, any other failure 1.
int runProcessMain(const std::string& process, int argc, char** argv, CLI::App& app,
                   ProcessOptions& options, const std::function<int(const ProcessOptions&)>& body);

// Parses `app`'s command line: -1 to go on, else the status to exit with (0 for --help).
int parseCommandLine(CLI::App& app, int argc, char** argv);

}  // namespace skyroute
