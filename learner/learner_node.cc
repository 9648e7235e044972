#include "learner/learner_node.h"

#include <chrono>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "idl/skyroute_runPubSubTypes.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "learner/learner_batch.h"
#include "learner/training.h"
#include "transport/control.h"
#include "transport/dds_node.h"
#include "transport/messages.h"
#include "transport/process_support.h"

namespace skyroute {

namespace {

constexpr const char* kName = "skyroute-learner";

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Returns the number of samples written (0 or 1).
int publishEpisodeStats(eprosima::fastdds::dds::DataWriter* writer, const std::string& run_id,
                        std::uint32_t tick, const std::vector<FinishedEpisode>& finished) {
  if (finished.empty()) return 0;
  msg::EpisodeStats m;
  m.run_id(run_id);
  m.tick(tick);
  for (const FinishedEpisode& f : finished) {
    m.algorithm().push_back(f.learner.algorithm);
    m.seed().push_back(f.learner.seed);
    m.episode().push_back(f.record.episode);
    m.episode_return().push_back(f.record.episode_return);
    m.steps().push_back(f.record.steps);
    m.coverage_reliability().push_back(f.record.coverage_reliability);
    m.epsilon().push_back(f.record.epsilon);
    m.reached_goal().push_back(f.record.reached_goal ? 1 : 0);
  }
  writer->write(&m);
  return 1;
}

}  // namespace

int runLearnerNode(const ProcessOptions& options) {
  const RunSpec run = resolveRun(options);
  const auto learners = learnerSlots(run.algorithms, run.seeds);

  DdsNode node(kName, options.domain, qosFilePath(options.qos_file));
  auto* scenario_writer =
      node.makeWriter<msg::ScenarioTextPubSubType>(topic::kScenario, profile::kLatched);
  auto* radio_reader =
      node.makeReader<msg::RadioMapPubSubType>(topic::kRadioMap, profile::kLatched);
  auto* action_writer =
      node.makeWriter<msg::ActionBatchPubSubType>(topic::kAction, profile::kLockstep);
  auto* observation_reader =
      node.makeReader<msg::ObservationBatchPubSubType>(topic::kObservation, profile::kLockstep);
  auto* stats_writer =
      node.makeWriter<msg::EpisodeStatsPubSubType>(topic::kEpisodeStats, profile::kRecords);
  auto* policy_writer = node.makeWriter<msg::PolicyPubSubType>(topic::kPolicy, profile::kRecords);
  auto* control_reader =
      node.makeReader<msg::ControlPubSubType>(topic::kControl, profile::kRecords);
  auto* control_writer =
      node.makeWriter<msg::ControlPubSubType>(topic::kControl, profile::kRecords);

  msg::ScenarioText scenario_message;
  scenario_message.run_id(options.run_id);
  scenario_message.source_file(options.scenario_file);
  scenario_message.yaml(readText(options.scenario_file));
  scenario_message.algorithms(options.algorithms);
  scenario_message.seeds(run.seeds);
  scenario_message.parallel_envs(run.scenario.parallel_envs);
  scenario_writer->write(&scenario_message);

  const auto& stop = stopRequested();
  BadMessages bad(kName);
  const auto fail = [&](const std::string& why) {
    logLine(kName, why);
    sendControl(control_writer, options.run_id, kName, command::kAbort, why);
    control_writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
    return 3;
  };

  // Wait for the radio map and for both peers to say they are ready.
  std::optional<RadioMap> radio;
  std::set<std::string> ready;
  {
    DataWaiter waiter;
    waiter.attach(radio_reader);
    waiter.attach(control_reader);
    while ((!radio || ready.size() < 2) && waiter.wait(options.timeout(), stop)) {
      takeAll<msg::RadioMap>(radio_reader, [&](const msg::RadioMap& m, const auto& info) {
        if (m.run_id() != options.run_id)
          return bad.record(topic::kRadioMap, "unknown run id", guidText(info));
        try {
          radio = fromMsg(m, run.scenario.grid);
        } catch (const BadMessage& e) {
          bad.record(topic::kRadioMap, e.what(), guidText(info));
        }
      });
      takeAll<msg::Control>(control_reader, [&](const msg::Control& m, const auto&) {
        if (m.run_id() == options.run_id && m.command() == command::kReady)
          ready.insert(m.sender());
      });
    }
  }
  if (stop) return kExitInterrupted;
  if (!radio) return fail("lost peer skyroute-channel: no radio map within the timeout");
  if (!ready.count("skyroute-world"))
    return fail("lost peer skyroute-world: not ready within the timeout");
  if (!waitForReaders(action_writer, options.lockstepReaders(), options.timeout(), stop) ||
      !waitForWriters(observation_reader, 1, options.timeout(), stop)) {
    return stop ? kExitInterrupted
                : fail("lost peer skyroute-world: not matched within the timeout");
  }

  const GridWorld world_model(run.scenario, *radio);
  LearnerBatch batch(run.scenario, world_model, learners, run.scenario.parallel_envs);
  logLine(kName, std::to_string(learners.size()) + " learners, " + std::to_string(batch.slots()) +
                     " environments per batch");

  DataWaiter waiter;
  waiter.attach(observation_reader);
  waiter.attach(control_reader);
  ActionBatch actions = batch.start();
  msg::ActionBatch action_message = toMsg(options.run_id, actions);
  action_writer->write(&action_message);
  long long actions_sent = 1, stats_sent = 0, policies_sent = 0;
  auto last_stats = std::chrono::steady_clock::now();
  while (!batch.finished()) {
    if (!waiter.wait(options.timeout(), stop)) {
      if (stop) return kExitInterrupted;
      return fail("lost peer skyroute-world: no observation for " +
                  std::to_string(options.timeout_s) + " s");
    }
    bool aborted = false;
    takeAll<msg::Control>(control_reader, [&](const msg::Control& m, const auto&) {
      if (m.run_id() == options.run_id && m.command() == command::kAbort) aborted = true;
    });
    if (aborted) return 1;
    takeAll<msg::ObservationBatch>(
        observation_reader, [&](const msg::ObservationBatch& m, const auto& info) {
          if (m.run_id() != options.run_id)
            return bad.record(topic::kObservation, "unknown run id", guidText(info));
          if (m.tick() != actions.tick || batch.finished()) {
            return bad.record(topic::kObservation, "step number out of order", guidText(info));
          }
          try {
            const ObservationBatch observations = fromMsg(m);
            if (observations.size() != batch.slots()) throw BadMessage("wrong batch size");
            actions = batch.step(observations);
          } catch (const std::exception& e) {
            return bad.record(topic::kObservation, e.what(), guidText(info));
          }
          if (!batch.finished()) {
            action_message = toMsg(options.run_id, actions);
            action_writer->write(&action_message);
            ++actions_sent;
          }
        });
    const auto now = std::chrono::steady_clock::now();
    if (now - last_stats > std::chrono::milliseconds(200) || batch.finished()) {
      stats_sent +=
          publishEpisodeStats(stats_writer, options.run_id, actions.tick, batch.takeFinished());
      last_stats = now;
    }
  }

  // Results: every learner's policy, then the exact optimum on the same radio map.
  for (const RunResult& result : batch.results(world_model)) {
    msg::Policy m = toPolicyMsg(options.run_id, result, run.scenario.grid);
    policy_writer->write(&m);
    ++policies_sent;
  }
  msg::Policy optimum =
      toPolicyMsg(options.run_id, planOptimal(run.scenario, world_model, 0), run.scenario.grid);
  policy_writer->write(&optimum);
  ++policies_sent;
  const eprosima::fastrtps::Duration_t ack_timeout(static_cast<std::int32_t>(options.timeout_s), 0);
  stats_writer->wait_for_acknowledgments(ack_timeout);
  policy_writer->wait_for_acknowledgments(ack_timeout);
  action_writer->wait_for_acknowledgments(ack_timeout);
  sendControl(control_writer, options.run_id, kName, command::kShutdown);
  control_writer->wait_for_acknowledgments(ack_timeout);
  logLine(kName, std::to_string(batch.episodesDone()) + " episodes in " +
                     std::to_string(actions.tick) + " ticks; " + bad.summary());
  // What was written, so a recording can be checked against it.
  logLine(kName, "sent: " + std::string(topic::kAction) + "=" + std::to_string(actions_sent) + " " +
                     topic::kEpisodeStats + "=" + std::to_string(stats_sent) + " " +
                     topic::kPolicy + "=" + std::to_string(policies_sent));
  return 0;
}

}  // namespace skyroute
