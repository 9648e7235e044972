#include "cellular_channel/node/fleet_channel_node.h"

namespace skyroute {
namespace {
constexpr int kNotHeard = -2;
// The links the channel lets out before it waits for every reader (the launcher, the
// recorder) to acknowledge them all, well inside a fleet_lockstep writer's room (16,384)
// and a shared-memory port's (8,192 messages). Without it the launcher, once the worlds
// sent only the states that changed, fell thousands of links behind, and a 100-UAV
// flight of 6 s took 33 s to minutes, inside Fast DDS (the channel building GAP
// messages at each heartbeat, the launcher's receive thread searching its history).
constexpr std::size_t kLinksBeforeAcknowledgment = 2048;

// Before the plan a world's sample is kept (at most a fleet's worth), to be handled once
// the plan has come; true when `m` was kept.
template <class Message>
bool keptUntil(bool planned, std::vector<Message>& early, const Message& m) {
  if (planned) return false;
  if (early.size() >= kMaxFleetUavs) throw BadMessage("more samples before the fleet's plan");
  early.push_back(m);
  return true;
}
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
  sent_reader_ = subscribe<msg::FleetStatesSentPubSubType>(
      topic::kFleetStatesSent, profile::kFleetLockstep, [this](const auto& m) { onStatesSent(m); });
  link_writer_ = publish<msg::FleetLinkPubSubType>(topic::kFleetLink, profile::kFleetLockstep);
  sites_writer_ = publish<msg::FleetSitesPubSubType>(topic::kFleetSites, profile::kLockstep);
}

void FleetChannelNode::onPlan(const msg::FleetPlan& m) {
  if (plan_) return;  // latched: the one plan of the run
  plan_ = fromMsg(m, scenario_.grid, static_cast<int>(scenario_.altitudes_m.size()));
  states_.assign(plan_->routes.size(), -1);
  const auto replay = [&](auto& early, const char* topic_name, auto handler) {
    for (const auto& sample : std::exchange(early, {})) {
      try {
        (this->*handler)(sample);
      } catch (const BadMessage& e) {
        bad_.record(topic_name, e.what(), "an early sample");
      }
    }
  };
  replay(early_, topic::kFleetState, &FleetChannelNode::onState);
  replay(early_sent_, topic::kFleetStatesSent, &FleetChannelNode::onStatesSent);
}

FleetChannelNode::Changes& FleetChannelNode::changesOf(std::uint32_t tick) {
  // A world sends a sample only once the one before it is solved.
  if (tick < next_sample_ || tick > next_sample_ + 1 || tick >= plan_->samples)
    throw BadMessage("sample number out of order");
  Changes& c = pending_[tick];
  if (c.state.empty()) {
    c.state.assign(plan_->routes.size(), kNotHeard);
    c.heard.assign(static_cast<std::size_t>(options_.worlds), 0);
    c.sent.assign(static_cast<std::size_t>(options_.worlds), -1);
  }
  return c;
}

void FleetChannelNode::onState(const msg::FleetState& m) {
  if (keptUntil(plan_.has_value(), early_, m)) return;
  const FleetUavState s =
      fromMsg(m, plan_->routes.size(), static_cast<std::size_t>(network_.states));
  Changes& c = changesOf(s.tick);
  const auto world = static_cast<std::size_t>(s.uav) % c.heard.size();
  int& state = c.state[static_cast<std::size_t>(s.uav)];
  if (state != kNotHeard) throw BadMessage("a UAV's state twice for one sample");
  if (c.sent[world] >= 0 && c.heard[world] == c.sent[world])
    throw BadMessage("more states than the world sent");
  state = s.state;
  ++c.heard[world];
  if (solving_ && !publishReadySamples()) send_failed_ = true;
}

void FleetChannelNode::onStatesSent(const msg::FleetStatesSent& m) {
  if (keptUntil(plan_.has_value(), early_sent_, m)) return;
  const FleetStatesSent s =
      fromMsg(m, static_cast<std::size_t>(options_.worlds), plan_->routes.size());
  Changes& c = changesOf(s.tick);
  const auto world = static_cast<std::size_t>(s.world);
  if (c.sent[world] >= 0) throw BadMessage("a world's count twice for one sample");
  if (c.heard[world] > s.changed) throw BadMessage("fewer states than were heard");
  c.sent[world] = s.changed;
  if (solving_ && !publishReadySamples()) send_failed_ = true;
}

bool FleetChannelNode::allIn(std::uint32_t sample) const {
  const auto it = pending_.find(sample);
  if (it == pending_.end()) return false;
  for (std::size_t w = 0; w < it->second.sent.size(); ++w)
    if (it->second.sent[w] != static_cast<long long>(it->second.heard[w])) return false;
  return true;
}

bool FleetChannelNode::publishReadySamples() {
  while (next_sample_ < plan_->samples && allIn(next_sample_)) {
    const std::vector<int> changed = std::move(pending_[next_sample_].state);
    pending_.erase(next_sample_);
    std::vector<int> airborne, who;
    for (std::size_t u = 0; u < states_.size(); ++u) {
      if (changed[u] != kNotHeard) states_[u] = changed[u];
      if (states_[u] < 0) continue;
      airborne.push_back(states_[u]);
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
    links_unacknowledged_ += who.size();
    if (links_unacknowledged_ >= kLinksBeforeAcknowledgment) {
      if (!caughtUp(link_writer_)) return false;
      links_unacknowledged_ = 0;
    }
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
  if (Wait w = matched(sent_reader_, options_.worlds); w != Wait::kDone)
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
