#include "transport/process_node.h"

#include "transport/participant_security.h"

namespace skyroute {

ProcessNode::ProcessNode(const std::string& name, const char* role, const ProcessOptions& options)
    : name_(name),
      options_(options),
      dds_(name, options.domain, qosFilePath(options.qos_file), nullptr, options.run_id,
           {options.security_dir, role}, options.peerTimeout()),
      heartbeat_(dds_, options.run_id, name),
      bad_(name) {
  if (!options.security_dir.empty()) {
    const std::string ca = roleFiles(options.security_dir, role).identity_ca;
    log(std::string(kIdentityLogLine) + identityFingerprint(ca) + " (" + ca + ")");
  }
  control_writer_ = publish<msg::ControlPubSubType>(topic::kControl, profile::kRecords);
  auto* control_reader = dds_.makeRunReader<msg::ControlPubSubType>(
      topic::kControl, profile::kRecords, options.run_id);
  waiter_.attach(control_reader);
  takers_.push_back([this, control_reader] {
    takeAll<msg::Control>(control_reader, [&](const msg::Control& m, const auto&) {
      if (m.command() == command::kReady) ready_.insert(m.sender());
      if (m.command() == command::kFinished) finished_.insert(m.sender());
      if (m.command() == command::kShutdown && !end_of_run_) end_of_run_ = kExitOk;
      if (m.command() == command::kAbort && !end_of_run_) end_of_run_ = kExitFailed;
    });
  });
}

int ProcessNode::run() {
  int status = serve();
  // The last write of a run (a policy, the shutdown) may fail after serve's waits.
  if (status == kExitOk && unsent_) status = writeFailed();
  heartbeat_.finishing();
  return status;
}

int ProcessNode::writeFailed() {
  return notDone(unsent_.value_or(Wait::kTimedOut), "a sample was not written");
}

void ProcessNode::failedWrite(eprosima::fastdds::dds::DataWriter* writer, Wait why) {
  log("could not write " + std::string(writer->get_topic()->get_name()) +
      (why == Wait::kStopped ? ": stopped"
                             : ": no room within --timeout (a reader stopped acknowledging)"));
  if (!unsent_) unsent_ = why;
}

ProcessNode::Wait ProcessNode::inSlices(
    const std::function<bool(std::chrono::milliseconds)>& attempt,
    std::chrono::milliseconds limit) {
  using Clock = std::chrono::steady_clock;
  const auto& stop = stopRequested();
  const auto deadline = Clock::now() + limit;
  while (!stop) {
    if (unsent_) return *unsent_;
    heartbeat_.touch();
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) return Wait::kTimedOut;
    if (attempt(std::min<std::chrono::milliseconds>(left, heartbeat::kPeriod))) {
      heartbeat_.touch();
      return Wait::kDone;
    }
  }
  return Wait::kStopped;
}

ProcessNode::Wait ProcessNode::serveOnce() {
  const auto& stop = stopRequested();
  const Wait w =
      inSlices([&](auto slice) { return waiter_.wait(slice, stop); }, options_.timeout());
  if (w != Wait::kDone) return w;
  for (const auto& take : takers_) take();
  if (std::chrono::steady_clock::now() - foreign_checked_ > heartbeat::kPeriod)
    countForeignSamples();
  return Wait::kDone;
}

void ProcessNode::countForeignSamples() {
  foreign_checked_ = std::chrono::steady_clock::now();
  for (const ForeignSamples& f : dds_.foreignSamples()) {
    // Control messages of other runs are not bad, just someone else's.
    if (f.topic == topic::kControl) continue;
    std::uint64_t& counted = foreign_counted_[f.topic];
    bad_.record(f.topic, "unknown run id", f.first_writer, f.count - counted);
    counted = f.count;
  }
}

std::string ProcessNode::badSummary() {
  countForeignSamples();
  return bad_.summary();
}

ProcessNode::Wait ProcessNode::serveUntil(const std::function<bool()>& done) {
  while (!done()) {
    if (const Wait w = serveOnce(); w != Wait::kDone) return w;
  }
  return Wait::kDone;
}

ProcessNode::Wait ProcessNode::matched(eprosima::fastdds::dds::DataWriter* writer, int readers) {
  const auto& stop = stopRequested();
  return inSlices([&](auto slice) { return waitForReaders(writer, readers, slice, stop); },
                  options_.timeout());
}

ProcessNode::Wait ProcessNode::matched(eprosima::fastdds::dds::DataReader* reader, int writers) {
  const auto& stop = stopRequested();
  return inSlices([&](auto slice) { return waitForWriters(reader, writers, slice, stop); },
                  options_.timeout());
}

void ProcessNode::sendControl(const char* command, const std::string& reason) {
  skyroute::sendControl(control_writer_, options_.run_id, name_, command, reason);
}

void ProcessNode::awaitAcknowledgments(
    std::initializer_list<eprosima::fastdds::dds::DataWriter*> writers, double limit_s) {
  const auto limit = std::chrono::milliseconds(
      static_cast<long long>((limit_s > 0.0 ? limit_s : options_.timeout_s) * 1000.0));
  std::vector<eprosima::fastdds::dds::DataWriter*> all(writers);
  all.push_back(control_writer_);
  for (auto* writer : all) acknowledged(writer, limit);
}

ProcessNode::Wait ProcessNode::acknowledged(eprosima::fastdds::dds::DataWriter* writer,
                                            std::chrono::milliseconds limit) {
  return inSlices(
      [writer](std::chrono::milliseconds slice) {
        const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(slice).count();
        return writer->wait_for_acknowledgments(
                   eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(ns / 1000000000),
                                                  static_cast<std::uint32_t>(ns % 1000000000))) ==
               eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
      },
      limit);
}

bool ProcessNode::caughtUp(eprosima::fastdds::dds::DataWriter* writer) {
  const Wait w = acknowledged(writer, options_.timeout());
  if (w != Wait::kDone) failedWrite(writer, w);
  return w == Wait::kDone;
}

int ProcessNode::lostPeer(const std::string& why) {
  log("lost peer " + why);
  if (aborts_on_lost_peer_) {
    sendControl(command::kAbort, "lost peer " + why);
    awaitAcknowledgments({}, /*limit_s=*/1.0);
  }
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
                                       radio_answers_ = m.answers_from_map() != 0;
                                       log("radio map from channel model " + m.model() +
                                           (radio_answers_ ? ", its answers the map's" : ""));
                                     });
}

}  // namespace skyroute
