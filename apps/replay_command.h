// `skyroute replay RUN.db`: republishes a recorded run on DDS with its original timing
// (scaled by --rate, or as fast as possible with --fast), so the renderer or any
// subscriber receives it like a live run; `--resimulate` instead feeds the recorded
// actions into a fresh world and channel and checks every observation bit for bit. The
// player and the resimulation live in recorder/playback/.
#pragma once

#include <iosfwd>
#include <string>

#include "recorder/playback/player.h"

namespace CLI {
class App;
}

namespace skyroute {

struct ReplayOptions {
  std::string run_file;
  PlayOptions play;
  bool resimulate = false;
};

CLI::App* addReplayCommand(CLI::App& app, ReplayOptions& options);

// 0; 1 when a resimulated observation differs; 2 for a file that is not a run file.
int runReplay(const ReplayOptions& options, std::ostream& out, std::ostream& err);

}  // namespace skyroute
