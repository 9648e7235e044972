#include "federated/node/aggregator_node.h"

#include "federated/federation.h"
#include "idl/skyroute_federationPubSubTypes.h"

namespace skyroute {

AggregatorNode::AggregatorNode(const ProcessOptions& options)
    : ProcessNode("skyroute-aggregator", "aggregator", options),
      run_(resolveRun(options)),
      learners_(static_cast<std::uint32_t>(run_.scenario.learning.federation.learners)),
      federations_(learnerSlots(run_.algorithms, run_.seeds)) {
  abortsOnLostPeer();
  if (learners_ < 2)
    throw UsageError("skyroute-aggregator: a federation of at least 2 learners (--learners)");
  subscribeRadioMap(run_.scenario.grid);
  subscribe<msg::FederatedUpdatePubSubType>(topic::kModelUpdate, profile::kFederation,
                                            [this](const auto& m) { onUpdate(m); });
  fleet_writer_ = publish<msg::FederatedUpdatePubSubType>(topic::kFleetModel, profile::kFederation);
}

void AggregatorNode::onUpdate(const msg::FederatedUpdate& m) {
  FederationMessage update =
      fromMsg(m, learners_, static_cast<std::uint32_t>(federations_.size()), /*from_fleet=*/false);
  if (std::make_pair(update.federation, update.round) < std::make_pair(federation_, round_))
    throw BadMessage("an update of a round already aggregated");
  auto& round = pending_[{update.federation, update.round}];
  if (round.count(update.learner))
    throw BadMessage("a second update of learner " + std::to_string(update.learner));
  round.emplace(update.learner, std::move(update));
}

std::string AggregatorNode::missing(std::uint32_t federation, std::uint32_t round) const {
  const auto it = pending_.find({federation, round});
  std::string names;
  for (std::uint32_t k = 0; k < learners_; ++k) {
    if (it != pending_.end() && it->second.count(k)) continue;
    names += (names.empty() ? "" : ", ") + learnerProcessName(static_cast<int>(k));
  }
  return names;
}

int AggregatorNode::aggregate(std::uint32_t federation, const LearnerSlot& job,
                              const GridWorld& world) {
  const FederationSpec& spec = run_.scenario.learning.federation;
  Aggregator aggregator(federatedPairs(job.algorithm, run_.scenario, world),
                        makeAggregationRule(spec.rule, spec.trim));
  for (bool done = false; !done;) {
    federation_ = federation;
    round_ = aggregator.round();
    const auto key = std::make_pair(federation, round_);
    const auto complete = [&] {
      const auto it = pending_.find(key);
      return (it != pending_.end() && it->second.size() == learners_) || endOfRun().has_value();
    };
    if (const Wait w = serveUntil(complete); w != Wait::kDone)
      return notDone(w, missing(federation, round_) + ": no update of round " +
                            std::to_string(round_) + " within the timeout");
    if (endOfRun()) return kExitFailed;  // another process ended the run
    done = true;
    for (const auto& [learner, update] : pending_.at(key)) {  // in learner order
      update_bytes_ += static_cast<long long>(update.update.size());
      done = done && update.done;
      if (!aggregator.receive(update.update))
        log("dropped the update of " + learnerProcessName(static_cast<int>(learner)) +
            " in round " + std::to_string(round_) + ": " + aggregator.lastDropReason());
    }
    pending_.erase(key);
    FederationMessage fleet{federation, kFleet, round_, done, aggregator.publish()};
    fleet_bytes_ += static_cast<long long>(fleet.update.size());
    msg::FederatedUpdate out = toMsg(options_.run_id, fleet);
    if (!send(fleet_writer_, out)) return writeFailed();
    heartbeat_.tick(static_cast<std::uint64_t>(++rounds_));
  }
  dropped_ += aggregator.dropped();
  return kExitOk;
}

int AggregatorNode::serve() {
  if (const Wait w = serveUntil([&] { return radio_.has_value(); }); w != Wait::kDone)
    return notDone(w, "skyroute-channel: no radio map within the timeout");
  const GridWorld world(run_.scenario, *radio_);
  for (std::uint32_t f = 0; f < federations_.size(); ++f)
    if (const int status = aggregate(f, federations_[f], world); status != kExitOk) return status;
  const auto all_finished = [&] {
    std::size_t finished = 0;
    for (std::uint32_t k = 0; k < learners_; ++k)
      finished += finishedPeers().count(learnerProcessName(static_cast<int>(k)));
    return finished == learners_ || endOfRun().has_value();
  };
  if (const Wait w = serveUntil(all_finished); w != Wait::kDone)
    return notDone(w, "a learner: not finished within the timeout");
  if (endOfRun()) return kExitFailed;
  sendControl(command::kShutdown);
  awaitAcknowledgments({fleet_writer_});
  log(std::to_string(rounds_) + " rounds of " + std::to_string(learners_) + " learners; " +
      std::to_string(update_bytes_) + " bytes of updates in, " + std::to_string(fleet_bytes_) +
      " of fleet models out; " + std::to_string(dropped_) + " updates dropped; " + badSummary());
  return kExitOk;
}

}  // namespace skyroute
