#include "launcher/live_run.h"

#include <algorithm>
#include <chrono>
#include <ostream>
#include <stdexcept>
#include <thread>

#include "common/progress_line.h"
#include "idl/skyroute_runPubSubTypes.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "results/run_accumulator.h"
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

// The run as its records arrive (results/run_accumulator.h): the first scenario (or the
// one of --run-id) names it; policies seen before that wait.
class LiveRun {
 public:
  explicit LiveRun(const LiveRunOptions& options)
      : node_("skyroute-render", options.domain, qosFilePath(), nullptr, "",
              {options.security_dir, "renderer"}),
        records_({options.run_id}) {
    scenario_reader_ =
        node_.makeReader<msg::ScenarioTextPubSubType>(topic::kScenario, profile::kLatched);
    radio_reader_ = node_.makeReader<msg::RadioMapPubSubType>(topic::kRadioMap, profile::kLatched);
    policy_reader_ = node_.makeReader<msg::PolicyPubSubType>(topic::kPolicy, profile::kRecords);
    control_reader_ = node_.makeReader<msg::ControlPubSubType>(topic::kControl, profile::kRecords);
    records_.contents().path = "live run on DDS domain " + std::to_string(options.domain);
  }

  void take() {
    takeAll<msg::ScenarioText>(scenario_reader_, [&](const msg::ScenarioText& m, const auto&) {
      records_.announce(fromMsg(m));
    });
    takeAll<msg::RadioMap>(radio_reader_, [&](const msg::RadioMap& m, const auto&) {
      records_.radioMap(m.run_id(), m.model());
    });
    takeAll<msg::Policy>(policy_reader_, [&](const msg::Policy& m, const auto&) {
      if (!records_.wants(m.run_id())) return;
      try {
        records_.policy(m.run_id(), fromPolicyMsg(m));
      } catch (const BadMessage&) {
        // A malformed policy is left out; the figures say it is missing.
      }
    });
    takeAll<msg::Control>(control_reader_, [&](const msg::Control& m, const auto&) {
      if (records_.announced() && m.run_id() == records_.runId() && !shutdown_at_ &&
          (m.command() == command::kShutdown || m.command() == command::kAbort)) {
        shutdown_at_ = SteadyClock::now();
      }
    });
  }

  bool complete() const {
    const RunContents& run = records_.contents();
    return records_.announced() && run.policies.size() >= run.expectedLearnerPolicies() &&
           (run.optimum || !run.wantsOptimum());
  }
  bool haveScenario() const { return records_.announced(); }
  bool shutDownLongAgo(SteadyClock::time_point now) const {
    return shutdown_at_ && now - *shutdown_at_ > kShutdownGrace;
  }

  std::string state() const {
    if (!records_.announced()) return "waiting for a run";
    const RunContents& run = records_.contents();
    return "run " + records_.runId() + ": " + std::to_string(run.policies.size()) + " of " +
           std::to_string(run.expectedLearnerPolicies()) + " learner policies" +
           (run.wantsOptimum() ? (run.optimum ? ", optimum" : ", no optimum yet") : "");
  }

  RunContents finish() {
    const bool whole = complete();
    RunContents run = records_.finish();
    run.complete = whole;
    return run;
  }

 private:
  DdsNode node_;
  eprosima::fastdds::dds::DataReader* scenario_reader_;
  eprosima::fastdds::dds::DataReader* radio_reader_;
  eprosima::fastdds::dds::DataReader* policy_reader_;
  eprosima::fastdds::dds::DataReader* control_reader_;
  RunAccumulator records_;
  std::optional<SteadyClock::time_point> shutdown_at_;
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
