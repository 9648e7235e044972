// Missions drawn at random over a scenario's map, from a seeded stream: a fleet's
// `fleet.generate` block (common/fleet_reader.cc), and the training and held-out missions
// of learners that fly many (federated/generalisation.h). A mission joins free cells (not
// no-fly), its destination reachable over the map and at least `min_trip_m` from its
// take-off; each take-off at least `separation_m` from the missions' others (they depart
// together); no take-off or destination on a cell of `avoid` (missions drawn apart from
// others).
#pragma once

#include <string>
#include <vector>

#include "common/fleet_spec.h"
#include "common/rng.h"
#include "common/scenario.h"

namespace skyroute {

struct MissionDraw {
  int count = 8;
  double min_trip_m = 0.0;
  double separation_m = 0.0;
  std::vector<Cell> avoid;      // by column and row
  std::string id_prefix = "U";  // ids prefix1, prefix2, ...
};

// Whether cell c (its column and row) is one of the scenario's no-fly cells.
bool isNoFlyCell(const Scenario& s, Cell c);

// Up to draw.count missions, in the scenario's start layer; fewer when 1,000 tries a
// mission did not place them all (the caller says so). Two calls with streams in the same
// state give the same missions.
std::vector<Mission> drawMissions(const Scenario& s, const MissionDraw& draw, Rng& rng);

// Every take-off and destination cell of `missions`: what missions drawn apart avoid.
std::vector<Cell> missionCells(const std::vector<Mission>& missions);

}  // namespace skyroute
