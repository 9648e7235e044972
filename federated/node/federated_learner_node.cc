#include "federated/node/federated_learner_node.h"

#include "common/file_io.h"
#include "common/seeds.h"
#include "federated/federation.h"
#include "federated/poisoning.h"
#include "idl/skyroute_federationPubSubTypes.h"
#include "planner/exact_optimum.h"

namespace skyroute {

FederatedLearnerNode::FederatedLearnerNode(const ProcessOptions& options)
    : ProcessNode(learnerProcessName(options.learner_index), "learner", options),
      run_(resolveRun(options)),
      index_(static_cast<std::uint32_t>(options.learner_index)),
      federations_(learnerSlots(run_.algorithms, run_.seeds)),
      poison_rng_(federatedLearnerSeed(run_.seeds.front(), options.learner_index), "poison") {
  abortsOnLostPeer();
  if (!options.poison.empty()) poison_ = poisonNamed(options.poison);
  const int learners = run_.scenario.learning.federation.learners;
  if (options.learner_index < 0 || options.learner_index >= learners) {
    throw UsageError("--learner-index " + std::to_string(options.learner_index) +
                     ": from 0 to below the federation's " + std::to_string(learners) +
                     " learners");
  }
  if (index_ == 0)
    scenario_writer_ = publish<msg::ScenarioTextPubSubType>(topic::kScenario, profile::kLatched);
  subscribeRadioMap(run_.scenario.grid);
  update_writer_ =
      publish<msg::FederatedUpdatePubSubType>(topic::kModelUpdate, profile::kFederation);
  fleet_reader_ = subscribe<msg::FederatedUpdatePubSubType>(
      topic::kFleetModel, profile::kFederation, [this](const auto& m) { onFleetModel(m); });
  stats_writer_ = publish<msg::EpisodeStatsPubSubType>(topic::kEpisodeStats, profile::kRecords);
  policy_writer_ = publish<msg::PolicyPubSubType>(topic::kPolicy, profile::kRecords);
}

void FederatedLearnerNode::onFleetModel(const msg::FederatedUpdate& m) {
  const FederationMessage fleet = fromMsg(m, run_.scenario.learning.federation.learners,
                                          static_cast<std::uint32_t>(federations_.size()),
                                          /*from_fleet=*/true);
  if (fleet.federation != awaited_federation_ || fleet.round != awaited_round_ || fleet_) {
    throw BadMessage("a fleet model of federation " + std::to_string(fleet.federation) + " round " +
                     std::to_string(fleet.round) + " unasked for");
  }
  fleet_ = fleet;
}

int FederatedLearnerNode::waitForPeers() {
  if (scenario_writer_) {
    msg::ScenarioText scenario = toMsg(
        RunAnnouncement{options_.run_id, options_.scenario_file,
                        readFile(options_.scenario_file).value_or(""), options_.algorithms,
                        federationSeeds(run_.seeds, run_.scenario.learning.federation.learners),
                        run_.scenario.parallel_envs});
    if (!send(scenario_writer_, scenario)) return writeFailed();
  }
  if (const Wait w = serveUntil([&] { return radio_.has_value(); }); w != Wait::kDone)
    return notDone(w, "skyroute-channel: no radio map within the timeout");
  if (const Wait w = matched(update_writer_, 1); w != Wait::kDone)
    return notDone(w, "skyroute-aggregator: not matched within the timeout");
  return kExitOk;
}

void FederatedLearnerNode::publishCurve(const LearnerSlot& slot, const FederatedLearner& learner,
                                        int& published) {
  std::vector<FinishedEpisode> finished;
  const auto& curve = learner.curve();
  for (auto e = static_cast<std::size_t>(published); e < curve.size(); ++e)
    finished.push_back({slot, curve[e]});
  published = static_cast<int>(curve.size());
  if (finished.empty()) return;
  msg::EpisodeStats m = toMsg(options_.run_id, awaited_round_, finished);
  (void)send(stats_writer_, m);  // a failed write ends the run at the next wait
}

int FederatedLearnerNode::exchange(std::uint32_t federation, std::uint32_t round,
                                   FederatedLearner& learner, bool& federation_done) {
  awaited_federation_ = federation;
  awaited_round_ = round;
  fleet_.reset();
  FederationMessage update{federation, index_, round, learner.done(), learner.update(round)};
  if (poison_) poisonUpdate(update.update, *poison_, poison_rng_);
  msg::FederatedUpdate out = toMsg(options_.run_id, update);
  if (!send(update_writer_, out)) return writeFailed();
  ++updates_sent_;
  update_bytes_ += static_cast<long long>(update.update.size());
  const Wait w = serveUntil([&] { return fleet_.has_value() || endOfRun().has_value(); });
  if (w != Wait::kDone) {
    return notDone(w, "skyroute-aggregator: no fleet model of round " + std::to_string(round) +
                          " within the timeout");
  }
  if (!fleet_) return kExitFailed;  // another process ended the run
  if (!fleet_->update.empty()) learner.adopt(fleet_->update);
  federation_done = fleet_->done;
  return kExitOk;
}

int FederatedLearnerNode::train(std::uint32_t federation, const LearnerSlot& job,
                                const GridWorld& world, RunResult& out) {
  const FederationSpec& spec = run_.scenario.learning.federation;
  const LearnerSlot slot{job.algorithm, federatedLearnerSeed(job.seed, static_cast<int>(index_))};
  const std::vector<std::vector<Mission>> missions =
      federationMissions(run_.scenario, spec.learners);
  FederatedLearner learner(job.algorithm, run_.scenario, world, job.seed, index_,
                           missions.empty() ? std::vector<Mission>{} : missions[index_]);
  int published = 0;
  bool done = false;
  for (std::uint32_t round = 0; !done; ++round) {
    {
      const Heartbeat::Busy busy(heartbeat_, "flying a round");
      flyRound(learner, spec);
    }
    heartbeat_.tick(round);
    if (const int status = exchange(federation, round, learner, done); status != kExitOk)
      return status;
    publishCurve(slot, learner, published);
  }
  const Heartbeat::Busy busy(heartbeat_, "computing the greedy path");
  out = learner.result();
  return kExitOk;
}

int FederatedLearnerNode::publishResults(const std::vector<RunResult>& results) {
  // The launcher (and the recorder) must hear them before this process leaves: a secured
  // launcher may still be authenticating with a learner whose training was quick (found
  // by the netns test under load: "the processes ended without every policy arriving").
  if (const Wait w = matched(policy_writer_, options_.lockstepReaders(topic::kPolicy));
      w != Wait::kDone)
    return notDone(w, "skyroute-launch: not subscribed to the policies within the timeout");
  for (const RunResult& result : results) {
    msg::Policy m = toPolicyMsg(options_.run_id, result);
    if (!send(policy_writer_, m)) return writeFailed();
    ++policies_sent_;
  }
  awaitAcknowledgments({stats_writer_, policy_writer_, update_writer_});
  sendControl(command::kFinished);
  // The aggregator ends the run once every learner has finished.
  if (const Wait w = serveUntil([&] { return endOfRun().has_value(); }); w != Wait::kDone)
    return notDone(w, "skyroute-aggregator: no shutdown within the timeout");
  return *endOfRun();
}

int FederatedLearnerNode::serve() {
  if (const int status = waitForPeers(); status != kExitOk) return status;
  const GridWorld world(run_.scenario, *radio_);
  std::vector<RunResult> results;
  for (std::uint32_t f = 0; f < federations_.size(); ++f) {
    results.emplace_back();
    if (const int status = train(f, federations_[f], world, results.back()); status != kExitOk)
      return status;
  }
  if (index_ == 0) {
    // The exact optimum on the radio map received, so a swapped channel changes it too.
    const Heartbeat::Busy busy(heartbeat_, "computing the optimum");
    results.push_back(planOptimal(run_.scenario, world, 0));
  }
  const int status = publishResults(results);
  log(std::to_string(federations_.size()) + " federations; sent: " + topic::kModelUpdate + "=" +
      std::to_string(updates_sent_) + " (" + std::to_string(update_bytes_) + " bytes) " +
      topic::kPolicy + "=" + std::to_string(policies_sent_) + "; " + badSummary());
  return status;
}

}  // namespace skyroute
