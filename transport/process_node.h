// The skeleton of every skyroute DDS process, shaped as the Fast DDS examples are: the
// constructor makes the participant and the endpoints from the QoS profile
// (skyroute_qos.xml), `run()` waits for the peers and serves one handler per topic until
// the run ends, `stop()` ends it early. Every process gets the same handling around its
// own logic: samples of other runs and samples that fail their checks are counted and
// dropped (BadMessages), a silent peer is named and ends the process with
// kExitLostPeer, the control topic's ready / shutdown / abort are read in one place, and
// a heartbeat tells the launcher the main thread is alive (every wait below touches it).
#pragma once

#include <chrono>
#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "common/error.h"
#include "common/exit_status.h"
#include "idl/skyroute_runPubSubTypes.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "transport/control.h"
#include "transport/dds_node.h"
#include "transport/heartbeat.h"
#include "transport/messages.h"
#include "transport/process_options.h"
#include "transport/process_support.h"

namespace skyroute {

class ProcessNode {
 public:
  virtual ~ProcessNode() = default;
  ProcessNode(const ProcessNode&) = delete;
  ProcessNode& operator=(const ProcessNode&) = delete;

  // Runs the process's part of the run; returns an ExitStatus.
  int run();
  // Ends run() at its next wait (as SIGINT / SIGTERM do), with kExitInterrupted.
  void stop() { stopRequested().store(true); }

 protected:
  // `role` is the process role (transport/process_roles.h) it authenticates as with
  // --security.
  ProcessNode(const std::string& name, const char* role, const ProcessOptions& options);

  // The process's own run, from waiting for its peers to its last acknowledgement.
  virtual int serve() = 0;

  template <class PubSubType>
  eprosima::fastdds::dds::DataWriter* publish(const char* topic_name, const char* profile_name) {
    return dds_.makeWriter<PubSubType>(topic_name, profile_name);
  }

  // Every valid sample of this run on `topic_name` goes to `on_sample(message)`, which
  // may move from it; a sample of another run (dropped by the run id filter before it
  // takes a place in the reader's history), or one whose handler throws (BadMessage for a
  // failed check), is counted as bad, logged once per kind with its writer, and dropped.
  // A ComponentFailure passes:
  // the process ends.
  template <class PubSubType, class Handler>
  eprosima::fastdds::dds::DataReader* subscribe(const char* topic_name, const char* profile_name,
                                                Handler on_sample) {
    using Message = typename PubSubType::type;
    auto* reader = dds_.makeRunReader<PubSubType>(topic_name, profile_name, options_.run_id);
    waiter_.attach(reader);
    takers_.push_back([this, reader, topic_name, on_sample] {
      takeAll<Message>(reader, [&](Message& m, const auto& info) {
        try {
          on_sample(m);
        } catch (const ComponentFailure&) {
          throw;  // this process's own failure, not the sample's
        } catch (const std::exception& e) {
          bad_.record(topic_name, e.what(), guidText(info));
        }
      });
    });
    return reader;
  }

  enum class Wait { kDone, kTimedOut, kStopped };

  // Writes `sample`, retrying while the writer's history is full: a reader that died
  // without leaving (a stray process, a killed recorder) holds a keep-all writer until
  // its lease expires (3 s), and a write that gave up would lose a lockstep step. False
  // when stopped or after --timeout: the failure is logged with the topic, every wait of
  // the node then ends at once with it, and run() does not report success.
  template <class Message>
  [[nodiscard]] bool send(eprosima::fastdds::dds::DataWriter* writer, Message& sample) {
    const auto deadline = std::chrono::steady_clock::now() + options_.timeout();
    while (!writer->write(&sample)) {
      heartbeat_.touch();
      if (stopRequested() || std::chrono::steady_clock::now() > deadline) {
        failedWrite(writer, stopRequested() ? Wait::kStopped : Wait::kTimedOut);
        return false;
      }
      // Leave the writer to the DDS threads meanwhile: they answer the peers' heartbeats
      // and keep this participant's lease alive.
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return true;
  }

  // The exit status after a failed send: interrupted, or the lost peer it implies.
  int writeFailed();
  // Runs `attempt(slice)` in heartbeat-period slices until it succeeds, --timeout (or
  // `limit`) passes or the process is stopped; touches the heartbeat between slices.
  Wait inSlices(const std::function<bool(std::chrono::milliseconds)>& attempt,
                std::chrono::milliseconds limit);
  // Waits up to --timeout for data and hands every waiting sample to its handler.
  Wait serveOnce();
  // Serves until `done()` holds (checked after every pass), or nothing came for --timeout.
  Wait serveUntil(const std::function<bool()>& done);
  // Waits until `writer` has `readers` matched readers (the peer, and the recorder with
  // --expect-recorder), or `reader` has `writers` matched writers.
  Wait matched(eprosima::fastdds::dds::DataWriter* writer, int readers);
  Wait matched(eprosima::fastdds::dds::DataReader* reader, int writers);

  void sendControl(const char* command, const std::string& reason = "");
  // After a normal end every reader (the recorder too) must have what was sent: waits
  // for `writers` and the control writer, each up to `limit_s` (default --timeout).
  void awaitAcknowledgments(std::initializer_list<eprosima::fastdds::dds::DataWriter*> writers,
                            double limit_s = 0.0);
  // Waits until every reader has acknowledged all that `writer` sent, up to `limit`, in
  // heartbeat-period slices (inSlices).
  Wait acknowledged(eprosima::fastdds::dds::DataWriter* writer, std::chrono::milliseconds limit);
  // Waits up to --timeout for every reader to acknowledge all that `writer` sent, as a
  // send does when the writer is full: false (the failure logged as a send's) otherwise.
  [[nodiscard]] bool caughtUp(eprosima::fastdds::dds::DataWriter* writer);
  // Names the peer that did not answer in the log (and aborts the run on the control
  // topic when abortsOnLostPeer(), so the others stop at once); returns kExitLostPeer.
  int lostPeer(const std::string& why);
  // The processes that drive a run (the learner, a federation's learners and aggregator)
  // abort it when they lose a peer; the others only leave.
  void abortsOnLostPeer() { aborts_on_lost_peer_ = true; }
  // The status for a wait that did not get what it waited for: kExitInterrupted when
  // stopped, else lostPeer(why).
  int notDone(Wait wait, const std::string& why);

  // Keeps the channel's radio map for `grid` in radio_ once it comes (latched topic).
  void subscribeRadioMap(const Grid& grid);
  std::optional<RadioMap> radio_;
  bool radio_answers_ = false;  // the channel's answers are radio_'s (RadioMap.answers_from_map)
  void log(const std::string& line) const { logLine(name_, line); }
  // The bad messages so far, samples of other runs included, in one line.
  std::string badSummary();

  // Who said "ready" on the control topic, and how the run ended when it did:
  // kExitOk on shutdown, kExitFailed on abort.
  const std::set<std::string>& readyPeers() const { return ready_; }
  // Who said "finished" (a federation's learners, to the aggregator).
  const std::set<std::string>& finishedPeers() const { return finished_; }
  std::optional<int> endOfRun() const { return end_of_run_; }

  const std::string name_;
  const ProcessOptions& options_;
  DdsNode dds_;
  Heartbeat heartbeat_;  // nodes report their tick and their long steps (Heartbeat::Busy)
  BadMessages bad_;

 private:
  void failedWrite(eprosima::fastdds::dds::DataWriter* writer, Wait why);
  std::optional<Wait> unsent_;  // the first write that failed, and why
  bool aborts_on_lost_peer_ = false;
  // Counts what the run id filters dropped since the last call as bad messages.
  void countForeignSamples();

  DataWaiter waiter_;
  std::vector<std::function<void()>> takers_;
  std::map<std::string, std::uint64_t> foreign_counted_;  // per topic
  std::chrono::steady_clock::time_point foreign_checked_;
  eprosima::fastdds::dds::DataWriter* control_writer_ = nullptr;
  std::set<std::string> ready_, finished_;
  std::optional<int> end_of_run_;
};

}  // namespace skyroute
