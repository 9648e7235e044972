#include "recorder/node/recorder_node.h"

#include <ctime>
#include <mutex>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "common/exit_status.h"
#include "common/file_io.h"
#include "common/seeds.h"
#include "common/utc_time.h"
#include "idl/skyroute_runPubSubTypes.h"
#include "transport/control.h"
#include "transport/payload_codec.h"
#include "transport/process_support.h"
#include "transport/raw_type.h"
#include "transport/topic_selection.h"

namespace skyroute {

namespace dds = eprosima::fastdds::dds;

namespace {

constexpr const char* kName = "skyroute-recorder";

std::int64_t nanoseconds(const eprosima::fastrtps::rtps::Time_t& t) {
  return static_cast<std::int64_t>(t.seconds()) * 1000000000LL + t.nanosec();
}

std::string isoNow() {
  return utcText(std::time(nullptr));
}

}  // namespace

struct DiscoveredTopic {
  std::string name;
  std::string type;
  bool transient_local;
};

// Collects newly discovered writers' topics; readers are made on the main thread.
class TopicDiscovery : public dds::DomainParticipantListener {
 public:
  void on_publisher_discovery(dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    std::lock_guard<std::mutex> lock(mutex_);
    found_.push_back({info.info.topicName().to_string(), info.info.typeName().to_string(),
                      info.info.m_qos.m_durability.kind != dds::VOLATILE_DURABILITY_QOS});
  }
  std::vector<DiscoveredTopic> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::exchange(found_, {});
  }

 private:
  std::mutex mutex_;
  std::vector<DiscoveredTopic> found_;
};

void storeRunMetadata(RunWriter& storage, const RecorderOptions& options, const char* version) {
  storage.setMetadata("run_id", options.run_id);
  storage.setMetadata("version", version);
  storage.setMetadata("started_at", isoNow());
  storage.setMetadata("domain", std::to_string(options.domain));
  if (!options.scenario_file.empty()) {
    storage.setMetadata("scenario_file", options.scenario_file);
    storage.setMetadata("scenario_yaml", readFile(options.scenario_file).value_or(""));
  }
  const std::string topics = joinNames(options.topics);
  if (!topics.empty()) storage.setMetadata("record_topics", topics);
  const std::string exclude = effectiveExclude(options.topics, options.exclude);
  if (!exclude.empty()) storage.setMetadata("record_exclude", exclude);
}

namespace {

std::chrono::milliseconds leaseOf(const RecorderOptions& options) {
  return std::chrono::milliseconds(static_cast<long long>(options.peer_timeout_s * 1000.0));
}

}  // namespace

RecorderNode::RecorderNode(const RecorderOptions& options, RunWriter& storage)
    : options_(options),
      storage_(storage),
      discovery_(std::make_unique<TopicDiscovery>()),
      node_(kName, options.domain, qosFilePath(options.qos_file), discovery_.get(), options.run_id,
            {options.security_dir, "recorder"}, leaseOf(options)),
      control_node_(std::string(kName) + "-control", options.domain, qosFilePath(options.qos_file),
                    nullptr, options.run_id, {options.security_dir, "recorder"}, leaseOf(options)),
      heartbeat_(control_node_, options.run_id, kName) {
  control_writer_ =
      control_node_.makeWriter<msg::ControlPubSubType>(topic::kControl, profile::kRecords);
  last_sample_ = std::chrono::steady_clock::now();
}

RecorderNode::~RecorderNode() = default;

void RecorderNode::stop() {
  stopRequested().store(true);
}

void RecorderNode::subscribeDiscovered() {
  for (const DiscoveredTopic& t : discovery_->take()) {
    if (!subscribed_.insert(t.name).second) continue;
    if (!recordsTopic(options_.topics, options_.exclude, t.name)) {
      logLine(kName, "not recording " + t.name + " (--topics / --exclude)");
      continue;
    }
    dds::TypeSupport type = rawTypeFor(t.type);
    // Only the run's samples: a foreign writer on the domain neither floods the file nor
    // holds the run's keep-all writers back through a recorder busy with its samples.
    const char* profile = type->m_isGetKeyDefined ? "record_keyed"
                          : t.transient_local     ? "record_transient_local"
                                                  : "record_volatile";
    auto* reader = node_.makeRunReader(t.name, type, profile, options_.run_id);
    subscriptions_.push_back({t.name, t.type, reader});
    waiter_.attach(reader);
    logLine(kName, "recording " + t.name + " (" + t.type + ")");
  }
}

void RecorderNode::noteEndOfRun(const StoredSample& sample) {
  msg::Control control;
  if (!decodePayload<msg::ControlPubSubType>(sample.payload, control) ||
      control.run_id() != options_.run_id ||
      (control.command() != command::kShutdown && control.command() != command::kAbort)) {
    return;
  }
  shutdown_seen_ = true;
  // The processes wait for our acknowledgements before they exit; give up waiting for
  // them only after the timeout.
  shutdown_deadline_ = std::chrono::steady_clock::now() +
                       std::chrono::milliseconds(static_cast<long long>(options_.timeout_s * 1000));
}

void RecorderNode::storeWaiting() {
  RawSample raw;
  dds::SampleInfo info;
  for (const Subscription& s : subscriptions_) {
    while (s.reader->take_next_sample(&raw, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      StoredSample sample;
      sample.topic = s.topic;
      sample.type = s.type;
      sample.payload = std::move(raw.bytes);
      sample.writer_guid = guidText(info);
      sample.sequence =
          static_cast<std::int64_t>(info.sample_identity.sequence_number().to64long());
      sample.source_time_ns = nanoseconds(info.source_timestamp);
      sample.receive_time_ns = nanoseconds(info.reception_timestamp);
      if (s.topic == topic::kControl) noteEndOfRun(sample);
      storage_.write(std::move(sample));
      ++stored_;
      // A lagging recorder may find thousands waiting: each one stored is progress.
      heartbeat_.touch();
      heartbeat_.tick(static_cast<std::uint64_t>(stored_));
      last_sample_ = std::chrono::steady_clock::now();
    }
  }
}

// True when none of the run's writers is matched any more (our own control writer, on
// the second participant, does not count).
bool RecorderNode::runWritersGone() const {
  for (const Subscription& s : subscriptions_) {
    dds::SubscriptionMatchedStatus matched;
    s.reader->get_subscription_matched_status(matched);
    const int own = s.topic == topic::kControl ? 1 : 0;
    if (matched.current_count > own) return false;
  }
  return true;
}

int RecorderNode::run() {
  const auto& stop = stopRequested();
  const auto silence = std::chrono::milliseconds(static_cast<long long>(options_.timeout_s * 1000));
  try {
    while (!stop) {
      heartbeat_.touch();
      subscribeDiscovered();
      waiter_.wait(std::chrono::milliseconds(50), stop);
      storeWaiting();
      const auto now = std::chrono::steady_clock::now();
      // After the shutdown, the run's processes leave once their last samples are
      // acknowledged by us; when no writer of theirs is left, everything is here.
      if (shutdown_seen_ && (runWritersGone() || now >= shutdown_deadline_)) return finish(kExitOk);
      if (!shutdown_seen_ && now - last_sample_ > silence) {
        logLine(kName,
                "no sample for " + std::to_string(options_.timeout_s) + " s; the run is gone");
        return finish(kExitLostPeer);
      }
    }
    return finish(kExitInterrupted);
  } catch (const RunStorageError& e) {
    logLine(kName, std::string("storage failed: ") + e.what());
    sendControl(control_writer_, options_.run_id, kName, command::kAbort, e.what());
    control_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
    return kExitStorageFailed;
  }
}

int RecorderNode::finish(int status) {
  heartbeat_.finishing();
  if (status == kExitOk) {
    storage_.setMetadata("ended_at", isoNow());
    storage_.finish();
  } else {
    storage_.commit();
  }
  logLine(kName, std::to_string(stored_) + " samples of " + std::to_string(subscriptions_.size()) +
                     " topics stored in " + options_.out +
                     (status == kExitOk ? " (complete)" : " (incomplete)"));
  return status;
}

}  // namespace skyroute
