// The UAV's move sets (the paper's Fig. 2): `standard` moves to the 4 edge neighbours,
// `kings` also to the 4 diagonal ones. A diagonal move is sqrt(2) cells long in every
// distance metric (path length, coverage reliability, move cost).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "common/named.h"

namespace skyroute {

enum class ActionSet { kStandard, kKings };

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

inline int actionCount(ActionSet set) {
  return set == ActionSet::kStandard ? 4 : 8;
}

inline constexpr Named<ActionSet> kActionSetNames[] = {{"standard", ActionSet::kStandard},
                                                       {"kings", ActionSet::kKings}};

inline const char* actionSetName(ActionSet set) {
  return nameOf(kActionSetNames, set);
}

}  // namespace skyroute
