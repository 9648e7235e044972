#include "cellular_channel/channel_node.h"

#include "cellular_channel/channel_model.h"
#include "cellular_channel/link_responder.h"
#include "idl/skyroute_runPubSubTypes.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "transport/control.h"
#include "transport/dds_node.h"
#include "transport/messages.h"
#include "transport/process_support.h"

namespace skyroute {

namespace {
constexpr const char* kName = "skyroute-channel";
}

int runChannelNode(const ProcessOptions& options) {
  const Scenario scenario = loadScenario(options.scenario_file);
  const auto model = makeChannelModel(scenario);
  const RadioMap radio = buildRadioMap(scenario, *model);

  DdsNode node(kName, options.domain, qosFilePath(options.qos_file));
  auto* radio_writer =
      node.makeWriter<msg::RadioMapPubSubType>(topic::kRadioMap, profile::kLatched);
  auto* query_reader =
      node.makeReader<msg::LinkQueryPubSubType>(topic::kLinkQuery, profile::kLockstep);
  auto* report_writer =
      node.makeWriter<msg::LinkReportPubSubType>(topic::kLinkReport, profile::kLockstep);
  auto* control_reader =
      node.makeReader<msg::ControlPubSubType>(topic::kControl, profile::kRecords);
  auto* control_writer =
      node.makeWriter<msg::ControlPubSubType>(topic::kControl, profile::kRecords);

  msg::RadioMap radio_message = toMsg(options.run_id, model->name(), radio);
  radio_writer->write(&radio_message);
  logLine(kName, "model " + model->name() + ", radio map of " +
                     std::to_string(radio.grid.cellCount()) + " cells published on domain " +
                     std::to_string(options.domain));

  const auto& stop = stopRequested();
  if (!waitForReaders(report_writer, options.lockstepReaders(), options.timeout(), stop)) {
    logLine(kName, "no world subscribed to link reports within the timeout");
    return stop ? kExitInterrupted : 3;
  }
  sendControl(control_writer, options.run_id, kName, command::kReady);

  BadMessages bad(kName);
  DataWaiter waiter;
  waiter.attach(query_reader);
  waiter.attach(control_reader);
  long long answered = 0;
  int status = -1;
  while (status < 0 && !stop) {
    if (!waiter.wait(options.timeout(), stop)) {
      if (stop) break;
      logLine(kName, "lost peer skyroute-world: no link query for " +
                         std::to_string(options.timeout_s) + " s");
      status = 3;
      break;
    }
    takeAll<msg::LinkQuery>(query_reader, [&](const msg::LinkQuery& m, const auto& info) {
      if (m.run_id() != options.run_id)
        return bad.record(topic::kLinkQuery, "unknown run id", guidText(info));
      try {
        msg::LinkReport reply = toMsg(options.run_id, answerLinkQuery(fromMsg(m), radio));
        report_writer->write(&reply);
        ++answered;
      } catch (const std::exception& e) {
        bad.record(topic::kLinkQuery, e.what(), guidText(info));
      }
    });
    if (const int end = takeEndOfRun(control_reader, options.run_id); end >= 0) status = end;
  }
  // After a normal end, every reader (the recorder too) must have what was sent before
  // the writer goes.
  if (status == 0) {
    report_writer->wait_for_acknowledgments(
        eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(options.timeout_s), 0));
  }
  logLine(kName, std::to_string(answered) + " link queries answered; " + bad.summary());
  return status < 0 ? kExitInterrupted : status;
}

}  // namespace skyroute
