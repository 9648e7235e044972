#include "launcher/live_run.h"

#include <algorithm>
#include <chrono>
#include <ostream>
#include <stdexcept>
#include <thread>

#include "common/progress_line.h"
#include "common/seeds.h"
#include "idl/skyroute_runPubSubTypes.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "transport/control.h"
#include "transport/dds_node.h"
#include "transport/messages.h"
#include "transport/process_support.h"

namespace skyroute {

namespace {

using SteadyClock = std::chrono::steady_clock;
constexpr auto kPoll = std::chrono::milliseconds(100);
// After the learner's shutdown, the last policies may still be in flight.
constexpr auto kShutdownGrace = std::chrono::seconds(3);

// The run as its records arrive: the first scenario (or the one of --run-id) names it;
// policies seen before that wait in `early_`.
class LiveRun {
 public:
  explicit LiveRun(const LiveRunOptions& options)
      : node_("skyroute-render", options.domain, qosFilePath(), nullptr, "",
              {options.security_dir, "renderer"}) {
    scenario_reader_ =
        node_.makeReader<msg::ScenarioTextPubSubType>(topic::kScenario, profile::kLatched);
    radio_reader_ = node_.makeReader<msg::RadioMapPubSubType>(topic::kRadioMap, profile::kLatched);
    policy_reader_ = node_.makeReader<msg::PolicyPubSubType>(topic::kPolicy, profile::kRecords);
    control_reader_ = node_.makeReader<msg::ControlPubSubType>(topic::kControl, profile::kRecords);
    run_.path = "live run on DDS domain " + std::to_string(options.domain);
    run_id_ = options.run_id;
  }

  void take() {
    takeAll<msg::ScenarioText>(scenario_reader_,
                               [&](const msg::ScenarioText& m, const auto&) { onScenario(m); });
    takeAll<msg::RadioMap>(radio_reader_, [&](const msg::RadioMap& m, const auto&) {
      if (m.run_id() == run_id_) run_.channel_model = m.model();
    });
    takeAll<msg::Policy>(policy_reader_, [&](const msg::Policy& m, const auto&) {
      if (!have_scenario_) {
        early_.push_back(m);
      } else if (m.run_id() == run_id_) {
        keep(m);
      }
    });
    takeAll<msg::Control>(control_reader_, [&](const msg::Control& m, const auto&) {
      if (have_scenario_ && m.run_id() == run_id_ && !shutdown_at_ &&
          (m.command() == command::kShutdown || m.command() == command::kAbort)) {
        shutdown_at_ = SteadyClock::now();
      }
    });
  }

  bool complete() const {
    return have_scenario_ && run_.policies.size() >= run_.expectedLearnerPolicies() &&
           (run_.optimum || !run_.wantsOptimum());
  }
  bool haveScenario() const { return have_scenario_; }
  bool shutDownLongAgo(SteadyClock::time_point now) const {
    return shutdown_at_ && now - *shutdown_at_ > kShutdownGrace;
  }

  std::string state() const {
    if (!have_scenario_) return "waiting for a run";
    return "run " + run_id_ + ": " + std::to_string(run_.policies.size()) + " of " +
           std::to_string(run_.expectedLearnerPolicies()) + " learner policies" +
           (run_.wantsOptimum() ? (run_.optimum ? ", optimum" : ", no optimum yet") : "");
  }

  RunContents finish() {
    run_.complete = complete();
    return std::move(run_);
  }

 private:
  void onScenario(const msg::ScenarioText& m) {
    if (have_scenario_ || (!run_id_.empty() && m.run_id() != run_id_)) return;
    run_id_ = m.run_id();
    have_scenario_ = true;
    run_.scenario = parseScenario(m.yaml(), m.source_file());
    run_.algorithms = parseNameList(m.algorithms());
    run_.seeds = m.seeds();
    run_.parallel_envs = m.parallel_envs();
    if (m.parallel_envs() > 0) run_.scenario->parallel_envs = m.parallel_envs();
    for (const msg::Policy& p : early_)
      if (p.run_id() == run_id_) keep(p);
    early_.clear();
  }

  void keep(const msg::Policy& m) {
    try {
      run_.addPolicy(fromPolicyMsg(m));
    } catch (const BadMessage&) {
      // A malformed policy is left out; the figures say it is missing.
    }
  }

  DdsNode node_;
  eprosima::fastdds::dds::DataReader* scenario_reader_;
  eprosima::fastdds::dds::DataReader* radio_reader_;
  eprosima::fastdds::dds::DataReader* policy_reader_;
  eprosima::fastdds::dds::DataReader* control_reader_;
  RunContents run_;
  std::string run_id_;
  bool have_scenario_ = false;
  std::optional<SteadyClock::time_point> shutdown_at_;
  std::vector<msg::Policy> early_;  // policies seen before the scenario named the run
};

}  // namespace

RunContents collectLiveRun(const LiveRunOptions& options, std::ostream& progress_out) {
  LiveRun live(options);
  // Said once the readers exist, so a user (or a test) knows a run started now is seen.
  progress_out << "listening for a run on DDS domain " << options.domain << std::endl;
  const auto started = SteadyClock::now();
  const auto deadline =
      started + std::chrono::milliseconds(static_cast<long long>(options.timeout_s * 1000.0));
  auto last_report = started - std::chrono::seconds(10);
  while (true) {
    if (stopRequested()) throw std::runtime_error("interrupted before the run ended");
    live.take();
    const auto now = SteadyClock::now();
    if (live.complete() || live.shutDownLongAgo(now)) break;
    if (now > deadline) {
      if (!live.haveScenario()) {
        throw std::runtime_error("no run appeared on DDS domain " + std::to_string(options.domain) +
                                 " within " + formatDuration(options.timeout_s));
      }
      break;  // draw what arrived; the figures say what is missing
    }
    if (options.progress && now - last_report > std::chrono::seconds(2)) {
      last_report = now;
      progress_out << live.state() << " on DDS domain " << options.domain << " ("
                   << formatDuration(std::chrono::duration<double>(now - started).count()) << ")\n";
    }
    std::this_thread::sleep_for(kPoll);
  }
  return live.finish();
}

}  // namespace skyroute
