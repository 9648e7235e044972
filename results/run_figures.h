// A run's figures and Table II files, from what the run holds (RunContents): the
// coverage heatmaps of its own channel model, the greedy paths grouped by algorithm (the
// exact optimum first) with their handovers, the learning curves, and table.md /
// table.csv. `skyroute render`, `skyroute-render --live` and `train` / `launch
// --figures` all draw through here, so their files are the same.
#pragma once

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/coverage_sampler.h"  // coverageSpacing, which callers use with it
#include "cellular_channel/handover.h"
#include "results/run_contents.h"
#include "viz_render/render_input.h"

namespace skyroute {

struct RunFigureOptions {
  std::string out = "figures";
  RenderOptions figure;
  double sample_m = 0.0;  // coverage raster spacing; 0: a tenth of a cell (at most 400k samples)
  bool quiet = false;     // print only errors
};

// The run's own channel model. Throws UsageError when the run has no scenario,
// ConfigError when its model is unknown here (or needs files this machine lacks).
std::unique_ptr<ChannelModel> channelModelOf(const RunContents& run);

// The figures' input from what a run holds (with a scenario). `missing` receives what
// the run lacks.
RenderInput renderInputFor(const RunContents& run, const ChannelModel& model,
                           HandoverCounter& handovers, double sample_m,
                           std::vector<std::string>& missing);

// Draws the figures and tables into options.out, printing the files written on `out`
// and a "note: not drawn: ..." line on `err` for each thing the run lacks. `from_file`
// says whether an incomplete recording must be pointed out. 0, 2 for a run without a
// scenario, 1 when a file could not be written.
int renderRun(const RunContents& run, const RunFigureOptions& options, bool from_file,
              std::ostream& out, std::ostream& err);

}  // namespace skyroute
