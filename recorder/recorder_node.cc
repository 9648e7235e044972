#include "recorder/recorder_node.h"

#include <chrono>
#include <cstring>
#include <ctime>
#include <fstream>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "idl/skyroute_runPubSubTypes.h"
#include "recorder/sqlite_run_storage.h"
#include "transport/control.h"
#include "transport/dds_node.h"
#include "transport/payload_codec.h"
#include "transport/process_support.h"
#include "transport/raw_type.h"

namespace skyroute {
namespace {

namespace dds = eprosima::fastdds::dds;
constexpr const char* kName = "skyroute-recorder";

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

std::int64_t nanoseconds(const eprosima::fastrtps::rtps::Time_t& t) {
  return static_cast<std::int64_t>(t.seconds()) * 1000000000LL + t.nanosec();
}

std::string isoNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

int runRecorderNode(const RecorderOptions& options) {
  SqliteRunWriter storage(options.out);  // fails now for an unwritable path
  storage.setMetadata("run_id", options.run_id);
  storage.setMetadata("version", SKYROUTE_VERSION);
  storage.setMetadata("started_at", isoNow());
  storage.setMetadata("domain", std::to_string(options.domain));
  if (!options.scenario_file.empty()) {
    storage.setMetadata("scenario_file", options.scenario_file);
    storage.setMetadata("scenario_yaml", readText(options.scenario_file));
  }

  DdsNode node(kName, options.domain, qosFilePath(options.qos_file));
  TopicDiscovery discovery;
  node.participant()->set_listener(&discovery);
  // A participant registers one type per name: the raw readers must not share theirs
  // with a typed writer, so the abort message goes out through a second participant.
  DdsNode control_node(std::string(kName) + "-control", options.domain,
                       qosFilePath(options.qos_file));
  auto* control_writer =
      control_node.makeWriter<msg::ControlPubSubType>(topic::kControl, profile::kRecords);

  struct Subscription {
    std::string topic;
    std::string type;
    dds::DataReader* reader;
  };
  std::vector<Subscription> subscriptions;
  std::set<std::string> subscribed;
  DataWaiter waiter;
  const auto& stop = stopRequested();
  long long stored = 0;
  bool shutdown_seen = false;
  auto shutdown_at = std::chrono::steady_clock::time_point::max();
  auto last_sample = std::chrono::steady_clock::now();
  int status = -1;
  // True when none of the run's writers is matched any more (our own control writer,
  // on the second participant, does not count).
  const auto runWritersGone = [&] {
    for (const Subscription& s : subscriptions) {
      dds::SubscriptionMatchedStatus matched;
      s.reader->get_subscription_matched_status(matched);
      const int own = s.topic == topic::kControl ? 1 : 0;
      if (matched.current_count > own) return false;
    }
    return true;
  };
  RawSample raw;
  dds::SampleInfo info;
  try {
    while (status < 0 && !stop) {
      for (const DiscoveredTopic& t : discovery.take()) {
        if (!subscribed.insert(t.name).second) continue;
        dds::TypeSupport type(new RawType(t.type));
        subscriptions.push_back(
            {t.name, t.type,
             node.makeReader(t.name, type,
                             t.transient_local ? "record_transient_local" : "record_volatile")});
        waiter.attach(subscriptions.back().reader);
        logLine(kName, "recording " + t.name + " (" + t.type + ")");
      }
      waiter.wait(std::chrono::milliseconds(50), stop);
      for (const Subscription& s : subscriptions) {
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
          storage.write(sample);
          ++stored;
          last_sample = std::chrono::steady_clock::now();
          if (s.topic == topic::kControl) {
            msg::Control control;
            if (decodePayload<msg::ControlPubSubType>(sample.payload, control) &&
                control.run_id() == options.run_id &&
                (control.command() == command::kShutdown || control.command() == command::kAbort)) {
              shutdown_seen = true;
              // The processes wait for our acknowledgements before they exit; give up
              // waiting for them only after the timeout.
              shutdown_at =
                  std::chrono::steady_clock::now() +
                  std::chrono::milliseconds(static_cast<long long>(options.timeout_s * 1000));
            }
          }
        }
      }
      const auto now = std::chrono::steady_clock::now();
      // After the shutdown, the run's processes leave once their last samples are
      // acknowledged by us; when no writer of theirs is left, everything is here.
      if (shutdown_seen && (runWritersGone() || now >= shutdown_at)) status = 0;
      if (!shutdown_seen && now - last_sample > std::chrono::milliseconds(static_cast<long long>(
                                                    options.timeout_s * 1000))) {
        logLine(kName,
                "no sample for " + std::to_string(options.timeout_s) + " s; the run is gone");
        status = kExitLostPeer;
      }
    }
    if (status == 0) {
      storage.setMetadata("ended_at", isoNow());
      storage.finish();
    } else {
      storage.commit();
    }
  } catch (const RunStorageError& e) {
    logLine(kName, std::string("storage failed: ") + e.what());
    sendControl(control_writer, options.run_id, kName, command::kAbort, e.what());
    control_writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
    return 4;
  }
  logLine(kName, std::to_string(stored) + " samples of " + std::to_string(subscriptions.size()) +
                     " topics stored in " + options.out +
                     (status == 0 ? " (complete)" : " (incomplete)"));
  return status < 0 ? kExitInterrupted : status;
}

}  // namespace skyroute
