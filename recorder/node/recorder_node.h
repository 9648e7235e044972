// The recorder process (skyroute-recorder): joins a run's DDS domain, subscribes to every
// topic it discovers with the raw type (no per-type code), and stores each sample with
// its writer, sequence number and timestamps through the RunWriter it is handed (it knows
// no SQL). It ends with the run's shutdown, marking the file complete; a storage failure
// is reported at once, on the control topic too, so the launcher stops the run.
//
// It has the shape of the other processes (constructor makes the endpoints, run(),
// stop()) without ProcessNode's fixed topic list: its readers come from discovery, and
// its control writer and its heartbeat live on a second participant, because a
// participant registers one type per name and the raw readers own the names. Heartbeats
// are the one topic it does not record: they say how a process fares, not what it did.
#pragma once

#include <chrono>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "recorder/run_storage.h"
#include "transport/dds_node.h"
#include "transport/heartbeat.h"

namespace skyroute {

struct RecorderOptions {
  std::string out;  // the run file to create
  std::string run_id = "run";
  int domain = 0;
  std::string qos_file;         // empty: qosFilePath()
  std::string security_dir;     // DDS Security as the recorder role; empty: off
  std::string scenario_file;    // stored in the run file when given
  double timeout_s = 30.0;      // longest silence before giving up
  double peer_timeout_s = 3.0;  // its DDS lease (launch --peer-timeout)
  // What to record (transport/topic_selection.h): only `topics` when given, less those
  // `exclude` finds; empty: every topic but the heartbeat.
  std::vector<std::string> topics;
  std::string exclude;
};

class TopicDiscovery;

class RecorderNode {
 public:
  RecorderNode(const RecorderOptions& options, RunWriter& storage);
  ~RecorderNode();
  // Records until the run's writers are gone after its shutdown; returns an ExitStatus
  // (kExitStorageFailed when the writer failed, after telling the run).
  int run();
  void stop();

 private:
  struct Subscription {
    std::string topic;
    std::string type;
    eprosima::fastdds::dds::DataReader* reader;
  };
  void subscribeDiscovered();
  void storeWaiting();
  void noteEndOfRun(const StoredSample& sample);
  bool runWritersGone() const;
  int finish(int status);

  const RecorderOptions& options_;
  RunWriter& storage_;
  std::unique_ptr<TopicDiscovery> discovery_;  // before node_: it hears node_'s discovery
  DdsNode node_;
  DdsNode control_node_;
  Heartbeat heartbeat_;  // on control_node_; its tick is the number of samples stored
  eprosima::fastdds::dds::DataWriter* control_writer_;
  std::vector<Subscription> subscriptions_;
  std::set<std::string> subscribed_;
  DataWaiter waiter_;
  long long stored_ = 0;
  bool shutdown_seen_ = false;
  std::chrono::steady_clock::time_point shutdown_deadline_;
  std::chrono::steady_clock::time_point last_sample_;
};

// The metadata a run file starts with: run id, version, start time, domain, scenario.
void storeRunMetadata(RunWriter& storage, const RecorderOptions& options, const char* version);

}  // namespace skyroute
