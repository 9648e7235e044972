// skyroute-aggregator: federated training's aggregator process.
#include <CLI/CLI.hpp>

#include "apps/process_cli.h"
#include "federated/node/aggregator_node.h"

int main(int argc, char** argv) {
  CLI::App app{
      "skyroute-aggregator: combines the updates of a federation's learner processes each "
      "round by the scenario's learning.federation.rule and publishes the fleet model they "
      "take up; ends the run once every learner has finished"};
  skyroute::ProcessOptions options;
  skyroute::addProcessOptions(app, options, true);
  skyroute::addFederationProcessOptions(app, options, false);
  return skyroute::runProcessMain(
      "skyroute-aggregator", argc, argv, app, options,
      [](const skyroute::ProcessOptions& o) { return skyroute::AggregatorNode(o).run(); });
}
