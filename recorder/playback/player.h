// Playing a run file back: republishes the stored payloads on DDS through raw-type
// writers (the QoS profile chosen by topic), paced by the reception timestamps scaled
// by the rate, so any subscriber receives them like a live run (as `ros2 bag play`).
#pragma once

#include <iosfwd>
#include <string>

#include "recorder/playback/run_file.h"

namespace skyroute {

struct PlayOptions {
  double rate = 1.0;
  bool fast = false;     // as fast as possible, ignoring the recorded timing
  std::string topics;    // comma-separated; empty: all
  double start_s = 0.0;  // seconds from the first sample
  double end_s = -1.0;   // -1: to the end
  int domain = 0;
  std::string security_dir;  // DDS Security as the replay role; empty: off
};

// 0, or kExitInterrupted when stopped by a signal.
int republish(const PlayOptions& options, const RunFileContents& run, const RunReader& reader,
              std::ostream& out);

}  // namespace skyroute
