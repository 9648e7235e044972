#include "apps/live_run.h"

#include <algorithm>
#include <chrono>
#include <ostream>
#include <stdexcept>
#include <thread>

#include "apps/progress_line.h"
#include "common/seeds.h"
#include "idl/skyroute_runPubSubTypes.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "transport/control.h"
#include "transport/dds_node.h"
#include "transport/messages.h"
#include "transport/process_support.h"

namespace skyroute {

namespace {
constexpr auto kPoll = std::chrono::milliseconds(100);
// After the learner's shutdown, the last policies may still be in flight.
constexpr auto kShutdownGrace = std::chrono::seconds(3);
}  // namespace

RunFileContents collectLiveRun(const LiveRunOptions& options, std::ostream& progress_out) {
  DdsNode node("skyroute-render", options.domain, qosFilePath());
  auto* scenario_reader =
      node.makeReader<msg::ScenarioTextPubSubType>(topic::kScenario, profile::kLatched);
  auto* radio_reader =
      node.makeReader<msg::RadioMapPubSubType>(topic::kRadioMap, profile::kLatched);
  auto* policy_reader = node.makeReader<msg::PolicyPubSubType>(topic::kPolicy, profile::kRecords);
  auto* control_reader =
      node.makeReader<msg::ControlPubSubType>(topic::kControl, profile::kRecords);

  RunFileContents run;
  run.path = "live run on DDS domain " + std::to_string(options.domain);
  std::string run_id = options.run_id;
  bool have_scenario = false;
  std::optional<Clock::time_point> shutdown_at;
  const auto started = Clock::now();
  const auto deadline =
      started + std::chrono::milliseconds(static_cast<long long>(options.timeout_s * 1000.0));
  auto last_report = started - std::chrono::seconds(10);
  std::vector<msg::Policy> early;  // policies seen before the scenario named the run

  // Learner policies expected: one per (learner, seed); the optimum comes once.
  const auto expectedLearnerPolicies = [&] {
    std::size_t learners = 0;
    for (const std::string& a : run.algorithms) learners += a != kOptimalName ? 1 : 0;
    return learners * run.seeds.size();
  };
  const auto wantsOptimum = [&] {
    return std::find(run.algorithms.begin(), run.algorithms.end(), kOptimalName) !=
           run.algorithms.end();
  };
  const auto complete = [&] {
    return have_scenario && run.policies.size() >= expectedLearnerPolicies() &&
           (run.optimum || !wantsOptimum());
  };
  const auto keepPolicy = [&](const msg::Policy& m) {
    RunResult result = fromPolicyMsg(m);
    if (result.algorithm == kOptimalName) {
      run.optimum = std::move(result);
    } else {
      run.policies[{result.algorithm, result.seed}] = std::move(result);
    }
  };

  while (true) {
    if (stopRequested()) throw std::runtime_error("interrupted before the run ended");
    takeAll<msg::ScenarioText>(scenario_reader, [&](const msg::ScenarioText& m, const auto&) {
      if (have_scenario || (!run_id.empty() && m.run_id() != run_id)) return;
      run_id = m.run_id();
      have_scenario = true;
      run.metadata.values["run_id"] = run_id;
      run.metadata.values["scenario_file"] = m.source_file();
      run.metadata.values["scenario_yaml"] = m.yaml();
      run.scenario = parseScenario(m.yaml(), m.source_file());
      run.algorithms = parseNameList(m.algorithms());
      run.seeds = m.seeds();
      run.parallel_envs = m.parallel_envs();
      if (m.parallel_envs() > 0) run.scenario->parallel_envs = m.parallel_envs();
      for (const msg::Policy& p : early) {
        if (p.run_id() == run_id) keepPolicy(p);
      }
      early.clear();
    });
    takeAll<msg::RadioMap>(radio_reader, [&](const msg::RadioMap& m, const auto&) {
      if (m.run_id() == run_id) run.channel_model = m.model();
    });
    takeAll<msg::Policy>(policy_reader, [&](const msg::Policy& m, const auto&) {
      try {
        if (!have_scenario) {
          early.push_back(m);
        } else if (m.run_id() == run_id) {
          keepPolicy(m);
        }
      } catch (const BadMessage&) {
        // A malformed policy is left out; the figures say it is missing.
      }
    });
    takeAll<msg::Control>(control_reader, [&](const msg::Control& m, const auto&) {
      if (have_scenario && m.run_id() == run_id && !shutdown_at &&
          (m.command() == command::kShutdown || m.command() == command::kAbort)) {
        shutdown_at = Clock::now();
      }
    });
    const auto now = Clock::now();
    if (complete()) break;
    if (shutdown_at && now - *shutdown_at > kShutdownGrace) break;
    if (now > deadline) {
      if (!have_scenario) {
        throw std::runtime_error("no run appeared on DDS domain " + std::to_string(options.domain) +
                                 " within " + formatDuration(options.timeout_s));
      }
      break;  // draw what arrived; the figures say what is missing
    }
    if (options.progress && now - last_report > std::chrono::seconds(2)) {
      last_report = now;
      const std::string state =
          have_scenario
              ? "run " + run_id + ": " + std::to_string(run.policies.size()) + " of " +
                    std::to_string(expectedLearnerPolicies()) + " learner policies" +
                    (wantsOptimum() ? (run.optimum ? ", optimum" : ", no optimum yet") : "")
              : std::string("waiting for a run");
      progress_out << state << " on DDS domain " << options.domain << " ("
                   << formatDuration(std::chrono::duration<double>(now - started).count()) << ")\n";
    }
    std::this_thread::sleep_for(kPoll);
  }
  run.metadata.complete = complete();
  return run;
}

}  // namespace skyroute
