// The results of an experiment as people read them: the paper's Table II on the
// terminal, and summary.json, curves.csv and paths.csv for scripts and plots.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/experiment.h"
#include "cellular_channel/handover.h"
#include "common/stats.h"

namespace skyroute {

// One row of Table II: the greedy path of an algorithm across seeds.
struct AlgorithmSummary {
  std::string algorithm;
  MeanInterval steps;
  MeanInterval length_km;
  MeanInterval coverage_reliability;  // fraction 0..1
  MeanInterval episode_return;
  MeanInterval gap;                    // return minus the optimal return
  MeanInterval handovers;              // along the greedy path; count 0 when not computed
  std::vector<int> handovers_per_run;  // parallel to `runs`, when computed
  double optimal_return = 0.0;
  double reached_goal_fraction = 0.0;
  std::vector<const RunResult*> runs;
};

std::vector<AlgorithmSummary> summarise(const Experiment& experiment,
                                        const std::vector<std::string>& algorithms);

// Counts the handovers along every run's greedy path (cellular_channel/handover.h) into
// rows[].handovers, with `counter`'s model, or with the scenario's own.
void addHandovers(std::vector<AlgorithmSummary>& rows, HandoverCounter& counter);
void addHandovers(std::vector<AlgorithmSummary>& rows, const Scenario& scenario);

void printTable(std::ostream& out, const Scenario& scenario, const Experiment& experiment,
                const std::vector<AlgorithmSummary>& rows);

// The content of summary.json.
nlohmann::json summaryJson(const Scenario& scenario, const Experiment& experiment,
                           const std::vector<AlgorithmSummary>& rows);

// Writes summary.json, curves.csv and paths.csv into `directory` (created if needed).
// Each file is written to a temporary name and renamed, so a reader never sees half.
void writeOutputs(const std::string& directory, const Scenario& scenario,
                  const Experiment& experiment, const std::vector<AlgorithmSummary>& rows);

// Table II as Markdown (values mean ± 95% half-width) and as CSV (one column per mean
// and half-width, exact numbers), for papers and scripts.
std::string tableMarkdown(const Scenario& scenario, const Experiment& experiment,
                          const std::vector<AlgorithmSummary>& rows);
std::string tableCsv(const std::vector<AlgorithmSummary>& rows);
// Writes table.md and table.csv into `directory`; returns their paths.
std::vector<std::string> writeTables(const std::string& directory, const Scenario& scenario,
                                     const Experiment& experiment,
                                     const std::vector<AlgorithmSummary>& rows);

// Shortest decimal text that reads back as the same double.
std::string exactNumber(double value);

}  // namespace skyroute
