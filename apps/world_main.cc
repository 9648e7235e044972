// skyroute-world: the world simulator process.
#include <CLI/CLI.hpp>

#include "apps/process_cli.h"
#include "sim_world/node/world_node.h"

int main(int argc, char** argv) {
  CLI::App app{
      "skyroute-world: steps the environments of a distributed run in lockstep, "
      "asking the channel process about every cell, until it is shut down"};
  skyroute::ProcessOptions options;
  skyroute::addProcessOptions(app, options, true);
  return skyroute::runProcessMain("skyroute-world", argc, argv, app, options,
                                  [](const auto& o) { return skyroute::WorldNode(o).run(); });
}
