// skyroute: the command-line front end. Each subcommand lives in its own file.
#include <iostream>

#include <CLI/CLI.hpp>

#include "apps/channel_command.h"
#include "apps/fleet_command.h"
#include "apps/info_command.h"
#include "apps/mission_commands.h"
#include "apps/process_cli.h"
#include "apps/render_command.h"
#include "apps/replay_command.h"
#include "apps/security_command.h"
#include "apps/sweep_command.h"
#include "apps/train_command.h"
#include "common/allocator.h"
#include "common/error.h"

int main(int argc, char** argv) {
  skyroute::keepFreedMemoryForReuse();
  CLI::App app{
      "skyroute: connectivity-aware path planning for cellular-connected drones (BVLoS).\n"
      "Learns routes that are short and stay in reliable LTE/5G coverage, and compares them\n"
      "with the exact optimum."};
  app.require_subcommand(1);
  skyroute::TrainOptions train_options;
  CLI::App* train = skyroute::addTrainCommand(app, train_options);
  skyroute::TrainOptions launch_options;
  CLI::App* launch = skyroute::addLaunchCommand(app, launch_options);
  skyroute::InfoOptions info_options;
  CLI::App* info = skyroute::addInfoCommand(app, info_options);
  skyroute::ReplayOptions replay_options;
  CLI::App* replay = skyroute::addReplayCommand(app, replay_options);
  skyroute::ChannelCommandOptions channel_options;
  const skyroute::ChannelCommands channel = skyroute::addChannelCommand(app, channel_options);
  skyroute::RenderCommandOptions render_options;
  CLI::App* render = skyroute::addRenderCommand(app, render_options);
  skyroute::ExportOptions export_options;
  CLI::App* export_command = skyroute::addExportCommand(app, export_options);
  skyroute::SweepOptions sweep_options;
  CLI::App* sweep = skyroute::addSweepCommand(app, sweep_options);
  skyroute::EvaluateOptions evaluate_options;
  CLI::App* evaluate = skyroute::addEvaluateCommand(app, evaluate_options);
  skyroute::FleetOptions fleet_options;
  CLI::App* fleet = skyroute::addFleetCommand(app, fleet_options);
  skyroute::SecurityCommandOptions security_options;
  const skyroute::SecurityCommands security = skyroute::addSecurityCommand(app, security_options);
  if (const int status = skyroute::parseCommandLine(app, argc, argv); status >= 0) return status;
  if (train->parsed()) return skyroute::runTrain(train_options, std::cout, std::cerr);
  if (launch->parsed()) return skyroute::runLaunch(launch_options, std::cout, std::cerr);
  if (info->parsed()) return skyroute::runInfo(info_options, std::cout, std::cerr);
  if (replay->parsed()) return skyroute::runReplay(replay_options, std::cout, std::cerr);
  if (channel.fit->parsed()) return skyroute::runChannelFit(channel_options, std::cout, std::cerr);
  if (channel.probe->parsed()) {
    return skyroute::runChannelProbe(channel_options, std::cout, std::cerr);
  }
  if (render->parsed()) return skyroute::runRender(render_options, std::cout, std::cerr);
  if (export_command->parsed()) return skyroute::runExport(export_options, std::cout, std::cerr);
  if (sweep->parsed()) return skyroute::runSweepCommand(sweep_options, std::cout, std::cerr);
  if (security.init->parsed()) {
    return skyroute::runSecurityInit(security_options, std::cout, std::cerr);
  }
  if (evaluate->parsed()) return skyroute::runEvaluate(evaluate_options, std::cout, std::cerr);
  if (fleet->parsed()) return skyroute::runFleetCommand(fleet_options, std::cout, std::cerr);
  return skyroute::kExitBadInput;
}
