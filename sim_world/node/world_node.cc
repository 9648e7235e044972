#include "sim_world/node/world_node.h"

#include "cellular_channel/link_responder.h"
#include "idl/skyroute_stepPubSubTypes.h"

namespace skyroute {

WorldNode::WorldNode(const ProcessOptions& options)
    : ProcessNode("skyroute-world", "world", options), run_(resolveRun(options)) {
  subscribeRadioMap(run_.scenario.grid);
  subscribe<msg::ActionBatchPubSubType>(topic::kAction, profile::kLockstep,
                                        [this](const auto& m) { onAction(m); });
  query_writer_ = publish<msg::LinkQueryPubSubType>(topic::kLinkQuery, profile::kLockstep);
  subscribe<msg::LinkReportPubSubType>(topic::kLinkReport, profile::kLockstep,
                                       [this](const auto& m) { onLinkReport(m); });
  observation_writer_ =
      publish<msg::ObservationBatchPubSubType>(topic::kObservation, profile::kLockstep);
}

void WorldNode::onAction(const msg::ActionBatch& m) {
  if (!worlds_ || query_pending_ || m.tick() != next_action_tick_)
    throw BadMessage("step number out of order");
  const LinkQuery asked = worlds_->begin(fromMsg(m));
  if (radio_answers_) {  // the channel's answers are its map's: one round trip a tick
    pending_tick_ = m.tick();
    sendObservations(answerLinkQuery(asked, *radio_));
    return;
  }
  msg::LinkQuery query = toMsg(options_.run_id, asked);
  if (!send(query_writer_, query)) return;  // every wait now ends (ProcessNode::send)
  query_pending_ = true;
  pending_tick_ = m.tick();
}

void WorldNode::sendObservations(const LinkReport& report) {
  msg::ObservationBatch out = toMsg(options_.run_id, worlds_->finish(report));
  if (!send(observation_writer_, out)) return;
  query_pending_ = false;
  next_action_tick_ = pending_tick_ + 1;
  heartbeat_.tick(next_action_tick_);
  steps_ += static_cast<long long>(worlds_->slots());
}

void WorldNode::onLinkReport(const msg::LinkReport& m) {
  if (!query_pending_ || m.tick() != pending_tick_) throw BadMessage("step number out of order");
  const LinkReport report = fromMsg(m);
  if (report.serving_site.size() != worlds_->slots()) throw BadMessage("wrong batch size");
  sendObservations(report);
}

int WorldNode::serve() {
  const std::string timeout = std::to_string(options_.timeout_s) + " s";
  if (const Wait w = serveUntil([&] { return radio_.has_value(); }); w != Wait::kDone)
    return notDone(w, "skyroute-channel: no radio map within " + timeout);
  {
    const Heartbeat::Busy busy(heartbeat_, "building the environments");
    worlds_.emplace(
        GridWorld(run_.scenario, *radio_),
        slotSeeds(learnerSlots(run_.algorithms, run_.seeds), run_.scenario.parallel_envs));
  }
  for (const auto& [writer, topic] :
       {std::pair{query_writer_, topic::kLinkQuery}, {observation_writer_, topic::kObservation}}) {
    if (const Wait w = matched(writer, options_.lockstepReaders(topic)); w != Wait::kDone)
      return notDone(w, "the channel or the learner: did not subscribe within " + timeout);
  }
  sendControl(command::kReady);
  log(std::to_string(worlds_->slots()) + " environments ready");

  const Wait end = serveUntil([&] { return endOfRun().has_value(); });
  int status = endOfRun().value_or(kExitInterrupted);
  if (end == Wait::kTimedOut) {
    status = lostPeer(std::string(query_pending_ ? "skyroute-channel: no link report"
                                                 : "skyroute-learner: no action") +
                      " for " + timeout);
  }
  if (status == kExitOk) awaitAcknowledgments({query_writer_, observation_writer_});
  log(std::to_string(next_action_tick_) + " ticks, " + std::to_string(steps_) + " slot steps; " +
      badSummary());
  return status;
}

}  // namespace skyroute
