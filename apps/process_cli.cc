#include "apps/process_cli.h"

#include <iostream>

#include <CLI/CLI.hpp>

#include "apps/cli_checks.h"

#include "common/allocator.h"
#include "common/error.h"
#include "transport/process_support.h"

namespace skyroute {

void addProcessOptions(CLI::App& app, ProcessOptions& options, bool with_learners) {
  app.add_option("scenario", options.scenario_file, "Scenario YAML file")->required();
  app.add_option("--run-id", options.run_id, "Id of the run; messages of other runs are dropped")
      ->capture_default_str();
  app.add_option("--domain", options.domain, "DDS domain of the run")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  app.add_option("--qos", options.qos_file,
                 "Fast DDS XML profile file (default: skyroute_qos.xml)");
  addSecurityOption(app, options.security_dir);
  app.add_option("--timeout", options.timeout_s, "Seconds to wait for a peer before giving up")
      ->check(finiteRange(0.1, 86400.0))
      ->capture_default_str();
  addPeerTimeoutOption(app, options.peer_timeout_s);
  app.add_flag("--expect-recorder", options.expect_recorder,
               "Start stepping only once skyroute-recorder also reads the lockstep topics");
  app.add_option("--record-topics", options.record_topics,
                 "With --expect-recorder: the topics it records, comma-separated or 'all' "
                 "(default: all but link_report and observation)")
      ->delimiter(',');
  app.add_option("--record-exclude", options.record_exclude,
                 "With --expect-recorder: the topics it leaves out, as a regular expression");
  if (with_learners) {
    app.add_option("--algo", options.algorithms, "Comma-separated algorithms")
        ->capture_default_str();
    app.add_option("--seeds", options.seeds, "Seeds, e.g. 1-30 (default: the scenario's)");
    app.add_option("--parallel-envs", options.parallel_envs,
                   "Environments per learner (default: the scenario's parallel_envs)")
        ->check(CLI::Range(1, 4096));
  }
}

void addFleetProcessOptions(CLI::App& app, ProcessOptions& options, bool world) {
  app.add_flag("--fleet", options.fleet,
               "Fly the fleet plan that `skyroute fleet --worlds` publishes, sample by sample "
               "through the network the UAVs share, instead of a training run");
  app.add_option("--worlds", options.worlds, "With --fleet: how many world processes fly it")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  if (world) {
    app.add_option("--world-index", options.world_index,
                   "With --fleet: which world process this is, from 0; it flies UAVs index, "
                   "index + worlds, ...")
        ->check(CLI::Range(0, 1023))
        ->capture_default_str();
  }
}

void addFederationProcessOptions(CLI::App& app, ProcessOptions& options, bool learner) {
  app.add_option("--learners", options.learners,
                 "The federation's learners (default: the scenario's learning.federation.learners)")
      ->check(CLI::Range(1, 1024));
  if (learner) {
    app.add_option("--learner-index", options.learner_index,
                   "Be learner INDEX (from 0) of a federation: fly its own environments and "
                   "exchange models with skyroute-aggregator instead of stepping with the world")
        ->check(CLI::Range(0, 1023));
    app.add_option("--poison", options.poison,
                   "A test helper for the robustness tests: with --learner-index, publish every "
                   "update poisoned (garbage, not_finite or wrong_shape: federated/poisoning.h)")
        ->check(CLI::IsMember({"garbage", "not_finite", "wrong_shape"}));
  }
}

void addPeerTimeoutOption(CLI::App& app, double& seconds) {
  app.add_option("--peer-timeout", seconds,
                 "Seconds this process's peers keep it while they hear nothing of it (its DDS "
                 "lease); launch passes its own")
      ->check(finiteRange(1.0, 3600.0));
}

void addSecurityOption(CLI::App& app, std::string& directory) {
  app.add_option("--security", directory,
                 "Secure the run with DDS Security: a folder made by `skyroute security init`, "
                 "holding this process's role folder");
}

int parseCommandLine(CLI::App& app, int argc, char** argv) {
  // Every bad command line says "error:" as every other bad input does (CLI11's own
  // line has no prefix: "--days: Value 0 not in range [1 - 36500]").
  app.failure_message([](const CLI::App* command, const CLI::Error& e) {
    return "error: " + CLI::FailureMessage::simple(command, e);
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? kExitOk : kExitBadInput;
  }
  return -1;
}

int runProcessMain(const std::string& process, int argc, char** argv, CLI::App& app,
                   ProcessOptions& options, const std::function<int(const ProcessOptions&)>& body) {
  if (const int status = parseCommandLine(app, argc, argv); status >= 0) return status;
  installStopSignals();
  dieWithParent();
  keepFreedMemoryForReuse();
  try {
    return reportingBadInput(std::cerr, [&] { return body(options); });
  } catch (const std::exception& e) {
    logLine(process, std::string("fatal: ") + e.what());
    return kExitFailed;
  }
}

}  // namespace skyroute
