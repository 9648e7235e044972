// skyroute-channel: the cellular channel emulator process.
#include <CLI/CLI.hpp>

#include "apps/process_cli.h"
#include "cellular_channel/node/channel_node.h"
#include "cellular_channel/node/fleet_channel_node.h"

int main(int argc, char** argv) {
  CLI::App app{
      "skyroute-channel: publishes the scenario's radio map and answers the link "
      "queries of a distributed run until it is shut down; with --fleet, solves the network a "
      "fleet shares at every sample"};
  skyroute::ProcessOptions options;
  skyroute::addProcessOptions(app, options, false);
  skyroute::addFleetProcessOptions(app, options, false);
  skyroute::addFederationProcessOptions(app, options, false);
  app.add_flag("--answer-every-query", options.answer_every_query,
               "Be asked about every step (link_query / link_report each lockstep tick) "
               "instead of saying that the answers are the radio map's, which the world then "
               "answers itself");
  return skyroute::runProcessMain("skyroute-channel", argc, argv, app, options, [](const auto& o) {
    return o.fleet ? skyroute::FleetChannelNode(o).run() : skyroute::ChannelNode(o).run();
  });
}
