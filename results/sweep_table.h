// The table of a parameter sweep (experiment/sweep.h): a row per (sweep point,
// algorithm) with the trade-off's metrics as mean and 95 % interval across seeds, which
// rows are dominated, and Welch's two-sided t test of every pair of learners' returns
// at every point (is Q-learning's return higher than SARSA's, or is it the seeds?).
//
// Two fronts are judged, on the rows' means, among rows that reached the destination
// for every seed: route length (min) against coverage reliability (max), the trade-off
// rewards.reliable_move sets; and energy (min) against the longest outage (min). A row
// is dominated when another row of the sweep (any point, any algorithm) is at least as
// good on both axes and better on one. The exact optimum minimises L - (1 - |w|) L_rel
// for a reliable-move weight w (move = -1), and a path of length <= L with coverage
// >= L_rel / L would score better, so its rows are never dominated on the first front.
#pragma once

#include <string>
#include <vector>

#include "common/stats.h"
#include "results/table.h"
#include "viz_render/front_figure.h"

namespace skyroute {

struct SweepRow {
  std::vector<double> values;  // the point's swept values
  const AlgorithmSummary* summary = nullptr;
  bool complete = false;  // reached the destination for every seed: on the fronts
  bool dominated_length_coverage = false;
  bool dominated_energy_outage = false;
};

struct SweepComparison {
  std::vector<double> values;
  std::string first, second;  // algorithms, in --algo order
  double first_mean = 0.0, second_mean = 0.0;
  WelchTest test;  // on the per-seed returns
};

struct SweepTable {
  std::vector<std::string> keys;
  std::vector<SweepRow> rows;
  std::vector<SweepComparison> comparisons;
  // Points finished and points the sweep has: the table of a sweep still running, or
  // stopped, holds fewer (and says so in sweep.md). 0 planned: as many as finished.
  std::size_t points = 0, planned_points = 0;
};

struct SweepPointTable {
  std::vector<double> values;
  const ResultsTable* table = nullptr;
};
SweepTable sweepTable(const std::vector<std::string>& keys,
                      const std::vector<SweepPointTable>& points);

// One row per (point, algorithm): the keys' values, the metrics' means and 95 %
// half-widths, reached, and the two dominated flags (0/1).
std::string sweepCsv(const SweepTable& table);
// The same as Markdown, and the Welch tests under it.
std::string sweepMarkdown(const SweepTable& table, const std::string& scenario_name);
// One row per comparison: values, the two algorithms, their mean returns, t, dof, p.
std::string welchCsv(const SweepTable& table);

// The two fronts as the figure draws them: coverage (%) against length (km), and the
// longest outage (s) against energy (Wh); a series per algorithm, the optimum a curve.
std::vector<FrontPlot> frontPlots(const SweepTable& table);

// sweep.csv, sweep.md, welch.csv and front.png into `directory` (created); returns the
// files written.
std::vector<std::string> writeSweepFiles(const std::string& directory, const SweepTable& table,
                                         const std::string& scenario_name);

}  // namespace skyroute
