// The moves of a world reversed: for each state, the (state, action) pairs whose move
// leads to it, in compressed rows (index[s] .. index[s + 1]), in the order of the states
// and then the actions they come from. Backward searches from the destination
// (planner/shortest_path.h, planner/resumable_values.h) walk them.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "sim_world/grid_world.h"

namespace skyroute {

struct ReversedMoves {
  std::vector<int> index;
  std::vector<std::pair<int, int>> from;
};

// The valid moves of the states `from_state(s)` admits whose transition `move(t)` admits.
template <class World, class FromState, class Move>
ReversedMoves reverseMoves(const World& world, FromState&& from_state, Move&& move) {
  const int states = world.stateCount(), actions = world.actionCount();
  ReversedMoves r;
  r.index.assign(static_cast<std::size_t>(states) + 1, 0);
  const auto counted = [&](int s, int a) {
    const Transition& t = world.transition(s, a);
    return !t.invalid && move(t);
  };
  for (int s = 0; s < states; ++s) {
    if (!from_state(s)) continue;
    for (int a = 0; a < actions; ++a)
      if (counted(s, a)) ++r.index[static_cast<std::size_t>(world.transition(s, a).next) + 1];
  }
  for (int s = 0; s < states; ++s)
    r.index[static_cast<std::size_t>(s) + 1] += r.index[static_cast<std::size_t>(s)];
  r.from.resize(static_cast<std::size_t>(r.index.back()));
  std::vector<int> fill(r.index.begin(), r.index.end() - 1);
  for (int s = 0; s < states; ++s) {
    if (!from_state(s)) continue;
    for (int a = 0; a < actions; ++a) {
      if (!counted(s, a)) continue;
      const int next = world.transition(s, a).next;
      r.from[static_cast<std::size_t>(fill[static_cast<std::size_t>(next)]++)] = {s, a};
    }
  }
  return r;
}

}  // namespace skyroute
