// What a recorded run file says, decoded: its metadata and topics (from the storage
// layer), the scenario it ran, and the final policies and optimum from the policy topic.
// Shared by `skyroute info` and the tools that read runs back.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "apps/experiment.h"
#include "common/scenario.h"
#include "recorder/run_storage.h"

namespace skyroute {

struct RunFileContents {
  std::string path;
  RunMetadata metadata;
  std::vector<TopicSummary> topics;
  std::optional<Scenario> scenario;  // when the run file holds the scenario text
  std::vector<std::string> algorithms;
  std::vector<std::uint64_t> seeds;
  int parallel_envs = 0;  // as run
  std::string channel_model;
  PolicyMap policies;
  std::optional<RunResult> optimum;
  long long undecodable = 0;  // samples of known topics that did not decode

  double durationSeconds() const;
  // The experiment's results, when every policy of the run is in the file.
  std::optional<Experiment> experiment() const;
};

// Throws RunStorageError for a file that is not a readable run file. The per-topic
// counts and times take a pass over every sample; `with_topic_summaries = false` skips
// them (and leaves `topics` empty) for readers that need only the run's results.
RunFileContents readRunFile(const std::string& path, bool with_topic_summaries = true);

}  // namespace skyroute
