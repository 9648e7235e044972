// Small hand-built scenarios shared by the tests, as YAML text, so every expected value
// can be worked out by hand.
#pragma once

#include <string>

#include "common/scenario.h"

namespace skyroute::test {

// 5 x 3 cells of 100 m; the site's 100 m zone covers (2, 2), (1, 2), (3, 2), (2, 1).
// From (0, 1) to (4, 1) the only 4-step path is straight, through reliable (2, 1):
// -1 - 0.3 - 1 + 10 = 7.7, better than any longer path.
inline const char* const kCorridorYaml = R"(name: corridor
area: {width_m: 500, height_m: 300, cell_size_m: 100}
sites: [{name: A, x_m: 250, y_m: 250}]
start: [0, 1]
goal: [4, 1]
channel: {reliable_zone: {max_distance_m: 100}}
episode: {max_steps: 200}
learning:
  alpha: 0.5
  episodes: 400
  epsilon: {start: 1.0, end: 0.01, schedule: exponential, decay_episodes: 300}
)";

// 4 x 3 cells of 250 m, one site in cell (0, 0); start (0, 0), goal (3, 2).
inline const char* const kTinyYaml = R"(name: tiny
area:
  width_m: 1000
  height_m: 750
  cell_size_m: 250
sites:
  - {name: A, x_m: 125, y_m: 125}
start: [0, 0]
goal: [3, 2]
)";

inline Scenario tinyScenario(const std::string& extra = "") {
  return parseScenario(std::string(kTinyYaml) + extra, "tiny.yaml");
}

}  // namespace skyroute::test

namespace skyroute::test {

// 3 x 3 cells of 100 m; site A at the centre of (0, 0) with a 100 m reliable zone, so
// (0, 0), (1, 0), (0, 1) are reliable (centres 0, 100, 100 m away) and (1, 1) is not
// (141 m). (1, 1) is a no-fly cell. Start (0, 0), goal (2, 2).
inline const char* const kHandYaml = R"(name: hand
area: {width_m: 300, height_m: 300, cell_size_m: 100}
sites: [{name: A, x_m: 50, y_m: 50}]
start: [0, 0]
goal: [2, 2]
channel: {reliable_zone: {max_distance_m: 100}}
)";

inline Scenario handScenario(const std::string& extra = "") {
  return parseScenario(std::string(kHandYaml) + extra, "hand.yaml");
}

}  // namespace skyroute::test
