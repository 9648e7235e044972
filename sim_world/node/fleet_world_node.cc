#include "sim_world/node/fleet_world_node.h"

#include "planner/fleet_network.h"

namespace skyroute {

FleetWorldNode::FleetWorldNode(const ProcessOptions& options)
    : ProcessNode(worldProcessName(options.worlds, options.world_index), "world", options),
      scenario_(loadScenario(options.scenario_file)) {
  subscribe<msg::FleetPlanPubSubType>(topic::kFleetPlan, profile::kLatched,
                                      [this](const auto& m) { onPlan(m); });
  subscribe<msg::FleetSitesPubSubType>(topic::kFleetSites, profile::kLockstep,
                                       [this](const auto& m) { onSites(m); });
  state_writer_ = publish<msg::FleetStatePubSubType>(topic::kFleetState, profile::kFleetLockstep);
}

void FleetWorldNode::onPlan(const msg::FleetPlan& m) {
  if (plan_) return;  // latched: the one plan of the run
  plan_ = fromMsg(m, scenario_.grid, static_cast<int>(scenario_.altitudes_m.size()));
}

void FleetWorldNode::onSites(const msg::FleetSites& m) {
  if (!flying_ || m.tick() != sample_) throw BadMessage("sample number out of order");
  if (sample_ + 1 == plan_->samples) {
    flying_ = false;  // the last: the channel ends the run
    return;
  }
  if (!publishStates(++sample_)) send_failed_ = true;
}

bool FleetWorldNode::publishStates(std::uint32_t sample) {
  const double time_s = static_cast<double>(sample) * plan_->sample_s;
  const auto worlds = static_cast<std::size_t>(options_.worlds);
  for (auto u = static_cast<std::size_t>(options_.world_index); u < plan_->routes.size();
       u += worlds) {
    const int state = stateAt(plan_->routes[u], scenario_, time_s);
    flown_ += state >= 0;
    msg::FleetState m =
        toMsg(options_.run_id, FleetUavState{static_cast<std::int32_t>(u), sample, state});
    if (!send(state_writer_, m)) return false;
  }
  heartbeat_.tick(sample);
  return true;
}

int FleetWorldNode::serve() {
  const std::string timeout = std::to_string(options_.timeout_s) + " s";
  if (const Wait w = serveUntil([&] { return plan_.has_value(); }); w != Wait::kDone)
    return notDone(w, "skyroute-launch: no fleet plan within " + timeout);
  if (const Wait w = matched(state_writer_, options_.lockstepReaders(topic::kFleetState));
      w != Wait::kDone)
    return notDone(w, "skyroute-channel: did not subscribe within " + timeout);
  sendControl(command::kReady);
  if (plan_->samples > 0) {
    flying_ = true;
    if (!publishStates(0)) return writeFailed();
  }
  const Wait end = serveUntil([&] { return send_failed_ || endOfRun().has_value(); });
  if (send_failed_) return writeFailed();
  int status = endOfRun().value_or(kExitInterrupted);
  if (end == Wait::kTimedOut)
    status = lostPeer("skyroute-channel: no network of sample " + std::to_string(sample_) +
                      " for " + timeout);
  if (status == kExitOk) awaitAcknowledgments({state_writer_});
  log(std::to_string(sample_ + (plan_->samples > 0)) + " samples, " + std::to_string(flown_) +
      " UAV samples in the air; " + badSummary());
  return status;
}

}  // namespace skyroute
