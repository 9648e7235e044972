// A scenario placed on the earth and a route over it, shared by the mission tests.
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cellular_channel/channel_model.h"
#include "common/scenario.h"
#include "mission/mission_document.h"

namespace skyroute::test {

inline Scenario towerListScenario() {
  return loadScenario(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/tower_list.yaml");
}

// From the take-off cell [0, 1]: 3 cells north-east (into site 61001's zone), 4 east
// (out of it), 2 north, 5 east.
inline std::vector<Cell> handRoute() {
  std::vector<Cell> path = {{0, 1}};
  const auto go = [&](int dx, int dy, int n) {
    for (int i = 0; i < n; ++i) path.push_back({path.back().x + dx, path.back().y + dy});
  };
  go(1, 1, 3), go(1, 0, 4), go(0, 1, 2), go(1, 0, 5);
  return path;
}

inline MissionDocument handMission(MissionOptions options = {}) {
  const Scenario s = towerListScenario();
  const auto model = makeChannelModel(s);
  return missionDocument(s, *model, handRoute(),
                         {"qlearning", "3", "the seed's greedy path", "empirical"}, options);
}

inline std::string commandOutput(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string output;
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof buffer, pipe.get())) output += buffer;
  return output;
}

}  // namespace skyroute::test
