// Builds the (cell, serving cell) MDP's legs (common/mobility_legs.h) for a scenario:
// a breadth-first search from the take-off, served by its strongest site, flying every
// move of every entry found with LegFlier (cellular_channel/handover.h). The moves of
// one depth are flown on every hardware thread and numbered in (entry, action) order,
// so the table is the same for any number of threads.
#pragma once

#include "cellular_channel/channel_model.h"
#include "cellular_channel/handover.h"
#include "common/mobility_legs.h"

namespace skyroute {

// How the legs were flown: `quiet` of `flown` skipped the state machine (LegFlier::fly:
// nothing can happen on them), `quiet_by_bounds` of those shown so without sampling them.
struct LegBuildStats {
  long long flown = 0;
  long long quiet = 0;
  long long quiet_by_bounds = 0;
  void add(bool was_flown, LegQuiet how) {
    flown += was_flown ? 1 : 0;
    quiet += how != LegQuiet::kNo ? 1 : 0;
    quiet_by_bounds += how == LegQuiet::kByBounds ? 1 : 0;
  }
};

// `every_leg_through_the_machine`: no leg skipped (the tests' reference; the same table).
MobilityLegs buildMobilityLegs(const Scenario& scenario, const ChannelModel& model,
                               LegBuildStats* stats = nullptr,
                               bool every_leg_through_the_machine = false);

}  // namespace skyroute
