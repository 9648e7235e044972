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
  sent_writer_ =
      publish<msg::FleetStatesSentPubSubType>(topic::kFleetStatesSent, profile::kFleetLockstep);
}

void FleetWorldNode::onPlan(const msg::FleetPlan& m) {
  if (plan_) return;  // latched: the one plan of the run
  plan_ = fromMsg(m, scenario_.grid, static_cast<int>(scenario_.altitudes_m.size()));
  sent_state_.assign(plan_->routes.size(), -1);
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
  std::uint32_t changed = 0;
  for (auto u = static_cast<std::size_t>(options_.world_index); u < plan_->routes.size();
       u += worlds) {
    const int state = stateAt(plan_->routes[u], scenario_, time_s);
    flown_ += state >= 0;
    if (state == sent_state_[u]) continue;  // the instance's last sample says it already
    msg::FleetState m =
        toMsg(options_.run_id, FleetUavState{static_cast<std::int32_t>(u), sample, state});
    if (!send(state_writer_, m)) return false;
    sent_state_[u] = state;
    ++changed;
  }
  msg::FleetStatesSent done =
      toMsg(options_.run_id, FleetStatesSent{options_.world_index, sample, changed});
  if (!send(sent_writer_, done)) return false;
  changes_ += changed;
  heartbeat_.tick(sample);
  return true;
}

int FleetWorldNode::serve() {
  const std::string timeout = std::to_string(options_.timeout_s) + " s";
  if (const Wait w = serveUntil([&] { return plan_.has_value(); }); w != Wait::kDone)
    return notDone(w, "skyroute-launch: no fleet plan within " + timeout);
  for (const auto& [writer, topic_name] : {std::pair{state_writer_, topic::kFleetState},
                                           std::pair{sent_writer_, topic::kFleetStatesSent}})
    if (const Wait w = matched(writer, options_.lockstepReaders(topic_name)); w != Wait::kDone)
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
  if (status == kExitOk) awaitAcknowledgments({state_writer_, sent_writer_});
  log(std::to_string(sample_ + (plan_->samples > 0)) + " samples, " + std::to_string(flown_) +
      " UAV samples in the air, " + std::to_string(changes_) + " states sent; " + badSummary());
  return status;
}

}  // namespace skyroute
