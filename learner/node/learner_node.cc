#include "learner/node/learner_node.h"

#include "common/file_io.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "planner/exact_optimum.h"

namespace skyroute {

namespace {
// How often the learning curve's new points go out on episode_stats.
constexpr auto kStatsInterval = std::chrono::milliseconds(200);
}  // namespace

LearnerNode::LearnerNode(const ProcessOptions& options)
    : ProcessNode("skyroute-learner", "learner", options), run_(resolveRun(options)) {
  abortsOnLostPeer();
  scenario_writer_ = publish<msg::ScenarioTextPubSubType>(topic::kScenario, profile::kLatched);
  subscribeRadioMap(run_.scenario.grid);
  action_writer_ = publish<msg::ActionBatchPubSubType>(topic::kAction, profile::kLockstep);
  observation_reader_ = subscribe<msg::ObservationBatchPubSubType>(
      topic::kObservation, profile::kLockstep, [this](auto& m) { onObservation(m); });
  stats_writer_ = publish<msg::EpisodeStatsPubSubType>(topic::kEpisodeStats, profile::kRecords);
  policy_writer_ = publish<msg::PolicyPubSubType>(topic::kPolicy, profile::kRecords);
}

int LearnerNode::waitForPeers() {
  msg::ScenarioText scenario = toMsg(RunAnnouncement{
      options_.run_id, options_.scenario_file, readFile(options_.scenario_file).value_or(""),
      options_.algorithms, run_.seeds, run_.scenario.parallel_envs});
  if (!send(scenario_writer_, scenario)) return writeFailed();

  const auto peersReady = [&] { return radio_ && readyPeers().size() >= 2; };
  if (serveUntil(peersReady) == Wait::kStopped) return kExitInterrupted;
  if (!radio_) return lostPeer("skyroute-channel: no radio map within the timeout");
  if (!readyPeers().count("skyroute-world"))
    return lostPeer("skyroute-world: not ready within the timeout");
  if (const Wait w = matched(action_writer_, options_.lockstepReaders(topic::kAction));
      w != Wait::kDone)
    return notDone(w, "skyroute-world: not matched within the timeout");
  if (const Wait w = matched(observation_reader_, 1); w != Wait::kDone)
    return notDone(w, "skyroute-world: not matched within the timeout");
  return kExitOk;
}

void LearnerNode::onObservation(msg::ObservationBatch& m) {
  if (!batch_ || m.tick() != actions_.tick || batch_->finished())
    throw BadMessage("step number out of order");
  const ObservationBatch observations = fromMsg(std::move(m));
  if (observations.size() != batch_->slots()) throw BadMessage("wrong batch size");
  actions_ = batch_->step(observations);
  heartbeat_.tick(actions_.tick);
  if (batch_->finished()) return;
  msg::ActionBatch out = toMsg(options_.run_id, actions_);
  if (send(action_writer_, out)) ++actions_sent_;
}

void LearnerNode::publishEpisodeStats(bool now) {
  const auto time = std::chrono::steady_clock::now();
  if (!now && time - last_stats_ <= kStatsInterval) return;
  last_stats_ = time;
  const std::vector<FinishedEpisode> finished = batch_->takeFinished();
  if (finished.empty()) return;
  msg::EpisodeStats m = toMsg(options_.run_id, actions_.tick, finished);
  if (send(stats_writer_, m)) ++stats_sent_;
}

int LearnerNode::learn() {
  actions_ = batch_->start();
  msg::ActionBatch first = toMsg(options_.run_id, actions_);
  actions_sent_ = send(action_writer_, first) ? 1 : 0;
  last_stats_ = std::chrono::steady_clock::now();
  while (!batch_->finished()) {
    const Wait w = serveOnce();
    if (w != Wait::kDone)
      return notDone(
          w, "skyroute-world: no observation for " + std::to_string(options_.timeout_s) + " s");
    if (endOfRun() == kExitFailed) return kExitFailed;
    publishEpisodeStats(batch_->finished());
  }
  return kExitOk;
}

int LearnerNode::publishResults(const GridWorld& world_model) {
  std::vector<RunResult> results;
  {
    const Heartbeat::Busy busy(heartbeat_, "computing the greedy paths and the optimum");
    results = batch_->results(world_model);
    // The exact optimum on the radio map received, so a swapped channel changes it too.
    results.push_back(planOptimal(run_.scenario, world_model, 0));
  }
  // The launcher (and the recorder) must hear them before this process leaves: a secured
  // launcher may still be authenticating with a learner whose training was quick (as a
  // federation's learner, federated_learner_node.cc; seen here under load too).
  if (const Wait w = matched(policy_writer_, options_.lockstepReaders(topic::kPolicy));
      w != Wait::kDone)
    return notDone(w, "skyroute-launch: not subscribed to the policies within the timeout");
  for (const RunResult& result : results) {
    msg::Policy m = toPolicyMsg(options_.run_id, result);
    // run() reports a failed write; no shutdown of a run unfinished.
    if (!send(policy_writer_, m)) return kExitOk;
    ++policies_sent_;
  }
  awaitAcknowledgments({stats_writer_, policy_writer_, action_writer_});
  sendControl(command::kShutdown);
  awaitAcknowledgments({});
  return kExitOk;
}

int LearnerNode::serve() {
  if (const int status = waitForPeers(); status != kExitOk) return status;
  const GridWorld world_model(run_.scenario, *radio_);
  const auto learners = learnerSlots(run_.algorithms, run_.seeds);
  {
    const Heartbeat::Busy busy(heartbeat_, "preparing the learners");
    batch_.emplace(run_.scenario, world_model, learners, run_.scenario.parallel_envs);
  }
  log(std::to_string(learners.size()) + " learners, " + std::to_string(batch_->slots()) +
      " environments per batch");
  if (const int status = learn(); status != kExitOk) return status;
  if (const int status = publishResults(world_model); status != kExitOk) return status;
  log(std::to_string(batch_->episodesDone()) + " episodes in " + std::to_string(actions_.tick) +
      " ticks; " + badSummary());
  // What was written, so a recording can be checked against it.
  log("sent: " + std::string(topic::kAction) + "=" + std::to_string(actions_sent_) + " " +
      topic::kEpisodeStats + "=" + std::to_string(stats_sent_) + " " + topic::kPolicy + "=" +
      std::to_string(policies_sent_));
  return kExitOk;
}

}  // namespace skyroute
