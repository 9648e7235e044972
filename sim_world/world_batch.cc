#include "sim_world/world_batch.h"

#include <stdexcept>
#include <string>

namespace skyroute {

WorldBatch::WorldBatch(const GridWorld& prototype, std::vector<std::uint64_t> seeds)
    : worlds_(seeds.size(), prototype), seeds_(std::move(seeds)) {}

LinkQuery WorldBatch::begin(const ActionBatch& batch) {
  if (batch.actions.size() != worlds_.size()) {
    throw std::invalid_argument("action batch of " + std::to_string(batch.actions.size()) +
                                " slots, expected " + std::to_string(worlds_.size()));
  }
  // Check the whole batch before touching any world, so a refused batch changes nothing.
  for (std::size_t i = 0; i < worlds_.size(); ++i) {
    const std::int32_t a = batch.actions[i];
    const GridWorld& w = worlds_[i];
    if (a == kActionIdle || a == kActionReset) continue;
    const bool outside = a < 0 || a >= w.actionCount();
    if (outside || w.done()) {
      throw std::invalid_argument(
          "slot " + std::to_string(i) + ": action " + std::to_string(a) +
          (outside ? " is outside the action set" : " before a reset (the episode is over)"));
    }
  }
  LinkQuery query;
  query.tick = tick_ = batch.tick;
  query.cells.resize(worlds_.size());
  for (std::size_t i = 0; i < worlds_.size(); ++i) {
    const std::int32_t a = batch.actions[i];
    GridWorld& w = worlds_[i];
    query.cells[i] = a == kActionIdle    ? -1
                     : a == kActionReset ? w.beginReset(seeds_[i])
                                         : w.propose(a);
  }
  pending_ = batch.actions;
  return query;
}

ObservationBatch WorldBatch::finish(const LinkReport& report) {
  if (report.serving_site.size() != worlds_.size() || report.tick != tick_) {
    throw std::invalid_argument("link report does not answer the pending query");
  }
  ObservationBatch out;
  out.tick = tick_;
  out.resize(worlds_.size(), report.neighbours);
  for (std::size_t i = 0; i < worlds_.size(); ++i) {
    const std::int32_t a = pending_[i];
    if (a == kActionIdle) {
      out.flags[i] = kIdle;
      continue;
    }
    const CellLink link = report.cellLink(i);
    Observation o;
    std::uint8_t flags = 0;
    if (a == kActionReset) {
      o = worlds_[i].observeReset(link);
      flags = kAfterReset;
    } else {
      const StepResult r = worlds_[i].complete(link);
      o = r.observation;
      out.reward[i] = r.reward;
      const Transition& t = worlds_[i].lastTransition();
      out.length_m[i] = t.length_m;
      out.reliable_length_m[i] = t.reliable_length_m;
      flags = static_cast<std::uint8_t>((r.terminated ? kTerminated : 0) |
                                        (r.truncated ? kTruncated : 0) |
                                        (r.invalid ? kInvalidMove : 0));
    }
    out.cell[i] = o.cell;
    out.heading[i] = o.heading;
    out.speed_mps[i] = o.speed_mps;
    out.serving_site[i] = o.serving_site;
    if (o.reliable) flags |= kReliable;
    out.flags[i] = flags;
    for (int k = 0; k < o.link_count; ++k) {
      out.links[i * static_cast<std::size_t>(out.neighbours) + static_cast<std::size_t>(k)] =
          o.links[k];
    }
  }
  return out;
}

Observation observationOf(const ObservationBatch& batch, std::size_t slot, const Grid& grid,
                          Cell goal) {
  Observation o;
  o.cell = batch.cell[slot];
  o.position = grid.cellAt(o.cell);
  o.goal = goal;
  o.heading = batch.heading[slot];
  o.speed_mps = batch.speed_mps[slot];
  o.reliable = (batch.flags[slot] & kReliable) != 0;
  o.serving_site = batch.serving_site[slot];
  o.links = batch.links.data() + slot * static_cast<std::size_t>(batch.neighbours);
  o.link_count = batch.neighbours;
  return o;
}

}  // namespace skyroute
