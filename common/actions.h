// The UAV's move sets (the paper's Fig. 2): `standard` moves to the 4 edge neighbours,
// `kings` also to the 4 diagonal ones. A diagonal move is sqrt(2) cells long in every
// distance metric (path length, coverage reliability, move cost). `standard_3d` and
// `kings_3d` add a climb and a descent to the next altitude layer (flight.altitudes_m),
// after the planar moves, so a planar policy's action i is the same move in both.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "common/named.h"

namespace skyroute {

enum class ActionSet { kStandard, kKings, kStandard3d, kKings3d };

struct Move {
  int dx;
  int dy;
  double length_cells;  // 1 or sqrt(2)
  const char* name;
};

inline constexpr double kSqrt2 = 1.4142135623730950488;

// Order is part of the contract: action i of a Q-table is kMoves[i]. The first four
// are the standard set, so a standard policy reads the same under both sets.
inline constexpr std::array<Move, 8> kMoves = {{
    {1, 0, 1.0, "E"},
    {0, 1, 1.0, "N"},
    {-1, 0, 1.0, "W"},
    {0, -1, 1.0, "S"},
    {1, 1, kSqrt2, "NE"},
    {-1, 1, kSqrt2, "NW"},
    {-1, -1, kSqrt2, "SW"},
    {1, -1, kSqrt2, "SE"},
}};

inline int planarMoveCount(ActionSet set) {
  return set == ActionSet::kStandard || set == ActionSet::kStandard3d ? 4 : 8;
}
inline bool changesAltitude(ActionSet set) {
  return set == ActionSet::kStandard3d || set == ActionSet::kKings3d;
}
inline int actionCount(ActionSet set) {
  return planarMoveCount(set) + (changesAltitude(set) ? 2 : 0);
}
// The vertical moves of a 3-D set: action planarMoveCount (climb one layer), + 1 (descend).
enum class Vertical { kNone = 0, kClimb = 1, kDescend = -1 };
inline Vertical verticalMove(ActionSet set, int action) {
  const int planar = planarMoveCount(set);
  if (!changesAltitude(set) || action < planar) return Vertical::kNone;
  return action == planar ? Vertical::kClimb : Vertical::kDescend;
}
// A short name of any action: "E" ... "SE", "UP", "DOWN".
inline const char* actionName(ActionSet set, int action) {
  switch (verticalMove(set, action)) {
    case Vertical::kClimb:
      return "UP";
    case Vertical::kDescend:
      return "DOWN";
    case Vertical::kNone:
      break;
  }
  return kMoves[static_cast<std::size_t>(action)].name;
}

inline constexpr Named<ActionSet> kActionSetNames[] = {{"standard", ActionSet::kStandard},
                                                       {"kings", ActionSet::kKings},
                                                       {"standard_3d", ActionSet::kStandard3d},
                                                       {"kings_3d", ActionSet::kKings3d}};

inline const char* actionSetName(ActionSet set) {
  return nameOf(kActionSetNames, set);
}

}  // namespace skyroute
