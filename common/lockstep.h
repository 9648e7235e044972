// The messages of the lockstep step protocol as plain data:
//
//   learner --ActionBatch--> world --LinkQuery--> channel --LinkReport--> world
//   world --ObservationBatch--> learner
//
// One message carries a whole batch: slot i is one environment of one learner (every
// algorithm x seed x parallel env of a run), so the transport cost is paid once per
// batch. The components produce and consume these; the DDS processes only carry them,
// and the in-process runner passes them by hand, so both give the same bits.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/radio_map.h"
#include "common/run_result.h"

namespace skyroute {

// Who flies in which slot: learners in algorithm-major order, seeds in the order given,
// `parallel_envs` environments each, so slot = learner * parallel_envs + env. The exact
// planner ("optimal") is not a learner and has no slot.
struct LearnerSlot {
  std::string algorithm;
  std::uint64_t seed = 0;
};
// An episode a learner finished, as the learner process reports it on episode_stats.
struct FinishedEpisode {
  LearnerSlot learner;
  EpisodeRecord record;
};
std::vector<LearnerSlot> learnerSlots(const std::vector<std::string>& algorithms,
                                      const std::vector<std::uint64_t>& seeds);
// The seed every slot's world resets with.
std::vector<std::uint64_t> slotSeeds(const std::vector<LearnerSlot>& learners, int parallel_envs);

// Special actions of a slot: start a new episode, or nothing left to do.
inline constexpr std::int32_t kActionReset = -1;
inline constexpr std::int32_t kActionIdle = -2;

struct ActionBatch {
  std::uint32_t tick = 0;
  std::vector<std::int32_t> actions;  // per slot: a move index, kActionReset or kActionIdle
};

struct LinkQuery {
  std::uint32_t tick = 0;
  std::vector<std::int32_t> cells;  // per slot: the cell to report on, -1 for an idle slot
};

struct LinkReport {
  std::uint32_t tick = 0;
  std::int32_t neighbours = 0;             // links per slot
  std::vector<std::int32_t> serving_site;  // per slot
  std::vector<std::uint8_t> reliable;      // per slot, 0 or 1
  std::vector<LinkMeasurement> links;      // slots * neighbours
  // Per slot, P(the C2 link is out) (RadioMap::outage_probability); empty without
  // rewards.outage_per_s.
  std::vector<double> outage_probability;

  CellLink cellLink(std::size_t slot) const {
    return {serving_site[slot], reliable[slot] != 0,
            links.data() + slot * static_cast<std::size_t>(neighbours), neighbours,
            outage_probability.empty() ? 0.0 : outage_probability[slot]};
  }
};

// Per-slot flags of an observation.
enum ObservationFlag : std::uint8_t {
  kTerminated = 1,
  kTruncated = 2,
  kInvalidMove = 4,
  kReliable = 8,
  kIdle = 16,
  kAfterReset = 32,  // the first observation of an episode (no reward)
};

struct ObservationBatch {
  std::uint32_t tick = 0;
  std::int32_t neighbours = 0;
  std::vector<std::int32_t> cell;
  std::vector<std::int32_t> heading;
  std::vector<double> speed_mps;
  std::vector<double> reward;
  std::vector<double> length_m;           // flown by this step
  std::vector<double> reliable_length_m;  // of which in the reliable zone
  std::vector<std::uint8_t> flags;        // ObservationFlag bits
  std::vector<std::int32_t> serving_site;
  std::vector<LinkMeasurement> links;  // slots * neighbours

  std::size_t size() const { return cell.size(); }
  void resize(std::size_t slots, int link_count) {
    neighbours = link_count;
    cell.assign(slots, -1);
    heading.assign(slots, -1);
    speed_mps.assign(slots, 0.0);
    reward.assign(slots, 0.0);
    length_m.assign(slots, 0.0);
    reliable_length_m.assign(slots, 0.0);
    flags.assign(slots, 0);
    serving_site.assign(slots, -1);
    links.assign(slots * static_cast<std::size_t>(link_count), LinkMeasurement{});
  }
};

}  // namespace skyroute
