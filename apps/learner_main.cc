// skyroute-learner: the RL learner process (with --learner-index, a federation's learner).
#include <CLI/CLI.hpp>

#include "apps/process_cli.h"
#include "federated/node/federated_learner_node.h"
#include "learner/node/learner_node.h"

int main(int argc, char** argv) {
  CLI::App app{
      "skyroute-learner: trains every learner of a distributed run in lockstep with "
      "the world process and publishes curves, policies and the exact optimum; with "
      "--learner-index, one learner of each federation, exchanging models with "
      "skyroute-aggregator"};
  skyroute::ProcessOptions options;
  skyroute::addProcessOptions(app, options, true);
  skyroute::addFederationProcessOptions(app, options, true);
  return skyroute::runProcessMain(
      "skyroute-learner", argc, argv, app, options, [](const skyroute::ProcessOptions& o) {
        return o.learner_index >= 0 ? skyroute::FederatedLearnerNode(o).run()
                                    : skyroute::LearnerNode(o).run();
      });
}
