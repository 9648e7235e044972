#include "transport/process_node.h"

namespace skyroute {

ProcessNode::ProcessNode(const char* name, const ProcessOptions& options)
    : name_(name),
      options_(options),
      dds_(name, options.domain, qosFilePath(options.qos_file), nullptr, options.run_id),
      bad_(name) {
  control_writer_ = publish<msg::ControlPubSubType>(topic::kControl, profile::kRecords);
  auto* control_reader =
      dds_.makeReader<msg::ControlPubSubType>(topic::kControl, profile::kRecords);
  waiter_.attach(control_reader);
  // Control messages of other runs are not bad, just someone else's.
  takers_.push_back([this, control_reader] {
    takeAll<msg::Control>(control_reader, [&](const msg::Control& m, const auto&) {
      if (m.run_id() != options_.run_id) return;
      if (m.command() == command::kReady) ready_.insert(m.sender());
      if (m.command() == command::kShutdown && !end_of_run_) end_of_run_ = kExitOk;
      if (m.command() == command::kAbort && !end_of_run_) end_of_run_ = kExitFailed;
    });
  });
}

int ProcessNode::run() {
  return serve();
}

ProcessNode::Wait ProcessNode::serveOnce() {
  const auto& stop = stopRequested();
  const bool data = waiter_.wait(options_.timeout(), stop);
  if (stop) return Wait::kStopped;
  if (!data) return Wait::kTimedOut;
  for (const auto& take : takers_) take();
  return Wait::kDone;
}

ProcessNode::Wait ProcessNode::serveUntil(const std::function<bool()>& done) {
  while (!done()) {
    if (const Wait w = serveOnce(); w != Wait::kDone) return w;
  }
  return Wait::kDone;
}

ProcessNode::Wait ProcessNode::matched(eprosima::fastdds::dds::DataWriter* writer, int readers) {
  const auto& stop = stopRequested();
  if (waitForReaders(writer, readers, options_.timeout(), stop)) return Wait::kDone;
  return stop ? Wait::kStopped : Wait::kTimedOut;
}

ProcessNode::Wait ProcessNode::matched(eprosima::fastdds::dds::DataReader* reader, int writers) {
  const auto& stop = stopRequested();
  if (waitForWriters(reader, writers, options_.timeout(), stop)) return Wait::kDone;
  return stop ? Wait::kStopped : Wait::kTimedOut;
}

void ProcessNode::sendControl(const char* command, const std::string& reason) {
  skyroute::sendControl(control_writer_, options_.run_id, name_, command, reason);
}

void ProcessNode::awaitAcknowledgments(
    std::initializer_list<eprosima::fastdds::dds::DataWriter*> writers, double limit_s) {
  const eprosima::fastrtps::Duration_t timeout(
      static_cast<std::int32_t>(limit_s > 0.0 ? limit_s : options_.timeout_s), 0);
  for (auto* writer : writers) writer->wait_for_acknowledgments(timeout);
  control_writer_->wait_for_acknowledgments(timeout);
}

int ProcessNode::lostPeer(const std::string& why) {
  log("lost peer " + why);
  return kExitLostPeer;
}

int ProcessNode::notDone(Wait wait, const std::string& why) {
  return wait == Wait::kStopped ? kExitInterrupted : lostPeer(why);
}

void ProcessNode::subscribeRadioMap(const Grid& grid) {
  subscribe<msg::RadioMapPubSubType>(topic::kRadioMap, profile::kLatched,
                                     [this, grid](const msg::RadioMap& m) {
                                       if (radio_) return;
                                       radio_ = fromMsg(m, grid);
                                       log("radio map from channel model " + m.model());
                                     });
}

}  // namespace skyroute
