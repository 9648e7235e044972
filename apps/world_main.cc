// skyroute-world: the world simulator process.
#include <CLI/CLI.hpp>

#include "apps/process_cli.h"
#include "common/error.h"
#include "sim_world/node/fleet_world_node.h"
#include "sim_world/node/world_node.h"

int main(int argc, char** argv) {
  CLI::App app{
      "skyroute-world: steps the environments of a distributed run in lockstep, "
      "asking the channel process about every cell, until it is shut down; with --fleet, "
      "flies its share of a fleet's plan"};
  skyroute::ProcessOptions options;
  skyroute::addProcessOptions(app, options, true);
  skyroute::addFleetProcessOptions(app, options, true);
  return skyroute::runProcessMain("skyroute-world", argc, argv, app, options, [](const auto& o) {
    if (o.world_index >= o.worlds) throw skyroute::UsageError("--world-index: below --worlds");
    return o.fleet ? skyroute::FleetWorldNode(o).run() : skyroute::WorldNode(o).run();
  });
}
