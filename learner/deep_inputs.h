// What the deep learners (DQN, PPO) see of an observation: a fixed-length vector of
// floats, each about in [-1, 1], in this order:
//   x, y, layer           the UAV's cell, 2 (i + 0.5) / n - 1 (layer 0 with one layer)
//   sin, cos(2^k pi x)    k = 0..3, and the same of y: a multi-frequency position
//                         code (Mildenhall et al. 2020's, as NeRF), so a small network
//                         can tell cells apart on a large map
//   dx, dy                the destination's offset in cells, over the map's longer side:
//                         the observation's own (Observation::goal), so one network
//                         can fly missions to many destinations
//   reliable              +1 in the reliable zone, -1 outside
//   per neighbour k       (rsrp + 100) / 40 and (rsrq + 12) / 7.5 of the k-th nearest
//                         site's link, the reporting floors (-140 dBm, -19.5 dB) where
//                         there is none, for channel.neighbours sites
//   heading (one-hot)     with learning.state: cell_heading, actions + 1 entries
// The learner keeps the links last seen in every world state (its radio map of what
// it measured): stateValues() evaluates the network on those, and on the floors where
// the UAV has never been.
#pragma once

#include <cstdint>
#include <vector>

#include "common/scenario.h"
#include "sim_world/grid_world.h"

namespace skyroute {

// What the deep learners divide rewards by, so their targets are about in [-1, 1]: the
// largest magnitude of the reward table's goal, move, reliable_move and invalid (1 when
// all are 0).
double deepRewardScale(const RewardTable& rewards);

class DeepInputs {
 public:
  DeepInputs(const Scenario& scenario, int world_states, int actions);

  int size() const { return size_; }
  int worldStates() const { return world_states_; }
  // Writes size() floats of `o` to `out`.
  void encode(const Observation& o, float* out) const;
  // The range of every input, size() floats each: an observation space's bounds. RSRP
  // and RSRQ have their reporting floors below and no bound above.
  void bounds(float* low, float* high) const;
  // Keeps the reliable flag and links of `o` for its world state (a measurement flown).
  void remember(const Observation& o);
  // Of world state `state` (layer * cells + cell) with the links last seen there, no
  // heading, and the scenario's destination.
  void encodeState(int state, float* out) const;
  std::uint64_t memoryBytes() const { return seen_.size() * sizeof(float); }

 private:
  static constexpr int kFrequencies = 4;
  int positionFeatures() const { return 3 + 4 * kFrequencies + 2; }
  void encodePosition(Cell c, Cell goal, float* out) const;
  void encodeRadio(const Observation& o, float* radio) const;
  void encodeUnseenRadio(float* radio) const;  // not reliable, every link at the floors

  Grid grid_;
  int layers_;
  Cell goal_;
  int neighbours_;
  int world_states_;
  int headings_;  // 0 without headings, else actions + 1
  int size_;
  // Per world state: reliable and the links, 1 + 2 neighbours floats; empty until the
  // first encode, so a learner that never flies holds none.
  std::vector<float> seen_;
};

}  // namespace skyroute
