// Table II, the paper's comparison, as one model: a row per algorithm (its greedy path
// across seeds), the columns (name, heading, unit, format) defined once in
// pathMetrics(), and the writers that show it on the terminal, as Markdown, as CSV and
// in summary.json.
#pragma once

#include <array>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "cellular_channel/handover.h"
#include "cellular_channel/link_profile.h"
#include "common/stats.h"
#include "results/run_contents.h"

namespace skyroute {

// The metrics of a greedy path, in the order the tables show them.
enum PathMetric {
  kSteps,
  kLengthKm,
  kCoverage,
  kHandovers,
  kEnergyWh,
  kJoulesPerKm,
  kOverBattery,
  kOutageShare,
  kOutages,
  kLongestOutageM,
  kLongestOutageS,
  kExpectedOutage,
  kHandoversPerKm,
  kPingPongs,
  kHandoverFailures,
  kRadioLinkFailures,
  kInterruptionS,
  kReturn,
  kGap,
  kPathMetricCount
};

// What a column needs besides the path: nothing, the channel model (handovers and link
// failures, outage),
// or a battery in the scenario (vehicle.battery_wh).
// The expected outage needs a model with shadowing or channel.fading.
enum class MetricNeeds { kPath, kHandovers, kOutage, kExpectedOutage, kBattery };

struct MetricColumn {
  const char* key;            // summary.json and table.csv ("length_km")
  const char* heading;        // Markdown ("length (km)")
  const char* short_heading;  // the terminal ("length km")
  int terminal_width;
  const char* format;  // of the shown value and its half-width
  double scale;        // shown = value * scale (100: a fraction shown in %)
  bool integral;       // whole numbers per seed
  MetricNeeds needs;
  // Added after the first table.csv: after its columns, so theirs keep their places.
  bool csv_tail;
};
const std::array<MetricColumn, kPathMetricCount>& pathMetrics();
// A column's value as the tables show it: the mean, and " ± " its 95 % half-width when
// there is more than one seed.
std::string formatMetric(const MetricColumn& column, const MeanInterval& m);

using MetricValues = std::array<double, kPathMetricCount>;

// One row of Table II: the greedy path of an algorithm across seeds.
struct AlgorithmSummary {
  std::string algorithm;
  std::vector<const RunResult*> runs;
  std::vector<MetricValues> per_run;  // parallel to `runs`
  std::vector<char> reached;          // reached the destination (within the battery, if it fails)
  std::array<MeanInterval, kPathMetricCount> metric;
  double optimal_return = 0.0;
  double reached_goal_fraction = 0.0;

  double gapPercent() const;
};

struct ResultsTable {
  std::vector<AlgorithmSummary> rows;
  std::optional<MobilitySpec> handovers;  // how they were counted, once they were
  std::optional<OutageSpec> outage;       // the same for the outage columns
  bool expected_outage = false;           // the channel has shadowing or fading
  bool battery = false;                   // the scenario gives one

  bool shows(PathMetric m) const;
};

// The path metrics of every run (energy from the scenario's vehicle); the channel's
// columns come with addHandovers. A path over the battery with vehicle.over_battery:
// fail counts as not reaching the destination.
ResultsTable summarise(const Scenario& scenario, const Experiment& experiment,
                       const std::vector<std::string>& algorithms);

// Flies every run's greedy path through `counter`'s UE state machine: handovers, their
// rate, ping-pongs, handover and radio link failures, interruption.
void addHandovers(ResultsTable& table, HandoverCounter& counter);
// The outage columns of every run's greedy path (cellular_channel/link_profile.h).
void addOutages(ResultsTable& table, OutageCounter& counter);

void printTable(std::ostream& out, const Scenario& scenario, const Experiment& experiment,
                const ResultsTable& table);
// Values mean ± 95% half-width, for papers.
std::string tableMarkdown(const Scenario& scenario, const Experiment& experiment,
                          const ResultsTable& table);
// One column per mean and half-width, exact numbers, for scripts.
std::string tableCsv(const ResultsTable& table);

}  // namespace skyroute
