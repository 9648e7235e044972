// A fleet scenario of scenarios/ with its channel's radio map and shared-network map,
// for the tests of the fleet's planners and learners.
#pragma once

#include <memory>
#include <string>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/shared_network.h"

namespace skyroute::test {

struct FleetScenario {
  explicit FleetScenario(const std::string& name)  // "challita_fleet": its .yaml in scenarios/
      : scenario(loadScenario(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/" + name + ".yaml")),
        model(makeChannelModel(scenario)),
        radio(buildRadioMap(scenario, *model)),
        network(buildNetworkMap(scenario, *model)) {}
  Scenario scenario;
  std::unique_ptr<ChannelModel> model;
  RadioMap radio;
  NetworkMap network;
};

}  // namespace skyroute::test
