// One run's records gathered into RunContents as they come, in whatever order: from a
// run file (recorder/playback/run_file.h), a live run (launcher/live_run.h) or the
// launcher's watch of its own run (launcher/run_watch.h). The messages are turned into
// plain data first (transport/messages.h); this is what all three do with them.
//
// The run is the one of `run_id`, or, when none is given, the first announced (its
// policies seen before the announcement wait for it); with `any_run` every record counts
// (a run file that names no run). The first announcement gives the algorithms, seeds and
// environments per learner, and the scenario when `scenario_from_announcement` (a run
// file has it in its metadata instead).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "common/run_result.h"
#include "results/run_contents.h"

namespace skyroute {

class RunAccumulator {
 public:
  struct Options {
    std::string run_id;  // empty: the first announced
    bool any_run = false;
    bool scenario_from_announcement = true;
  };

  explicit RunAccumulator(Options options);

  // Throws ConfigError when the announced scenario does not parse (only when the
  // scenario is taken from the announcement).
  void announce(const RunAnnouncement& announcement);
  // `answers_from_map`: the run's world answered the link queries from this map
  // (RadioMap.answers_from_map), not the channel each step.
  void radioMap(const std::string& run_id, const std::string& model, bool answers_from_map = false);
  void policy(const std::string& run_id, RunResult policy);

  // Whether a record of `run_id` may belong to the run (so is worth decoding).
  bool wants(const std::string& run_id) const {
    return ours(run_id) || (!options_.any_run && options_.run_id.empty());
  }
  bool announced() const { return announced_; }
  const std::string& runId() const { return options_.run_id; }
  const RunContents& contents() const { return run_; }
  RunContents& contents() { return run_; }
  // The contents, with the announced environments per learner set in the scenario.
  RunContents finish();

 private:
  bool ours(const std::string& run_id) const;

  Options options_;
  RunContents run_;
  bool announced_ = false;
  std::vector<std::pair<std::string, RunResult>> early_;  // before the run was named
};

}  // namespace skyroute
