#include "results/table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "common/number_text.h"
#include "sim_world/flight_energy.h"

namespace skyroute {
namespace {}  // namespace

std::string formatMetric(const MetricColumn& column, const MeanInterval& m) {
  char value[32];
  std::snprintf(value, sizeof value, column.format, m.mean * column.scale);
  if (m.count <= 1) return value;
  char hw[32];
  std::snprintf(hw, sizeof hw, column.format, m.half_width * column.scale);
  return std::string(value) + " ± " + hw;
}

namespace {

// Pads to `width` characters on screen; "±" is two bytes but one character.
std::string pad(const std::string& text, std::size_t width) {
  std::size_t shown = 0;
  for (unsigned char c : text) shown += (c & 0xC0) != 0x80 ? 1 : 0;
  return shown >= width ? text + " " : text + std::string(width - shown, ' ');
}

int seedCount(const ResultsTable& table) {
  return table.rows.empty() ? 0 : static_cast<int>(table.rows.front().runs.size());
}

MetricValues valuesOf(const RunResult& run, double optimal, const FlightEnergy& flight) {
  const EpisodeStats& s = run.greedy.stats;
  MetricValues v{};
  v[kSteps] = s.steps;
  v[kLengthKm] = s.length_m / 1000.0;
  v[kCoverage] = s.coverageReliability();
  const PathEnergy energy = flight.ofPath(run.greedy.path);
  v[kEnergyWh] = energy.wattHours();
  v[kJoulesPerKm] = energy.joulesPerKm();
  v[kOverBattery] = flight.overBattery(energy) ? 1.0 : 0.0;
  v[kReturn] = s.episode_return;
  v[kGap] = s.episode_return - optimal;
  return v;
}

void summariseMetric(AlgorithmSummary& row, PathMetric m) {
  std::vector<double> values;
  for (const MetricValues& v : row.per_run) values.push_back(v[m]);
  row.metric[m] = meanInterval95(values);
}

}  // namespace

const std::array<MetricColumn, kPathMetricCount>& pathMetrics() {
  static const std::array<MetricColumn, kPathMetricCount> columns = {{
      {"steps", "steps", "steps", 17, "%.1f", 1.0, true, MetricNeeds::kPath, false},
      {"length_km", "length (km)", "length km", 19, "%.2f", 1.0, false, MetricNeeds::kPath, false},
      {"coverage_reliability", "coverage reliability (%)", "coverage %", 17, "%.1f", 100.0, false,
       MetricNeeds::kPath, false},
      {"handovers", "handovers", "handovers", 15, "%.1f", 1.0, true, MetricNeeds::kHandovers, true},
      {"energy_wh", "energy (Wh)", "energy Wh", 17, "%.2f", 1.0, false, MetricNeeds::kPath, true},
      {"energy_j_per_km", "energy (J/km)", "J/km", 17, "%.0f", 1.0, false, MetricNeeds::kPath,
       true},
      {"over_battery", "over battery (% of seeds)", "over batt %", 14, "%.0f", 100.0, true,
       MetricNeeds::kBattery, true},
      {"outage_share", "outage (% of time)", "outage %", 14, "%.1f", 100.0, false,
       MetricNeeds::kOutage, true},
      {"outages", "outages", "outages", 14, "%.1f", 1.0, true, MetricNeeds::kOutage, true},
      {"longest_outage_m", "longest outage (m)", "longest out m", 16, "%.0f", 1.0, false,
       MetricNeeds::kOutage, true},
      {"longest_outage_s", "longest outage (s)", "longest out s", 16, "%.1f", 1.0, false,
       MetricNeeds::kOutage, true},
      {"expected_outage", "expected outage (% of time)", "E[outage] %", 14, "%.1f", 100.0, false,
       MetricNeeds::kExpectedOutage, true},
      {"handovers_per_km", "handovers per km", "HO/km", 12, "%.2f", 1.0, false,
       MetricNeeds::kHandovers, true},
      {"ping_pongs", "ping-pongs", "ping-pong", 12, "%.1f", 1.0, true, MetricNeeds::kHandovers,
       true},
      {"handover_failures", "handover failures", "HOF", 10, "%.1f", 1.0, true,
       MetricNeeds::kHandovers, true},
      {"radio_link_failures", "radio link failures", "RLF", 10, "%.1f", 1.0, true,
       MetricNeeds::kHandovers, true},
      {"interruption_s", "interruption (s)", "interrupt s", 13, "%.2f", 1.0, false,
       MetricNeeds::kHandovers, true},
      {"return", "return", "return", 19, "%.2f", 1.0, false, MetricNeeds::kPath, false},
      {"gap", "gap to optimum", "gap to optimum", 25, "%.2f", 1.0, false, MetricNeeds::kPath,
       false},
  }};
  return columns;
}

bool ResultsTable::shows(PathMetric m) const {
  switch (pathMetrics()[m].needs) {
    case MetricNeeds::kPath:
      return true;
    case MetricNeeds::kHandovers:
      return handovers.has_value();
    case MetricNeeds::kOutage:
      return outage.has_value();
    case MetricNeeds::kExpectedOutage:
      return expected_outage;
    case MetricNeeds::kBattery:
      return battery;
  }
  return false;
}

double AlgorithmSummary::gapPercent() const {
  return optimal_return != 0.0 ? 100.0 * metric[kGap].mean / std::fabs(optimal_return) : 0.0;
}

ResultsTable summarise(const Scenario& scenario, const Experiment& experiment,
                       const std::vector<std::string>& algorithms) {
  const double optimal = experiment.optimum.greedy.stats.episode_return;
  const FlightEnergy flight(scenario);
  const bool over_battery_fails = scenario.vehicle.over_battery == OverBattery::kFail;
  ResultsTable table;
  table.battery = flight.usableJoules().has_value();
  for (const auto& algorithm : algorithms) {
    AlgorithmSummary row;
    row.algorithm = algorithm;
    row.optimal_return = optimal;
    int reached = 0;
    for (const RunResult& run : experiment.runs) {
      if (run.algorithm != algorithm) continue;
      row.runs.push_back(&run);
      row.per_run.push_back(valuesOf(run, optimal, flight));
      const bool over = row.per_run.back()[kOverBattery] != 0.0;
      row.reached.push_back(run.greedy.stats.reached_goal && !(over && over_battery_fails));
      reached += row.reached.back();
    }
    for (int m = 0; m < kPathMetricCount; ++m)
      if (table.shows(PathMetric(m))) summariseMetric(row, static_cast<PathMetric>(m));
    row.reached_goal_fraction = row.runs.empty() ? 0.0 : double(reached) / double(row.runs.size());
    table.rows.push_back(row);
  }
  return table;
}

void addHandovers(ResultsTable& table, HandoverCounter& counter) {
  std::vector<const std::vector<Cell>*> paths;
  for (const AlgorithmSummary& row : table.rows)
    for (const RunResult* run : row.runs) paths.push_back(&run->greedy.path);
  counter.flyAll(paths);
  for (AlgorithmSummary& row : table.rows) {
    for (std::size_t i = 0; i < row.runs.size(); ++i) {
      const MobilityMetrics& m = counter.metrics(row.runs[i]->greedy.path);
      MetricValues& v = row.per_run[i];
      v[kHandovers] = m.handovers, v[kHandoversPerKm] = m.handoversPerKm();
      v[kPingPongs] = m.ping_pongs, v[kHandoverFailures] = m.handover_failures;
      v[kRadioLinkFailures] = m.radio_link_failures, v[kInterruptionS] = m.interruption_s;
    }
    for (PathMetric m : {kHandovers, kHandoversPerKm, kPingPongs, kHandoverFailures,
                         kRadioLinkFailures, kInterruptionS})
      summariseMetric(row, m);
  }
  table.handovers = counter.spec();
}

void addOutages(ResultsTable& table, OutageCounter& counter) {
  for (AlgorithmSummary& row : table.rows) {
    for (std::size_t i = 0; i < row.runs.size(); ++i) {
      const OutageMetrics& o = counter.measure(row.runs[i]->greedy.path);
      MetricValues& v = row.per_run[i];
      v[kOutageShare] = o.share, v[kOutages] = o.count;
      v[kLongestOutageM] = o.longest_m, v[kLongestOutageS] = o.longest_s;
      v[kExpectedOutage] = o.expected_share.value_or(0.0);
      table.expected_outage = table.expected_outage || o.expected_share.has_value();
    }
  }
  table.outage = counter.spec();
  for (AlgorithmSummary& row : table.rows) {
    for (PathMetric m : {kOutageShare, kOutages, kLongestOutageM, kLongestOutageS, kExpectedOutage})
      if (table.shows(m)) summariseMetric(row, m);
  }
}

namespace {

// The terminal shows two blocks, each narrow enough for a wide terminal: the paper's
// Table II (length, coverage, handovers, return, gap, reached), then the energy and
// the C2 link's outages (docs/metrics.md), when the table has them.
bool energyOrLink(int m) {
  return m >= kEnergyWh && m <= kInterruptionS;
}

void printBlock(std::ostream& out, const ResultsTable& table, std::size_t name_width,
                bool energy_and_link) {
  const auto& columns = pathMetrics();
  const auto shown = [&](int m) {
    return table.shows(PathMetric(m)) && energyOrLink(m) == energy_and_link;
  };
  const auto trimmed = [](std::string text) {
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text + "\n";
  };
  std::string heading = pad("algorithm", name_width);
  for (int m = 0; m < kPathMetricCount; ++m)
    if (shown(m)) heading += pad(columns[m].short_heading, columns[m].terminal_width);
  out << trimmed(heading + (energy_and_link ? "" : "reached"));
  char line[64];
  for (const AlgorithmSummary& row : table.rows) {
    std::string text = pad(row.algorithm, name_width);
    for (int m = 0; m < kPathMetricCount; ++m) {
      if (!shown(m)) continue;
      std::string value = formatMetric(columns[m], row.metric[m]);
      if (m == kGap) {
        std::snprintf(line, sizeof line, " (%+.1f%%)", row.gapPercent());
        value += line;
      }
      text += pad(value, columns[m].terminal_width);
    }
    if (!energy_and_link) {
      std::snprintf(line, sizeof line, "%3.0f%%", 100.0 * row.reached_goal_fraction);
      text += line;
    }
    out << trimmed(text);
  }
}

}  // namespace

void printTable(std::ostream& out, const Scenario& scenario, const Experiment& experiment,
                const ResultsTable& table) {
  const int seeds = seedCount(table);
  out << "Table II: " << scenario.name << " (" << scenario.source_file << "), channel "
      << experiment.channel_model << ", " << scenario.grid.cols() << "x" << scenario.grid.rows()
      << " cells of " << scenario.grid.cellSize() << " m, " << seeds << " seed"
      << (seeds == 1 ? "" : "s") << ", " << scenario.learning.episodes
      << " episodes; greedy path, mean ± 95% CI\n";
  std::size_t name_width = 16;  // the longest name and a space ("prioritized_sweeping")
  for (const AlgorithmSummary& row : table.rows)
    name_width = std::max(name_width, row.algorithm.size() + 1);
  printBlock(out, table, name_width, false);
  bool any_energy_or_link = false;
  for (int m = 0; m < kPathMetricCount; ++m)
    any_energy_or_link = any_energy_or_link || (energyOrLink(m) && table.shows(PathMetric(m)));
  if (any_energy_or_link) {
    out << "energy and the C2 link along the same paths:\n";
    printBlock(out, table, name_width, true);
  }
  const EpisodeStats& optimum = experiment.optimum.greedy.stats;
  char line[512];
  std::snprintf(line, sizeof line,
                "optimum: return %.2f, %d steps, %.2f km, coverage %.1f%%; %lld episodes, "
                "%lld learner steps in %.2f s\n",
                optimum.episode_return, optimum.steps, optimum.length_m / 1000.0,
                100.0 * optimum.coverageReliability(), experiment.episodes,
                experiment.learner_steps, experiment.seconds);
  out << line;
}

std::string tableMarkdown(const Scenario& scenario, const Experiment& experiment,
                          const ResultsTable& table) {
  const int seeds = seedCount(table);
  std::string md = "**Table II.** " + scenario.name + ", channel model `" +
                   experiment.channel_model + "`, " + std::to_string(seeds) +
                   (seeds == 1 ? " seed" : " seeds") + ", " +
                   std::to_string(scenario.learning.episodes) +
                   " episodes; the greedy path after training, mean ± 95% confidence interval "
                   "across seeds.\n\n";
  const auto& columns = pathMetrics();
  std::string heading = "| algorithm | ", rule = "|---|";
  for (int m = 0; m < kPathMetricCount; ++m) {
    if (!table.shows(PathMetric(m))) continue;
    heading += std::string(columns[m].heading) + " | ";
    rule += "---:|";
  }
  md += heading + "gap (%) | reached destination |\n" + rule + "---:|---:|\n";
  char tail[64];
  for (const AlgorithmSummary& row : table.rows) {
    md += "| " + row.algorithm + " | ";
    for (int m = 0; m < kPathMetricCount; ++m)
      if (table.shows(PathMetric(m))) md += formatMetric(columns[m], row.metric[m]) + " | ";
    std::snprintf(tail, sizeof tail, "%+.1f | %.0f%% |\n", row.gapPercent(),
                  100.0 * row.reached_goal_fraction);
    md += tail;
  }
  if (table.handovers) {
    md += "\nHandovers: the UE's mobility along the greedy path (" +
          describeMobility(*table.handovers) + "; docs/metrics.md).\n";
  }
  if (table.outage) {
    char spec[160];
    std::snprintf(
        spec, sizeof spec, "strongest site's SINR is below %g dB%s, sampled every %g m",
        table.outage->sinr_db,
        table.outage->rsrp_dbm
            ? (" or its RSRP below " + exactNumber(*table.outage->rsrp_dbm) + " dBm").c_str()
            : "",
        table.outage->sample_m);
    md += std::string("\nOutage: the C2 link is out where the ") + spec +
          "; time at the scenario's speed.\n";
  }
  md +=
      "\nEnergy: rotary-wing propulsion (Zeng, Xu & Zhang 2019) of the flown path, "
      "stops and accelerations included (docs/metrics.md).\n";
  return md;
}

std::string tableCsv(const ResultsTable& table) {
  const auto& columns = pathMetrics();
  std::vector<int> first, last;
  for (int m = 0; m < kPathMetricCount; ++m) (columns[m].csv_tail ? last : first).push_back(m);
  std::string csv = "algorithm,seeds";
  for (int m : first)
    csv += std::string(",") + columns[m].key + "_mean," + columns[m].key + "_ci95";
  csv += ",gap_percent,reached_goal_fraction,optimal_return";
  for (int m : last) csv += std::string(",") + columns[m].key + "_mean," + columns[m].key + "_ci95";
  csv += "\n";
  for (const AlgorithmSummary& row : table.rows) {
    csv += row.algorithm + "," + std::to_string(row.runs.size());
    for (int m : first)
      csv += "," + exactNumber(row.metric[m].mean) + "," + exactNumber(row.metric[m].half_width);
    csv += "," + exactNumber(row.gapPercent()) + "," + exactNumber(row.reached_goal_fraction) +
           "," + exactNumber(row.optimal_return);
    for (int m : last) {
      csv += table.shows(PathMetric(m)) ? "," + exactNumber(row.metric[m].mean) + "," +
                                              exactNumber(row.metric[m].half_width)
                                        : std::string(",,");
    }
    csv += "\n";
  }
  return csv;
}

}  // namespace skyroute
