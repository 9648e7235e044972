// A scenario with its radio map and world, built from YAML text, for tests.
#pragma once

#include <string>

#include "cellular_channel/channel_model.h"
#include "sim_world/grid_world.h"

namespace skyroute::test {

struct TestWorld {
  explicit TestWorld(const std::string& yaml, const std::string& name = "test.yaml")
      : scenario(parseScenario(yaml, name)),
        radio(buildRadioMap(scenario, *makeChannelModel(scenario))),
        world(scenario, radio) {}
  Scenario scenario;
  RadioMap radio;  // declared before world, which keeps a reference to it
  GridWorld world;
};

}  // namespace skyroute::test
