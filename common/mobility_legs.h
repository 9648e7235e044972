// The legs of the (cell, serving cell) MDP, for rewards.handover and rewards.rlf.
//
// A move's handovers and link failures depend on the UE's state as it begins, far more
// than a cell (filters, timers, counters). The MDP keeps of it the serving cell: an
// entry is a (world state, serving site) pair reachable from the take-off, and each
// move from it is flown as its own leg (cellular_channel/handover.h's LegFlier) from
// that serving cell with filters and timers fresh, giving the move's completed
// handovers, its link failures (radio link and handover failures) and the serving cell
// it ends with (a handover still executing at the leg's end counts, and its target
// serves next; a re-establishment under way ends at the strongest cell), hence the next
// entry. A climb or descent flies no horizontal distance and keeps the serving cell.
//
// The channel builds it (cellular_channel/mobility_legs.h), the radio map carries it
// (also in the distributed run's RadioMap message), the world pays from it and the exact
// planner plans on its entries, so both see one MDP. Plain data; entries in the order a
// breadth-first search from the take-off finds them, the take-off's entry first.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/scenario.h"

namespace skyroute {

struct MobilityLegs {
  int actions = 0;
  std::vector<int> state;    // per entry: the world state
  std::vector<int> serving;  // per entry: the site serving as its legs begin
  // Per entry x action: the entry the move leads to (itself for a refused move; an
  // entry over the destination is terminal and has no legs of its own, all zero).
  std::vector<int> next;
  std::vector<std::uint8_t> handovers;  // per entry x action: completed handovers
  std::vector<std::uint8_t> failures;   // per entry x action: radio link + handover failures

  bool empty() const { return state.empty(); }
  int entryCount() const { return static_cast<int>(state.size()); }
  std::size_t leg(int entry, int action) const {
    return static_cast<std::size_t>(entry) * static_cast<std::size_t>(actions) +
           static_cast<std::size_t>(action);
  }
  // rewards.handover and rewards.rlf for the leg.
  double reward(const RewardTable& rewards, int entry, int action) const {
    const std::size_t k = leg(entry, action);
    return rewards.handover * handovers[k] + rewards.rlf * failures[k];
  }
};

}  // namespace skyroute
