// The launcher's view of a distributed run while it runs: the records its processes
// publish (policies, episode counts, the channel model, the control topic) and the
// processes themselves, watched three ways: their exit status, their DDS participant's
// lease, and their heartbeats (launcher/heartbeat_watch.h). Only participants and beats
// that carry the run's id count, so a stray process or another run on the same domain
// is never taken for one of ours. Every check throws RunFailed naming the process.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "launcher/heartbeat_watch.h"
#include "launcher/run_failed.h"
#include "launcher/supervisor.h"
#include "results/run_accumulator.h"
#include "results/run_contents.h"
#include "transport/dds_node.h"

namespace skyroute {

class PeerWatch;

class RunWatch {
 public:
  // `step_limit`: the longest a process may take to start or to do one long step;
  // `complete`: whether the run's contents hold every result it is to give.
  // `security`: the deployment the launcher role joins with; empty: off.
  // `limits.silence` (--peer-timeout) is also the launcher's DDS lease.
  RunWatch(int domain, std::string run_id, std::vector<std::unique_ptr<ChildProcess>>& children,
           WatchLimits limits, std::function<bool(const RunContents&)> complete,
           const std::string& security = "");
  ~RunWatch();

  // From now on a secured start that stalls for `window` (HeartbeatWatch::startStalled)
  // throws StartStalled, until the world says it is ready (a lockstep run's start).
  void restartStalledStart(std::chrono::milliseconds window) { start_stall_window_ = window; }
  // Every child started so far is watched from now on.
  void watchStarted();
  // The lines to print since the last call: a process gone quiet, one heard again.
  std::vector<std::string> takeNotices();
  // Takes what arrived; true once every process has exited cleanly.
  bool poll(std::atomic<long long>& episodes_done);
  // Waits a moment for records still in flight; throws when a policy stays missing.
  void awaitEveryPolicy();

  RunContents& run() { return records_.contents(); }
  // The launcher's participant, for a run's own topics (a fleet's plan and samples).
  DdsNode& node() { return node_; }
  bool shutdownSeen() const { return shutdown_seen_; }
  // Why the recorder failed after the learner had ended the run (the results stand, the
  // run file is incomplete); nothing when it did not.
  const std::optional<std::string>& recordingFailure() const { return recording_failure_; }

 private:
  void takePolicies();
  void takeRecords(std::atomic<long long>& episodes_done);
  void checkPeers();
  // A secured process not heard from whose log names another identity CA than the
  // launcher's: its role folder is of another deployment (on its host), and it will
  // never authenticate. Named at once instead of after --timeout.
  void checkDeployments();
  void checkStart();
  bool allExited();
  ChildProcess* runningChild(const std::string& name);
  // A recorder that fails (aborts, exits badly, stops answering) fails the run, unless
  // the learner had ended it with every result: then only the recording is lost.
  void recorderFailed(const std::string& what);
  // The learner (a federation's aggregator) exited cleanly: it ended the run.
  bool learnerEnded();

  std::function<bool(const RunContents&)> complete_;
  std::unique_ptr<PeerWatch> peers_;  // before node_: it hears node_'s discovery
  DdsNode node_;
  std::string run_id_;
  std::vector<std::unique_ptr<ChildProcess>>& children_;
  HeartbeatWatch beats_;
  eprosima::fastdds::dds::DataReader* policy_reader_;
  eprosima::fastdds::dds::DataReader* stats_reader_;
  eprosima::fastdds::dds::DataReader* control_reader_;
  eprosima::fastdds::dds::DataReader* radio_reader_;
  eprosima::fastdds::dds::DataReader* heartbeat_reader_;
  RunAccumulator records_;  // the run's policies and channel model as they arrive
  std::string identity_;    // the launcher's identity CA fingerprint; empty: unsecured
  std::set<std::string> same_deployment_;  // processes whose log showed the launcher's
  bool shutdown_seen_ = false;
  std::optional<std::chrono::milliseconds> start_stall_window_;  // none: not watched
  bool world_ready_ = false;                                     // the lockstep run has begun
  std::optional<std::string> abort_reason_;  // the first process to give up, and why
  std::string abort_sender_;
  std::optional<std::string> recording_failure_;
};

}  // namespace skyroute
