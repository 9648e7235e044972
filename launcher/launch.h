// `skyroute launch`: starts skyroute-channel, skyroute-world and skyroute-learner (and
// skyroute-recorder with --record) for one run on a DDS domain of its own, supervises
// them, and collects the learners' policies from the policy topic into the same
// Experiment an in-process run gives. A federation (learning.federation.learners or
// --learners K above 1) is skyroute-channel, K skyroute-learner --learner-index (each
// flying its own environments) and skyroute-aggregator instead (federated/node/). A process that
// exits badly, stops answering or aborts the run stops every other one, and is named.
// A secured run's start that stalls (launcher/heartbeat_watch.h, startStalled) starts
// every process again, up to three starts in all.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/run_result.h"
#include "common/scenario.h"
#include "launcher/run_failed.h"
#include "results/run_contents.h"
#include "run_request/run_request.h"

namespace skyroute {

class ChildProcess;

struct LaunchOptions;
// The run the options ask for, as requestRun reads it.
RunAsked runAsked(const LaunchOptions& options);

struct LaunchOptions {
  // The run, as requestRun reads it (run_request/run_request.h).
  std::string scenario;  // path of the scenario YAML
  std::string algorithms = kDefaultAlgorithms;
  std::string seeds;        // empty: the scenario's
  int parallel_envs = 0;    // 0: the scenario's
  int learners = 0;         // a federation's learners; 0: the scenario's
  std::string out;          // where the logs go (out/logs); empty: a temporary folder
  int domain = -1;          // -1: reserved per run on this machine
  std::string run_id;       // empty: chosen per run
  double timeout_s = 30.0;  // longest wait for a peer
  // How long a silent process is waited for (every participant's DDS lease, and the
  // launcher's heartbeat limit) before it is named as lost; 0: kDefaultPeerTimeout on
  // one host, kDefaultHostsPeerTimeout when a process runs --via another.
  double peer_timeout_s = 0.0;
  std::string channel_exe;     // empty: skyroute-channel beside this binary
  std::string aggregator_exe;  // a federation's; empty: skyroute-aggregator beside this binary
  // skyroute-channel --answer-every-query: the link queries go to the channel each tick.
  bool answer_every_query = false;
  // The learner process as words ("python3 my_learner.py", the first found on PATH);
  // empty: skyroute-learner beside this binary. The algorithms may then name learners
  // it serves beyond the table's (RunAsked::learner_exe).
  std::string learner_exe;
  // "world=ssh host2" / "channel=ip netns exec ns1": run that process through the
  // command (on another host, in another namespace); the binary path stays the same.
  // A federation's: "aggregator=...", "learner-2=..." (one learner, from 1), "learner=..."
  // (every learner not named on its own).
  std::vector<std::string> via;
  std::string record;  // run file to record into (empty: no recording)
  // A deployment of `skyroute security init`: every process (and the launcher itself)
  // joins the run with DDS Security as its role; empty: off.
  std::string security;
  // What the recorder records (transport/topic_selection.h); empty: every topic.
  std::vector<std::string> record_topics;
  std::string record_exclude;
  bool progress = false;
};

class Launch {
 public:
  // Checks everything before any process starts; throws InputError for bad input.
  // `request` is the run (its scenario, algorithms and seeds; the options' own are not
  // read again); the first form asks for the run the options name.
  explicit Launch(const LaunchOptions& options);
  Launch(RunRequest request, const LaunchOptions& options);

  // Starts and supervises the processes until the run ends; throws RunFailed, printed
  // on `progress_out` the moment the failure is found (before the others are stopped).
  Experiment run(std::ostream& progress_out);

  const RunRequest& request() const { return request_; }
  const Scenario& scenario() const { return request_.scenario; }
  const std::vector<std::string>& algorithms() const { return request_.algorithms; }
  const std::vector<std::uint64_t>& seeds() const { return request_.seeds; }
  const std::string& runId() const { return run_id_; }
  int domain() const { return domain_; }
  const std::filesystem::path& logDirectory() const { return log_dir_; }
  // After run(): why the recorder failed once the learner had ended the run, if it did.
  // The experiment is whole; the run file is not.
  const std::optional<std::string>& recordingFailure() const { return recording_failure_; }

 private:
  void checkRecordPath();
  // --security: the launcher's and every local process's role folder is there.
  void checkSecurity();
  // --record-topics / --record-exclude as the processes take them (none for all).
  std::vector<std::string> recorderSelection() const;
  std::vector<std::string> processArguments(const std::string& exe, bool with_learners) const;
  // The recorder first (with --record), then the channel, the world and the learner (or
  // a federation's learners and aggregator).
  void startProcesses(std::vector<std::unique_ptr<ChildProcess>>& children) const;
  // Starts the process named so (skyroute-ROLE) with that command line.
  using StartProcess = std::function<void(const std::string&, std::vector<std::string>)>;
  void startFederation(const StartProcess& start) const;
  int federationLearners() const { return request_.scenario.learning.federation.learners; }
  // The --via prefix of the process `name` (skyroute-ROLE), or none.
  const std::vector<std::string>* viaOf(const std::string& name) const;
  // Whether every process of the role runs --via a command (its role folder is not here).
  bool everyProcessVia(const std::string& role) const;
  // One start of every process and the run until it ends; a secured start that stalls
  // throws StartStalled when `restart_stalled_start`.
  Experiment runOnce(std::ostream& progress_out, bool restart_stalled_start);
  // After a stalled start: its logs renamed NAME.attempt-N.log, its run file removed.
  void setAsideAttempt(int attempt) const;
  // The placement notes and the memory the run will hold, before anything starts.
  void announce(std::ostream& progress_out) const;

  LaunchOptions options_;
  RunRequest request_;
  std::string run_id_;
  int domain_ = -1;
  std::optional<std::string> recording_failure_;
  std::filesystem::path log_dir_;
  std::filesystem::path record_dir_;  // where the run file goes (created when inside --out)
  std::map<std::string, std::vector<std::string>> via_;  // process -> command prefix
  std::vector<std::string> learner_command_;  // --learner-exe's words; empty: skyroute-learner
};

}  // namespace skyroute
