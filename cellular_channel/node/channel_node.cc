#include "cellular_channel/node/channel_node.h"

#include "cellular_channel/link_responder.h"
#include "idl/skyroute_stepPubSubTypes.h"

namespace skyroute {

ChannelNode::ChannelNode(const ProcessOptions& options)
    : ProcessNode("skyroute-channel", "channel", options),
      scenario_(loadScenario(options.scenario_file)),
      model_(makeChannelModel(scenario_)),
      radio_map_(buildRadioMap(scenario_, *model_)) {
  radio_writer_ = publish<msg::RadioMapPubSubType>(topic::kRadioMap, profile::kLatched);
  subscribe<msg::LinkQueryPubSubType>(topic::kLinkQuery, profile::kLockstep,
                                      [this](const auto& m) { onLinkQuery(m); });
  report_writer_ = publish<msg::LinkReportPubSubType>(topic::kLinkReport, profile::kLockstep);
}

void ChannelNode::onLinkQuery(const msg::LinkQuery& m) {
  msg::LinkReport reply = toMsg(options_.run_id, answerLinkQuery(fromMsg(m), radio_map_));
  if (!send(report_writer_, reply)) return;  // every wait now ends (ProcessNode::send)
  ++answered_;
  heartbeat_.tick(m.tick());
}

int ChannelNode::serve() {
  msg::RadioMap radio_message = toMsg(options_.run_id, model_->name(), radio_map_);
  // Every built-in model's answers are answerLinkQuery over this map.
  const bool from_map = !options_.answer_every_query;
  radio_message.answers_from_map(from_map ? 1 : 0);
  if (!send(radio_writer_, radio_message)) return writeFailed();
  log("model " + model_->name() + ", radio map of " + std::to_string(radio_map_.grid.cellCount()) +
      " cells published on domain " + std::to_string(options_.domain) +
      (from_map ? "; its answers are the map's (the world answers link queries)"
                : "; answering every link query"));
  // A federation's learners fly their environments on the map itself: no world comes.
  const int learners =
      options_.learners > 0 ? options_.learners : scenario_.learning.federation.learners;
  const bool federation = learners > 1;
  if (!federation) {
    if (const Wait w = matched(report_writer_, options_.lockstepReaders(topic::kLinkReport));
        w != Wait::kDone)
      return notDone(w, "skyroute-world: no world subscribed to link reports within the timeout");
  }
  sendControl(command::kReady);

  Wait end = serveUntil([&] { return endOfRun().has_value(); });
  // Answering from the map (or to a federation), no query comes: silence is the run going
  // on (the launcher watches the others), not a lost world.
  while ((from_map || federation) && end == Wait::kTimedOut)
    end = serveUntil([&] { return endOfRun().has_value(); });
  int status = endOfRun().value_or(kExitInterrupted);
  if (end == Wait::kTimedOut) {
    status =
        lostPeer("skyroute-world: no link query for " + std::to_string(options_.timeout_s) + " s");
  }
  if (status == kExitOk) awaitAcknowledgments({report_writer_});
  log(std::to_string(answered_) + " link queries answered" +
      (federation ? " (a federation's learners flew on the map)"
       : from_map ? " (the world answered the run's from the map)"
                  : "") +
      "; " + badSummary());
  return status;
}

}  // namespace skyroute
