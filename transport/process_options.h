// The options every skyroute DDS process shares, as plain data (the command line that
// fills them is apps/process_cli.h), and the run they resolve to.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "common/run_result.h"
#include "common/scenario.h"

namespace skyroute {

struct ProcessOptions {
  std::string scenario_file;
  std::string run_id = "run";
  int domain = 0;
  std::string qos_file;  // empty: qosFilePath()
  // A deployment of `skyroute security init` (transport/participant_security.h); empty:
  // DDS Security off.
  std::string security_dir;
  std::string algorithms = kDefaultAlgorithms;
  std::string seeds;             // empty: the scenario's
  double timeout_s = 30.0;       // longest wait for a peer before giving up
  double peer_timeout_s = 3.0;   // this participant's DDS lease (launch --peer-timeout)
  int parallel_envs = 0;         // 0: the scenario's
  bool expect_recorder = false;  // lockstep writers wait for the recorder's readers too
  // The channel says its answers are its radio map's unless told to be asked each step
  // (skyroute-channel --answer-every-query, launch --answer-every-query).
  bool answer_every_query = false;
  // What that recorder records (transport/topic_selection.h): its topics only wait.
  std::vector<std::string> record_topics;
  std::string record_exclude;
  // A fleet flown by processes (docs/fleet.md, "Distributed"): the fleet's world
  // processes, and which of them this one is (it flies UAVs world_index, + worlds, ...).
  bool fleet = false;
  int worlds = 1;
  int world_index = 0;
  // Federated training (README, "Learning as a federation"): the federation's learners
  // (0: the scenario's learning.federation.learners), and which of them a learner process
  // is (-1: none, the lockstep learner of an ordinary run).
  int learners = 0;
  int learner_index = -1;
  // A test helper (the robustness tests): a federation's learner that lies in every
  // update, as federated/poisoning.h names it; empty: honest.
  std::string poison;

  // The readers a lockstep writer of `topic` waits for: the peer, and the recorder when
  // it records the topic.
  int lockstepReaders(const char* topic) const;

  std::chrono::milliseconds peerTimeout() const {
    return std::chrono::milliseconds(static_cast<long long>(peer_timeout_s * 1000.0));
  }
  std::chrono::milliseconds timeout() const {
    return std::chrono::milliseconds(static_cast<long long>(timeout_s * 1000.0));
  }
};

// A fleet's world process's name: skyroute-world alone, skyroute-world-<index + 1> of
// several (the launcher names the process it starts so, and the process itself).
std::string worldProcessName(int worlds, int index);

// A federation's learner process's name: skyroute-learner-<index + 1>.
std::string learnerProcessName(int index);

// The resolved run: scenario (with --parallel-envs and --learners applied), algorithms, seeds.
// Throws ConfigError / UsageError.
struct RunSpec {
  Scenario scenario;
  std::vector<std::string> algorithms;
  std::vector<std::uint64_t> seeds;
};
RunSpec resolveRun(const ProcessOptions& options);

}  // namespace skyroute
