// skyroute-learner: the RL learner process.
#include <CLI/CLI.hpp>

#include "apps/process_cli.h"
#include "learner/node/learner_node.h"

int main(int argc, char** argv) {
  CLI::App app{
      "skyroute-learner: trains every learner of a distributed run in lockstep with "
      "the world process and publishes curves, policies and the exact optimum"};
  skyroute::ProcessOptions options;
  skyroute::addProcessOptions(app, options, true);
  return skyroute::runProcessMain("skyroute-learner", argc, argv, app, options,
                                  [](const auto& o) { return skyroute::LearnerNode(o).run(); });
}
