#include "cellular_channel/mobility_legs.h"

#include <algorithm>
#include <map>
#include <utility>

#include "cellular_channel/handover.h"
#include "common/actions.h"
#include "common/parallel.h"
#include "common/state_moves.h"

namespace skyroute {
namespace {

// A leg's outcome before its next entry is numbered.
struct Flown {
  int next_state = -1;  // -1: refused
  int next_serving = -1;
  int handovers = 0;
  int failures = 0;
  bool flown = false;
  LegQuiet quiet = LegQuiet::kNo;  // kBy...: flown without the state machine
};

std::uint8_t count8(int n) {
  return static_cast<std::uint8_t>(std::min(n, 255));
}

class LegBuilder {
 public:
  LegBuilder(const Scenario& scenario, const ChannelModel& model, bool every_leg)
      : scenario_(scenario),
        flier_(scenario, model),
        no_fly_(noFlyStates(scenario)),
        every_leg_(every_leg) {
    legs_.actions = actionCount(scenario.actions);
  }

  MobilityLegs build(LegBuildStats* stats) {
    const int start =
        scenario_.start_layer * scenario_.grid.cellCount() + scenario_.grid.index(scenario_.start);
    entryOf(start, flier_.strongestAt(centre(start), altitudeOf(start)));
    // Depth by depth: entries [begin, end) were found at the last depth.
    for (int begin = 0, end = legs_.entryCount(); begin < end;
         begin = end, end = legs_.entryCount()) {
      const int actions = legs_.actions;
      std::vector<Flown> flown(static_cast<std::size_t>(end - begin) * actions);
      // A leg through the state machine takes about a millisecond, a quiet one
      // microseconds: taken one by one.
      parallelItems((end - begin) * actions, [&](int k) {
        flown[static_cast<std::size_t>(k)] = fly(begin + k / actions, k % actions);
      });
      legs_.next.resize(static_cast<std::size_t>(end) * actions, 0);
      legs_.handovers.resize(legs_.next.size(), 0);
      legs_.failures.resize(legs_.next.size(), 0);
      for (int k = 0; k < (end - begin) * actions; ++k) {
        const Flown& f = flown[static_cast<std::size_t>(k)];
        record(begin + k / actions, k % actions, f);
        if (stats) stats->add(f.flown, f.quiet);
      }
    }
    legs_.next.resize(static_cast<std::size_t>(legs_.entryCount()) * legs_.actions, 0);
    legs_.handovers.resize(legs_.next.size(), 0);
    legs_.failures.resize(legs_.next.size(), 0);
    for (int e = 0; e < legs_.entryCount(); ++e) {  // the destination's entries: terminal
      if (isGoal(legs_.state[static_cast<std::size_t>(e)])) {
        for (int a = 0; a < legs_.actions; ++a) legs_.next[legs_.leg(e, a)] = e;
      }
    }
    return std::move(legs_);
  }

 private:
  bool isGoal(int state) const {
    return state % scenario_.grid.cellCount() == scenario_.grid.index(scenario_.goal);
  }
  Point centre(int state) const {
    return scenario_.grid.center(scenario_.grid.cellAt(state % scenario_.grid.cellCount()));
  }
  double altitudeOf(int state) const {
    return scenario_.altitudes_m[static_cast<std::size_t>(state / scenario_.grid.cellCount())];
  }

  Flown fly(int entry, int action) const {
    const int state = legs_.state[static_cast<std::size_t>(entry)];
    const int serving = legs_.serving[static_cast<std::size_t>(entry)];
    Flown f;
    if (isGoal(state)) return f;  // terminal: no legs
    f.next_state = moveTarget(scenario_, no_fly_, state, action);
    if (f.next_state < 0) return f;
    f.next_serving = serving;
    if (verticalMove(scenario_.actions, action) != Vertical::kNone) return f;
    f.flown = true;
    const MobilityTrace trace = flier_.fly(centre(state), centre(f.next_state), altitudeOf(state),
                                           serving, every_leg_ ? nullptr : &f.quiet);
    const MobilityMetrics& m = trace.metrics;
    f.handovers = m.handovers + (trace.ended_executing ? 1 : 0);
    f.failures = m.radio_link_failures + m.handover_failures;
    f.next_serving = trace.final_serving;
    return f;
  }

  void record(int entry, int action, const Flown& f) {
    const std::size_t k = legs_.leg(entry, action);
    if (isGoal(legs_.state[static_cast<std::size_t>(entry)])) return;  // filled in at the end
    legs_.next[k] = f.next_state < 0 ? entry : entryOf(f.next_state, f.next_serving);
    legs_.handovers[k] = count8(f.handovers);
    legs_.failures[k] = count8(f.failures);
  }

  int entryOf(int state, int serving) {
    const auto [it, added] = index_.emplace(std::make_pair(state, serving), legs_.entryCount());
    if (added) {
      legs_.state.push_back(state);
      legs_.serving.push_back(serving);
    }
    return it->second;
  }

  const Scenario& scenario_;
  const LegFlier flier_;
  const std::vector<char> no_fly_;
  const bool every_leg_;
  MobilityLegs legs_;
  std::map<std::pair<int, int>, int> index_;
};

}  // namespace

MobilityLegs buildMobilityLegs(const Scenario& scenario, const ChannelModel& model,
                               LegBuildStats* stats, bool every_leg_through_the_machine) {
  if (scenario.sites.empty()) return {};
  return LegBuilder(scenario, model, every_leg_through_the_machine).build(stats);
}

}  // namespace skyroute
