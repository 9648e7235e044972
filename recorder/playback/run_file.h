// What a recorded run file says, decoded: its metadata and topics (from the storage
// layer), and what the run produced (scenario, learners, policies, optimum: RunContents)
// from the payloads of its scenario, radio map and policy topics. Shared by `skyroute
// info`, `render` and `replay`.
#pragma once

#include <string>
#include <vector>

#include "recorder/run_storage.h"
#include "results/run_contents.h"

namespace skyroute {

struct RunFileContents : RunContents {
  RunMetadata metadata;
  std::vector<TopicSummary> topics;
  long long undecodable = 0;  // samples of known topics that did not decode

  double durationSeconds() const;
  // The run id the file was recorded for; empty when it says none.
  std::string runId() const;
};

// Reads through an open run file. The per-topic counts and times take a pass over every
// sample; `with_topic_summaries = false` skips them (and leaves `topics` empty) for
// readers that need only the run's results.
RunFileContents readRunFile(const RunReader& reader, const std::string& path,
                            bool with_topic_summaries = true);

}  // namespace skyroute
