// `skyroute render RUN.db --out DIR` and `skyroute-render [--live]`: the figures and the
// Table II files of a run, from its run file or from a run on the DDS domain as it ends.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "apps/run_file.h"
#include "cellular_channel/channel_model.h"
#include "cellular_channel/handover.h"
#include "viz_render/render_input.h"

namespace CLI {
class App;
}

namespace skyroute {

struct RenderCommandOptions {
  std::string run_file;
  std::string out = "figures";
  RenderOptions figure;
  double sample_m = 0.0;  // coverage raster spacing; 0: a tenth of a cell (at most 400k samples)
  bool live = false;
  int domain = 0;
  std::string run_id;  // live: the run to wait for; empty: the first that appears
  double timeout_s = 600.0;
  bool quiet = false;
};

// Adds the options to `app` (the subcommand or the skyroute-render program).
void addRenderOptions(CLI::App& app, RenderCommandOptions& options, bool with_live);
CLI::App* addRenderCommand(CLI::App& app, RenderCommandOptions& options);

// The run's own channel model. Throws UsageError when the run has no scenario,
// ConfigError when its model is unknown here (or needs files this machine lacks).
std::unique_ptr<ChannelModel> channelModelOf(const RunFileContents& run);

// The figures' input from what a run holds (with a scenario): greedy paths grouped by
// algorithm (the exact optimum first) with their handovers, learning curves, the
// coverage field sampled from `model`. `missing` receives what the run lacks.
RenderInput renderInputFor(const RunFileContents& run, const ChannelModel& model,
                           HandoverCounter& handovers, double sample_m,
                           std::vector<std::string>& missing);

// The name a figure or table shows for an algorithm ("qlearning" -> "Q-learning").
std::string displayName(const std::string& algorithm);

// The figures and tables of a run already in memory (train / launch --figures).
// `from_file` says whether an incomplete recording must be pointed out.
int renderRun(const RunFileContents& run, const RenderCommandOptions& options, bool from_file,
              std::ostream& out, std::ostream& err);
// What a finished experiment would have left in a run file.
RunFileContents runContentsOf(const Scenario& scenario, const Experiment& experiment,
                              const std::vector<std::string>& algorithms,
                              const std::vector<std::uint64_t>& seeds);

// 0 when every figure was written; 2 for bad input (no such file, no scenario); 1 when
// a live run did not appear or a figure could not be written.
int runRender(const RenderCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace skyroute
