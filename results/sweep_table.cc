#include "results/sweep_table.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "common/algorithm_table.h"
#include "common/file_io.h"
#include "common/run_result.h"
#include "results/result_files.h"
#include "viz_render/render.h"

namespace skyroute {
namespace {

// The sweep table's metrics, in its column order.
constexpr PathMetric kSweepMetrics[] = {kLengthKm, kCoverage, kEnergyWh, kLongestOutageS, kReturn};

// a dominates b: no worse on both objectives (x minimised or maximised as flagged, y
// minimised), better on one.
bool dominates(double ax, double ay, double bx, double by, bool maximise_x) {
  const bool x_no_worse = maximise_x ? ax >= bx : ax <= bx;
  const bool x_better = maximise_x ? ax > bx : ax < bx;
  return x_no_worse && ay <= by && (x_better || ay < by);
}

double mean(const SweepRow& r, PathMetric m) {
  return r.summary->metric[m].mean;
}

void markDominated(std::vector<SweepRow>& rows) {
  for (SweepRow& b : rows) {
    if (!b.complete) continue;
    for (const SweepRow& a : rows) {
      if (&a == &b || !a.complete) continue;
      b.dominated_length_coverage =
          b.dominated_length_coverage || dominates(mean(a, kCoverage), mean(a, kLengthKm),
                                                   mean(b, kCoverage), mean(b, kLengthKm), true);
      b.dominated_energy_outage = b.dominated_energy_outage ||
                                  dominates(mean(a, kLongestOutageS), mean(a, kEnergyWh),
                                            mean(b, kLongestOutageS), mean(b, kEnergyWh), false);
    }
  }
}

std::vector<double> returnsOf(const AlgorithmSummary& row) {
  std::vector<double> returns;
  for (const MetricValues& v : row.per_run) returns.push_back(v[kReturn]);
  return returns;
}

std::string valuesText(const std::vector<double>& values, const char* separator) {
  std::string text;
  for (std::size_t i = 0; i < values.size(); ++i)
    text += (i ? separator : "") + plainNumber(values[i]);
  return text;
}

std::string keysText(const std::vector<std::string>& keys, const char* separator) {
  std::string text;
  for (std::size_t i = 0; i < keys.size(); ++i) text += (i ? separator : "") + keys[i];
  return text;
}

}  // namespace

SweepTable sweepTable(const std::vector<std::string>& keys,
                      const std::vector<SweepPointTable>& points) {
  SweepTable table;
  table.keys = keys;
  table.points = points.size();
  for (const SweepPointTable& point : points) {
    std::vector<const AlgorithmSummary*> learners;
    for (const AlgorithmSummary& row : point.table->rows) {
      table.rows.push_back({point.values, &row, row.reached_goal_fraction == 1.0});
      if (row.algorithm != kOptimalName) learners.push_back(&row);
    }
    for (std::size_t i = 0; i < learners.size(); ++i) {
      for (std::size_t j = i + 1; j < learners.size(); ++j) {
        table.comparisons.push_back({point.values, learners[i]->algorithm, learners[j]->algorithm,
                                     learners[i]->metric[kReturn].mean,
                                     learners[j]->metric[kReturn].mean,
                                     welchTest(returnsOf(*learners[i]), returnsOf(*learners[j]))});
      }
    }
  }
  markDominated(table.rows);
  return table;
}

std::string sweepCsv(const SweepTable& table) {
  std::string csv = keysText(table.keys, ",") + ",algorithm,seeds,reached_goal_fraction";
  for (PathMetric m : kSweepMetrics)
    csv += std::string(",") + pathMetrics()[m].key + "_mean," + pathMetrics()[m].key + "_ci95";
  csv += ",dominated_length_coverage,dominated_energy_outage\n";
  for (const SweepRow& r : table.rows) {
    csv += valuesText(r.values, ",") + "," + r.summary->algorithm + "," +
           std::to_string(r.summary->runs.size()) + "," +
           exactNumber(r.summary->reached_goal_fraction);
    for (PathMetric m : kSweepMetrics) {
      csv += "," + exactNumber(r.summary->metric[m].mean) + "," +
             exactNumber(r.summary->metric[m].half_width);
    }
    csv += std::string(",") + (r.dominated_length_coverage ? "1" : "0") + "," +
           (r.dominated_energy_outage ? "1" : "0") + "\n";
  }
  return csv;
}

std::string welchCsv(const SweepTable& table) {
  std::string csv =
      keysText(table.keys, ",") + ",first,second,first_return,second_return,t,dof,p\n";
  for (const SweepComparison& c : table.comparisons) {
    csv += valuesText(c.values, ",") + "," + c.first + "," + c.second + "," +
           exactNumber(c.first_mean) + "," + exactNumber(c.second_mean) + "," +
           exactNumber(c.test.t) + "," + exactNumber(c.test.dof) + "," +
           exactNumber(c.test.p_value) + "\n";
  }
  return csv;
}

std::string sweepMarkdown(const SweepTable& table, const std::string& scenario_name) {
  char cell[96];
  std::string rule = "|";
  for (std::size_t i = 0; i < table.keys.size(); ++i) rule += "---:|";
  std::string md = "**Sweep** of " + scenario_name + " over " + keysText(table.keys, ", ") +
                   ": the greedy path after training, mean ± 95% interval across seeds; "
                   "*dominated* on the length-coverage front (L-C) and the "
                   "energy-outage front (E-O).\n\n| " +
                   keysText(table.keys, " | ") +
                   " | algorithm | length (km) | coverage (%) | energy (Wh) | longest outage (s) "
                   "| return | reached | dominated |\n" +
                   rule + "---|---:|---:|---:|---:|---:|---:|---|\n";
  if (table.planned_points > table.points) {
    md.insert(md.find("\n\n") + 2, "*Partial*: " + std::to_string(table.points) + " of " +
                                       std::to_string(table.planned_points) +
                                       " points finished (the sweep was stopped, or is "
                                       "still running).\n\n");
  }
  for (const SweepRow& r : table.rows) {
    md += "| " + valuesText(r.values, " | ") + " | " + r.summary->algorithm + " | ";
    for (PathMetric m : kSweepMetrics)
      md += formatMetric(pathMetrics()[m], r.summary->metric[m]) + " | ";
    std::snprintf(cell, sizeof cell, "%.0f%%", 100.0 * r.summary->reached_goal_fraction);
    const std::string dominated = std::string(r.dominated_length_coverage ? "L-C " : "") +
                                  (r.dominated_energy_outage ? "E-O" : "");
    md += std::string(cell) + " | " + (dominated.empty() ? "no" : dominated) + " |\n";
  }
  if (!table.comparisons.empty()) {
    md +=
        "\nWelch's two-sided t test of the learners' returns across seeds, at every point:\n\n| " +
        keysText(table.keys, " | ") + " | first | second | returns | t | p |\n" + rule +
        "---|---|---:|---:|---:|\n";
    for (const SweepComparison& c : table.comparisons) {
      std::snprintf(cell, sizeof cell, "%.3f vs %.3f | %.2f | %.3g", c.first_mean, c.second_mean,
                    c.test.t, c.test.p_value);
      md += "| " + valuesText(c.values, " | ") + " | " + c.first + " | " + c.second + " | " + cell +
            " |\n";
    }
  }
  return md;
}

std::vector<FrontPlot> frontPlots(const SweepTable& table) {
  std::vector<FrontPlot> plots(2);
  plots[0].x_label = "coverage reliability (%)";
  plots[0].y_label = "route length (km)";
  plots[1].x_label = "longest outage (s)";
  plots[1].y_label = "energy (Wh)";
  for (const SweepRow& r : table.rows) {
    if (!r.complete) continue;  // a route that does not arrive is on no front
    for (std::size_t i = 0; i < plots.size(); ++i) {
      auto& series = plots[i].series;
      auto it = std::find_if(series.begin(), series.end(), [&](const FrontSeries& s) {
        return s.label == displayName(r.summary->algorithm);
      });
      if (it == series.end()) {
        const bool optimum = r.summary->algorithm == kOptimalName;
        FrontSeries s{
            displayName(r.summary->algorithm), colourOf(r.summary->algorithm), optimum, {}};
        it = optimum ? series.insert(series.begin(), s) : series.insert(series.end(), s);
      }
      const auto& m = r.summary->metric;
      it->points.push_back(i == 0 ? FrontPoint{100.0 * m[kCoverage].mean, m[kLengthKm].mean,
                                               100.0 * m[kCoverage].half_width,
                                               m[kLengthKm].half_width, r.dominated_length_coverage}
                                  : FrontPoint{m[kLongestOutageS].mean, m[kEnergyWh].mean,
                                               m[kLongestOutageS].half_width,
                                               m[kEnergyWh].half_width, r.dominated_energy_outage});
    }
  }
  return plots;
}

std::vector<std::string> writeSweepFiles(const std::string& directory, const SweepTable& table,
                                         const std::string& scenario_name) {
  namespace fs = std::filesystem;
  fs::create_directories(directory);
  const fs::path dir(directory);
  const std::vector<std::pair<std::string, std::string>> files = {
      {(dir / "sweep.csv").string(), sweepCsv(table)},
      {(dir / "sweep.md").string(), sweepMarkdown(table, scenario_name)},
      {(dir / "welch.csv").string(), welchCsv(table)}};
  writeFilesAtomically(files);
  const std::string front = (dir / "front.png").string();
  writePng(drawFronts(frontPlots(table),
                      scenario_name + ": the trade-off over " + keysText(table.keys, ", "),
                      RenderOptions{}),
           front);
  return {files[0].first, files[1].first, files[2].first, front};
}

}  // namespace skyroute
