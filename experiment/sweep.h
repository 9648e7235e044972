// A parameter sweep: one experiment per point of a grid of scenario values (`skyroute
// sweep --set rewards.reliable_move=-1:0:0.1 [--set KEY=A:B:STEP ...]`), every point a
// complete in-process experiment (runExperiment, its runs spread over threads) of the
// same algorithms and seeds, with its Table II (energy and outage included).
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "experiment/in_process_run.h"
#include "results/table.h"

namespace skyroute {

// One swept key and its values: KEY=A:B:STEP gives A, A + STEP, ... up to B (the end
// included within a millionth of a step), KEY=V one value. Values are rounded to 12
// significant digits, so -1:0:0.1 gives -0.3, not -0.30000000000000004.
struct SweepAxis {
  std::string key;
  std::vector<double> values;
};
// Throws UsageError naming `text` when it is not KEY=A:B:STEP or KEY=V.
SweepAxis parseSweepAxis(const std::string& text);
// The axes of every --set; UsageError when a key is given twice (one would silently win).
std::vector<SweepAxis> parseSweepAxes(const std::vector<std::string>& settings);

struct SweepPoint {
  std::vector<double> values;  // one per axis
  Scenario scenario;
  Experiment experiment;
  ResultsTable table;
};

// Every combination of the axes' values (the last axis varying fastest), run in order:
// each point is `base`'s scenario file with the point's values set, asked for with
// `base`'s algorithms and seeds (its own RunRequest, checked as any run's), run in
// process. Prints one line per point on `progress`; `finished` (when set) is called with
// the points so far and their number in all after each point, so that what finished is
// kept when the sweep is stopped.
using SweepPointsFinished = std::function<void(const std::vector<SweepPoint>&, std::size_t)>;
std::vector<SweepPoint> runSweep(const RunRequest& base, const std::vector<SweepAxis>& axes,
                                 const InProcessSettings& settings, std::ostream& progress,
                                 const SweepPointsFinished& finished = {});

// The most points a sweep runs: a typo in a step must not start a week of training.
inline constexpr std::size_t kMaxSweepPoints = 10000;

}  // namespace skyroute
