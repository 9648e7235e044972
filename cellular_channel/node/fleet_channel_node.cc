#include "cellular_channel/node/fleet_channel_node.h"

namespace skyroute {
namespace {
constexpr int kNotHeard = -2;
}  // namespace

FleetChannelNode::FleetChannelNode(const ProcessOptions& options)
    : ProcessNode("skyroute-channel", "channel", options),
      scenario_(loadScenario(options.scenario_file)),
      model_(makeChannelModel(scenario_)),
      network_(buildNetworkMap(scenario_, *model_)) {
  subscribe<msg::FleetPlanPubSubType>(topic::kFleetPlan, profile::kLatched,
                                      [this](const auto& m) { onPlan(m); });
  state_reader_ = subscribe<msg::FleetStatePubSubType>(topic::kFleetState, profile::kFleetLockstep,
                                                       [this](const auto& m) { onState(m); });
  link_writer_ = publish<msg::FleetLinkPubSubType>(topic::kFleetLink, profile::kFleetLockstep);
  sites_writer_ = publish<msg::FleetSitesPubSubType>(topic::kFleetSites, profile::kLockstep);
}

void FleetChannelNode::onPlan(const msg::FleetPlan& m) {
  if (plan_) return;  // latched: the one plan of the run
  plan_ = fromMsg(m, scenario_.grid, static_cast<int>(scenario_.altitudes_m.size()));
  for (const msg::FleetState& early : std::exchange(early_, {})) {
    try {
      onState(early);
    } catch (const BadMessage& e) {
      bad_.record(topic::kFleetState, e.what(), "an early sample");
    }
  }
}

void FleetChannelNode::onState(const msg::FleetState& m) {
  if (!plan_) {
    if (early_.size() >= kMaxFleetUavs) throw BadMessage("a state before the fleet's plan");
    early_.push_back(m);
    return;
  }
  const std::size_t uavs = plan_->routes.size();
  const FleetUavState s = fromMsg(m, uavs, static_cast<std::size_t>(network_.states));
  // A world sends a sample only once the one before it is solved.
  if (s.tick < next_sample_ || s.tick > next_sample_ + 1 || s.tick >= plan_->samples)
    throw BadMessage("sample number out of order");
  std::vector<int>& states = pending_[s.tick];
  if (states.empty()) states.assign(uavs, kNotHeard);
  int& state = states[static_cast<std::size_t>(s.uav)];
  if (state != kNotHeard) throw BadMessage("a UAV's state twice for one sample");
  state = s.state;
  ++heard_[s.tick];
  if (solving_ && !publishReadySamples()) send_failed_ = true;
}

bool FleetChannelNode::publishReadySamples() {
  while (heard_[next_sample_] == plan_->routes.size()) {
    const std::vector<int> states = std::move(pending_[next_sample_]);
    pending_.erase(next_sample_);
    heard_.erase(next_sample_);
    std::vector<int> airborne, who;
    for (std::size_t u = 0; u < states.size(); ++u) {
      if (states[u] < 0) continue;
      airborne.push_back(states[u]);
      who.push_back(static_cast<int>(u));
    }
    const NetworkInstant n = shareNetwork(network_, airborne);
    for (std::size_t i = 0; i < who.size(); ++i) {
      msg::FleetLink link =
          toMsg(options_.run_id,
                FleetUavLink{who[i], next_sample_, n.serving[i], n.sinr_db[i], n.share[i],
                             n.rate_kbps[i], n.outage[i] != 0, n.rb_power_dbm[i]});
      if (!send(link_writer_, link)) return false;
    }
    msg::FleetSites sites = toMsg(options_.run_id, {next_sample_, n.site_load, n.rise_db});
    if (!send(sites_writer_, sites)) return false;
    heartbeat_.tick(++next_sample_);
  }
  return true;
}

int FleetChannelNode::serve() {
  const std::string timeout = std::to_string(options_.timeout_s) + " s";
  if (const Wait w = serveUntil([&] { return plan_.has_value(); }); w != Wait::kDone)
    return notDone(w, "skyroute-launch: no fleet plan within " + timeout);
  // Every world and the launcher read the sites, the launcher the links (and the
  // recorder both with --expect-recorder).
  if (Wait w =
          matched(sites_writer_, options_.worlds + options_.lockstepReaders(topic::kFleetSites));
      w != Wait::kDone)
    return notDone(w, "the world processes: did not subscribe within " + timeout);
  if (Wait w = matched(link_writer_, options_.lockstepReaders(topic::kFleetLink)); w != Wait::kDone)
    return notDone(w, "skyroute-launch: did not subscribe within " + timeout);
  if (Wait w = matched(state_reader_, options_.worlds); w != Wait::kDone)
    return notDone(w, "the world processes: did not publish within " + timeout);
  log("model " + model_->name() + ", " + std::to_string(plan_->routes.size()) + " UAVs of " +
      plan_->planner + " over " + std::to_string(plan_->samples) + " samples from " +
      std::to_string(options_.worlds) + " world processes");
  sendControl(command::kReady);
  solving_ = true;
  if (!publishReadySamples()) return writeFailed();  // states heard before the readers matched
  const Wait end = serveUntil([&] { return send_failed_ || next_sample_ == plan_->samples; });
  if (send_failed_) return writeFailed();
  if (end != Wait::kDone)
    return notDone(end, "a world process: no state of sample " + std::to_string(next_sample_) +
                            " for " + timeout);
  sendControl(command::kShutdown);
  awaitAcknowledgments({link_writer_, sites_writer_});
  log(std::to_string(next_sample_) + " samples of the shared network; " + badSummary());
  return kExitOk;
}

}  // namespace skyroute
