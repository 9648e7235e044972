#include "launcher/run_watch.h"

#include <mutex>
#include <set>
#include <thread>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "common/exit_status.h"
#include "common/file_io.h"
#include "idl/skyroute_runPubSubTypes.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "transport/control.h"
#include "transport/messages.h"
#include "transport/participant_security.h"
#include "transport/process_support.h"

namespace skyroute {

namespace {

using SteadyClock = std::chrono::steady_clock;
constexpr auto kPoll = std::chrono::milliseconds(20);
// After every process has left, the last policies may still be in flight.
constexpr auto kRecordsGrace = std::chrono::seconds(5);
constexpr const char* kRecorder = "skyroute-recorder";

std::string lastLines(const ChildProcess& child) {
  return "Last lines of " + child.logPath() + ":\n" + tailOfFile(child.logPath(), 12);
}

}  // namespace

// Names the participants of this run whose discovery lease expired: a process that
// stopped answering (hung, stopped, cut off) without exiting. A participant counts when
// it announced this run's id (its user data) on discovery: a stray process of the same
// name, or another run's on the same domain, is not ours. Called on a DDS thread.
class PeerWatch : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  PeerWatch(const std::string& run_id, bool secured) : run_tag_(announcedRunTag(run_id, secured)) {}

  void on_participant_discovery(
      eprosima::fastdds::dds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    std::lock_guard<std::mutex> lock(mutex_);
    if (info.status == Status::DISCOVERED_PARTICIPANT) {
      if (runIdOf(info.info.m_userData) == run_tag_) ours_.insert(info.info.m_guid);
    } else if (info.status == Status::DROPPED_PARTICIPANT && ours_.erase(info.info.m_guid) > 0) {
      dropped_.push_back(info.info.m_participantName.to_string());
    }
  }
  std::vector<std::string> takeDropped() {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::exchange(dropped_, {});
  }

 private:
  const std::string run_tag_;
  std::mutex mutex_;
  std::set<eprosima::fastrtps::rtps::GUID_t> ours_;
  std::vector<std::string> dropped_;
};

RunWatch::RunWatch(int domain, std::string run_id,
                   std::vector<std::unique_ptr<ChildProcess>>& children, WatchLimits limits,
                   std::function<bool(const RunContents&)> complete, const std::string& security)
    : complete_(std::move(complete)),
      peers_(std::make_unique<PeerWatch>(run_id, !security.empty())),
      node_("skyroute-launch", domain, qosFilePath(), peers_.get(), run_id, {security, "launcher"},
            limits.silence),
      run_id_(std::move(run_id)),
      children_(children),
      beats_(limits),
      records_({run_id_, false, /*scenario_from_announcement=*/false}),
      identity_(security.empty()
                    ? std::string()
                    : identityFingerprint(roleFiles(security, "launcher").identity_ca)) {
  // Only the run's samples reach these readers (transport/run_filter.h): a foreign writer
  // on the domain cannot flood them.
  policy_reader_ =
      node_.makeRunReader<msg::PolicyPubSubType>(topic::kPolicy, profile::kRecords, run_id_);
  stats_reader_ = node_.makeRunReader<msg::EpisodeStatsPubSubType>(topic::kEpisodeStats,
                                                                   profile::kRecords, run_id_);
  control_reader_ =
      node_.makeRunReader<msg::ControlPubSubType>(topic::kControl, profile::kRecords, run_id_);
  radio_reader_ =
      node_.makeRunReader<msg::RadioMapPubSubType>(topic::kRadioMap, profile::kLatched, run_id_);
  heartbeat_reader_ = node_.makeRunReader<msg::HeartbeatPubSubType>(topic::kHeartbeat,
                                                                    profile::kHeartbeat, run_id_);
}

RunWatch::~RunWatch() = default;

std::vector<std::string> RunWatch::takeNotices() {
  return beats_.notices(SteadyClock::now(),
                        [&](const std::string& name) { return runningChild(name) != nullptr; });
}

void RunWatch::watchStarted() {
  const auto now = SteadyClock::now();
  for (const auto& child : children_) beats_.started(child->name(), now);
}

bool RunWatch::poll(std::atomic<long long>& episodes_done) {
  takeRecords(episodes_done);
  checkPeers();
  if (abort_reason_) {
    if (abort_sender_ == kRecorder) {
      recorderFailed(*abort_reason_);
    } else {
      throw RunFailed(*abort_reason_ + "; stopped every process", 1);
    }
  }
  return allExited();
}

void RunWatch::awaitEveryPolicy() {
  const auto deadline = SteadyClock::now() + kRecordsGrace;
  while (!complete_(records_.contents()) && SteadyClock::now() < deadline) {
    std::this_thread::sleep_for(kPoll);
    takePolicies();
  }
  if (!complete_(records_.contents()))
    throw RunFailed("the processes ended without every policy arriving", 1);
}

void RunWatch::takePolicies() {
  takeAll<msg::Policy>(policy_reader_, [&](const msg::Policy& m, const auto&) {
    if (!records_.wants(m.run_id())) return;
    try {
      records_.policy(m.run_id(), fromPolicyMsg(m));
    } catch (const BadMessage&) {
      // Dropped: a missing policy is named when the run ends.
    }
  });
}

void RunWatch::takeRecords(std::atomic<long long>& episodes_done) {
  takePolicies();
  takeAll<msg::EpisodeStats>(stats_reader_, [&](const msg::EpisodeStats& m, const auto&) {
    if (m.run_id() == run_id_) episodes_done += static_cast<long long>(m.episode().size());
  });
  takeAll<msg::RadioMap>(radio_reader_, [&](const msg::RadioMap& m, const auto&) {
    records_.radioMap(m.run_id(), m.model());
  });
  takeAll<msg::Control>(control_reader_, [&](const msg::Control& m, const auto&) {
    if (m.run_id() != run_id_) return;
    if (m.command() == command::kShutdown) shutdown_seen_ = true;
    if (m.command() == command::kReady && m.sender() == "skyroute-world") world_ready_ = true;
    if (m.command() == command::kAbort && !abort_reason_) {
      abort_reason_ = m.sender() + " aborted the run: " + m.reason();
      abort_sender_ = m.sender();
    }
  });
  const auto now = SteadyClock::now();
  takeAll<msg::Heartbeat>(heartbeat_reader_, [&](const msg::Heartbeat& m, const auto&) {
    if (m.run_id() == run_id_)
      beats_.heard({m.sender(), m.tick(), m.busy(), m.main_idle_ms()}, now);
  });
}

bool RunWatch::learnerEnded() {
  for (auto& child : children_) {
    // The lockstep learner ends a run, a federation's aggregator ends its.
    if (child->name() != "skyroute-learner" && child->name() != "skyroute-aggregator") continue;
    const auto status = child->poll();
    return status && exitedCleanly(*status);
  }
  return false;
}

ChildProcess* RunWatch::runningChild(const std::string& name) {
  if (name == kRecorder && recording_failure_) return nullptr;  // given up on
  for (auto& child : children_)
    if (child->name() == name && !child->poll()) return child.get();
  return nullptr;
}

void RunWatch::recorderFailed(const std::string& what) {
  if (recording_failure_) return;
  // Mid-run, a lost recorder stops the run at once (it is named within 5 s).
  if (!shutdown_seen_ && !learnerEnded()) throw RunFailed(what + "; stopped every process", 1);
  // The learner has ended the run; its last records may still be in flight.
  const auto deadline = SteadyClock::now() + kRecordsGrace;
  std::atomic<long long> ignored{0};
  while (!(shutdown_seen_ && complete_(records_.contents())) && SteadyClock::now() < deadline) {
    std::this_thread::sleep_for(kPoll);
    takeRecords(ignored);
  }
  if (!(shutdown_seen_ && complete_(records_.contents())))
    throw RunFailed(what + "; stopped every process", 1);
  // The learner had ended the run: its results stand, only the recording is lost.
  recording_failure_ = what;
}

void RunWatch::checkDeployments() {
  if (identity_.empty()) return;
  for (auto& child : children_) {
    const std::string& name = child->name();
    if (same_deployment_.count(name) || beats_.heardFrom(name) || child->poll()) continue;
    const std::string log = readFile(child->logPath()).value_or("");
    const std::size_t at = log.find(kIdentityLogLine);
    if (at == std::string::npos) continue;  // not started that far yet
    const std::size_t begin = at + std::char_traits<char>::length(kIdentityLogLine);
    const std::size_t end = log.find_first_of(" \n", begin);
    if (end == std::string::npos) continue;  // the line is still being written
    const std::string theirs = log.substr(begin, end - begin);
    if (theirs == identity_) {
      same_deployment_.insert(name);
      continue;
    }
    throw RunFailed(name +
                        " cannot authenticate: its role folder is of another deployment "
                        "(identity CA " +
                        theirs + " where the launcher's is " + identity_ +
                        "; copy this deployment's role folder to its host); stopped every "
                        "process. " +
                        lastLines(*child),
                    2);
  }
}

void RunWatch::checkStart() {
  if (!start_stall_window_ || world_ready_ || identity_.empty()) return;
  std::set<std::string> up_unheard;
  for (const std::string& name : same_deployment_)
    if (!beats_.heardFrom(name)) up_unheard.insert(name);
  const auto stalled = beats_.startStalled(
      SteadyClock::now(), [&](const std::string& name) { return runningChild(name) != nullptr; },
      up_unheard, *start_stall_window_);
  if (stalled) throw StartStalled(*stalled);
}

void RunWatch::checkPeers() {
  checkDeployments();
  checkStart();
  for (const std::string& name : peers_->takeDropped()) {
    if (ChildProcess* child = runningChild(name)) {
      if (name == kRecorder) {
        recorderFailed(name + " stopped answering (its DDS participant lease of " +
                       beats_.silenceText() + " expired)");
        continue;
      }
      throw RunFailed(name + " stopped answering (its DDS participant lease of " +
                          beats_.silenceText() +
                          " expired, --peer-timeout); stopped every process. " + lastLines(*child),
                      1);
    }
  }
  const auto stalled = beats_.stalled(
      SteadyClock::now(), [&](const std::string& name) { return runningChild(name) != nullptr; });
  if (stalled && stalled->process == kRecorder) {
    recorderFailed(stalled->what);
  } else if (stalled) {
    throw RunFailed(
        stalled->what + "; stopped every process. " + lastLines(*runningChild(stalled->process)),
        1);
  }
}

bool RunWatch::allExited() {
  bool all = true;
  for (auto& child : children_) {
    if (child->name() == kRecorder && recording_failure_) continue;  // stopped at the end
    const auto status = child->poll();
    if (!status) {
      all = false;
    } else if (!exitedCleanly(*status) && child->name() == kRecorder) {
      recorderFailed(child->name() + " " + describeWaitStatus(*status) + ". " + lastLines(*child));
    } else if (!exitedCleanly(*status)) {
      // A process that refused its input (a --learner-exe that does not serve an --algo
      // name, say) makes the run's exit status that of bad input too.
      const bool bad_input = exitedWith(*status, kExitBadInput);
      throw RunFailed(child->name() + " " + describeWaitStatus(*status) +
                          "; stopped the other processes. " + lastLines(*child),
                      bad_input ? kExitBadInput : kExitFailed);
    }
  }
  return all;
}

}  // namespace skyroute
