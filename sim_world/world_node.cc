#include "sim_world/world_node.h"

#include <optional>

#include "idl/skyroute_runPubSubTypes.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "learner/learner_batch.h"
#include "sim_world/world_batch.h"
#include "transport/control.h"
#include "transport/dds_node.h"
#include "transport/messages.h"
#include "transport/process_support.h"

namespace skyroute {

namespace {
constexpr const char* kName = "skyroute-world";
}

int runWorldNode(const ProcessOptions& options) {
  const RunSpec run = resolveRun(options);
  const auto slot_seeds =
      slotSeeds(learnerSlots(run.algorithms, run.seeds), run.scenario.parallel_envs);

  DdsNode node(kName, options.domain, qosFilePath(options.qos_file));
  auto* radio_reader =
      node.makeReader<msg::RadioMapPubSubType>(topic::kRadioMap, profile::kLatched);
  auto* action_reader =
      node.makeReader<msg::ActionBatchPubSubType>(topic::kAction, profile::kLockstep);
  auto* query_writer =
      node.makeWriter<msg::LinkQueryPubSubType>(topic::kLinkQuery, profile::kLockstep);
  auto* report_reader =
      node.makeReader<msg::LinkReportPubSubType>(topic::kLinkReport, profile::kLockstep);
  auto* observation_writer =
      node.makeWriter<msg::ObservationBatchPubSubType>(topic::kObservation, profile::kLockstep);
  auto* control_reader =
      node.makeReader<msg::ControlPubSubType>(topic::kControl, profile::kRecords);
  auto* control_writer =
      node.makeWriter<msg::ControlPubSubType>(topic::kControl, profile::kRecords);

  const auto& stop = stopRequested();
  BadMessages bad(kName);
  std::optional<RadioMap> radio;
  {
    DataWaiter waiter;
    waiter.attach(radio_reader);
    while (!radio && waiter.wait(options.timeout(), stop)) {
      takeAll<msg::RadioMap>(radio_reader, [&](const msg::RadioMap& m, const auto& info) {
        if (m.run_id() != options.run_id)
          return bad.record(topic::kRadioMap, "unknown run id", guidText(info));
        try {
          radio = fromMsg(m, run.scenario.grid);
          logLine(kName, "radio map from channel model " + m.model());
        } catch (const BadMessage& e) {
          bad.record(topic::kRadioMap, e.what(), guidText(info));
        }
      });
    }
  }
  if (!radio) {
    if (stop) return kExitInterrupted;
    logLine(kName, "lost peer skyroute-channel: no radio map within " +
                       std::to_string(options.timeout_s) + " s");
    return 3;
  }
  const GridWorld prototype(run.scenario, *radio);
  WorldBatch worlds(prototype, slot_seeds);

  if (!waitForReaders(query_writer, options.lockstepReaders(), options.timeout(), stop) ||
      !waitForReaders(observation_writer, options.lockstepReaders(), options.timeout(), stop)) {
    if (stop) return kExitInterrupted;
    logLine(kName, "lost peer: the channel or the learner did not subscribe within the timeout");
    return 3;
  }
  sendControl(control_writer, options.run_id, kName, command::kReady);
  logLine(kName, std::to_string(worlds.slots()) + " environments ready");

  DataWaiter waiter;
  waiter.attach(action_reader);
  waiter.attach(report_reader);
  waiter.attach(control_reader);
  std::uint32_t next_action_tick = 0;
  bool query_pending = false;
  std::uint32_t pending_tick = 0;
  long long steps = 0;
  int status = -1;
  while (status < 0 && !stop) {
    if (!waiter.wait(options.timeout(), stop)) {
      if (stop) break;
      logLine(kName, std::string("lost peer ") +
                         (query_pending ? "skyroute-channel: no link report"
                                        : "skyroute-learner: no action") +
                         " for " + std::to_string(options.timeout_s) + " s");
      status = 3;
      break;
    }
    takeAll<msg::ActionBatch>(action_reader, [&](const msg::ActionBatch& m, const auto& info) {
      if (m.run_id() != options.run_id)
        return bad.record(topic::kAction, "unknown run id", guidText(info));
      if (query_pending || m.tick() != next_action_tick) {
        return bad.record(topic::kAction, "step number out of order", guidText(info));
      }
      try {
        msg::LinkQuery query = toMsg(options.run_id, worlds.begin(fromMsg(m)));
        query_writer->write(&query);
        query_pending = true;
        pending_tick = m.tick();
      } catch (const std::exception& e) {
        bad.record(topic::kAction, e.what(), guidText(info));
      }
    });
    takeAll<msg::LinkReport>(report_reader, [&](const msg::LinkReport& m, const auto& info) {
      if (m.run_id() != options.run_id)
        return bad.record(topic::kLinkReport, "unknown run id", guidText(info));
      if (!query_pending || m.tick() != pending_tick) {
        return bad.record(topic::kLinkReport, "step number out of order", guidText(info));
      }
      try {
        const LinkReport report = fromMsg(m);
        if (report.serving_site.size() != worlds.slots()) throw BadMessage("wrong batch size");
        msg::ObservationBatch out = toMsg(options.run_id, worlds.finish(report));
        observation_writer->write(&out);
        query_pending = false;
        next_action_tick = pending_tick + 1;
        steps += static_cast<long long>(worlds.slots());
      } catch (const std::exception& e) {
        bad.record(topic::kLinkReport, e.what(), guidText(info));
      }
    });
    if (const int end = takeEndOfRun(control_reader, options.run_id); end >= 0) status = end;
  }
  // After a normal end, every reader (the recorder too) must have what was sent before
  // the writers go.
  const eprosima::fastrtps::Duration_t ack_timeout(static_cast<std::int32_t>(options.timeout_s), 0);
  if (status == 0) {
    query_writer->wait_for_acknowledgments(ack_timeout);
    observation_writer->wait_for_acknowledgments(ack_timeout);
  }
  logLine(kName, std::to_string(next_action_tick) + " ticks, " + std::to_string(steps) +
                     " slot steps; " + bad.summary());
  return status < 0 ? kExitInterrupted : status;
}

}  // namespace skyroute
