#include "apps/report.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cellular_channel/channel_model.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;

double km(const RunResult& run) {
  return run.greedy.stats.length_m / 1000.0;
}

void writeFileAtomically(const fs::path& path, const std::string& content) {
  const fs::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  }
  fs::rename(temporary, path);
}

std::string cell(const char* format, const MeanInterval& m, double scale = 1.0) {
  char text[96];
  char value[32];
  std::snprintf(value, sizeof value, format, m.mean * scale);
  if (m.count > 1) {
    char hw[32];
    std::snprintf(hw, sizeof hw, format, m.half_width * scale);
    std::snprintf(text, sizeof text, "%s ± %s", value, hw);
  } else {
    std::snprintf(text, sizeof text, "%s", value);
  }
  return text;
}

// Pads to `width` characters on screen; "±" is two bytes but one character.
std::string pad(const std::string& text, std::size_t width) {
  std::size_t shown = 0;
  for (unsigned char c : text) shown += (c & 0xC0) != 0x80 ? 1 : 0;
  return shown >= width ? text + " " : text + std::string(width - shown, ' ');
}

nlohmann::json interval(const MeanInterval& m) {
  return {{"mean", m.mean}, {"ci95_half_width", m.half_width}, {"n", m.count}};
}

double gapPercent(const AlgorithmSummary& row) {
  return row.optimal_return != 0.0 ? 100.0 * row.gap.mean / std::fabs(row.optimal_return) : 0.0;
}

}  // namespace

std::string exactNumber(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

std::vector<AlgorithmSummary> summarise(const Experiment& experiment,
                                        const std::vector<std::string>& algorithms) {
  const double optimal = experiment.optimum.greedy.stats.episode_return;
  std::vector<AlgorithmSummary> rows;
  for (const auto& algorithm : algorithms) {
    AlgorithmSummary row;
    row.algorithm = algorithm;
    row.optimal_return = optimal;
    std::vector<double> steps, length, coverage, returns, gaps;
    int reached = 0;
    for (const RunResult& run : experiment.runs) {
      if (run.algorithm != algorithm) continue;
      const EpisodeStats& s = run.greedy.stats;
      row.runs.push_back(&run);
      steps.push_back(s.steps);
      length.push_back(km(run));
      coverage.push_back(s.coverageReliability());
      returns.push_back(s.episode_return);
      gaps.push_back(s.episode_return - optimal);
      reached += s.reached_goal ? 1 : 0;
    }
    row.steps = meanInterval95(steps);
    row.length_km = meanInterval95(length);
    row.coverage_reliability = meanInterval95(coverage);
    row.episode_return = meanInterval95(returns);
    row.gap = meanInterval95(gaps);
    row.reached_goal_fraction = row.runs.empty() ? 0.0 : double(reached) / double(row.runs.size());
    rows.push_back(row);
  }
  return rows;
}

void addHandovers(std::vector<AlgorithmSummary>& rows, HandoverCounter& counter) {
  for (AlgorithmSummary& row : rows) {
    std::vector<double> counts;
    row.handovers_per_run.clear();
    for (const RunResult* run : row.runs) {
      row.handovers_per_run.push_back(counter.count(run->greedy.path));
      counts.push_back(row.handovers_per_run.back());
    }
    row.handovers = meanInterval95(counts);
  }
}

void addHandovers(std::vector<AlgorithmSummary>& rows, const Scenario& scenario) {
  const auto model = makeChannelModel(scenario);
  HandoverCounter counter(scenario, *model);
  addHandovers(rows, counter);
}

void printTable(std::ostream& out, const Scenario& scenario, const Experiment& experiment,
                const std::vector<AlgorithmSummary>& rows) {
  const int seeds = rows.empty() ? 0 : static_cast<int>(rows.front().runs.size());
  char line[512];
  out << "Table II: " << scenario.name << " (" << scenario.source_file << "), channel "
      << experiment.channel_model << ", " << scenario.grid.cols() << "x" << scenario.grid.rows()
      << " cells of " << scenario.grid.cellSize() << " m, " << seeds << " seed"
      << (seeds == 1 ? "" : "s") << ", " << scenario.learning.episodes
      << " episodes; greedy path, mean ± 95% CI\n";
  const bool handovers = !rows.empty() && rows.front().handovers.count > 0;
  out << pad("algorithm", 16) << pad("steps", 17) << pad("length km", 19) << pad("coverage %", 17)
      << (handovers ? pad("handovers", 15) : "") << pad("return", 19) << pad("gap to optimum", 25)
      << "reached\n";
  for (const AlgorithmSummary& row : rows) {
    const double percent = gapPercent(row);
    char gap[64];
    std::snprintf(gap, sizeof gap, "%s (%+.1f%%)", cell("%.2f", row.gap).c_str(), percent);
    std::snprintf(line, sizeof line, "%3.0f%%\n", 100.0 * row.reached_goal_fraction);
    out << pad(row.algorithm, 16) << pad(cell("%.1f", row.steps), 17)
        << pad(cell("%.2f", row.length_km), 19)
        << pad(cell("%.1f", row.coverage_reliability, 100.0), 17)
        << (handovers ? pad(cell("%.1f", row.handovers), 15) : "")
        << pad(cell("%.2f", row.episode_return), 19) << pad(gap, 25) << line;
  }
  std::snprintf(line, sizeof line,
                "optimum: return %.2f, %d steps, %.2f km, coverage %.1f%%; %lld episodes, "
                "%lld learner steps in %.2f s\n",
                experiment.optimum.greedy.stats.episode_return,
                experiment.optimum.greedy.stats.steps, km(experiment.optimum),
                100.0 * experiment.optimum.greedy.stats.coverageReliability(), experiment.episodes,
                experiment.learner_steps, experiment.seconds);
  out << line;
}

nlohmann::json summaryJson(const Scenario& scenario, const Experiment& experiment,
                           const std::vector<AlgorithmSummary>& rows) {
  nlohmann::json summary;
  summary["scenario"] = {
      {"name", scenario.name},
      {"file", scenario.source_file},
      {"grid",
       {{"cols", scenario.grid.cols()},
        {"rows", scenario.grid.rows()},
        {"cell_size_m", scenario.grid.cellSize()}}},
      {"altitude_m", scenario.altitude_m},
      {"sites", scenario.sites.size()},
      {"start", {scenario.start.x, scenario.start.y}},
      {"goal", {scenario.goal.x, scenario.goal.y}},
      {"actions", actionSetName(scenario.actions)},
      {"channel_model", experiment.channel_model},
      {"episodes", scenario.learning.episodes},
      {"max_steps", scenario.max_steps},
      {"gamma", scenario.learning.gamma},
  };
  summary["algorithms"] = nlohmann::json::object();
  for (const AlgorithmSummary& row : rows) {
    nlohmann::json per_seed = nlohmann::json::array();
    for (const RunResult* run : row.runs) {
      const EpisodeStats& s = run->greedy.stats;
      per_seed.push_back({{"seed", run->seed},
                          {"steps", s.steps},
                          {"length_km", km(*run)},
                          {"coverage_reliability", s.coverageReliability()},
                          {"return", s.episode_return},
                          {"gap", s.episode_return - row.optimal_return},
                          {"reached_goal", s.reached_goal}});
      if (per_seed.size() <= row.handovers_per_run.size()) {
        per_seed.back()["handovers"] = row.handovers_per_run[per_seed.size() - 1];
      }
    }
    summary["algorithms"][row.algorithm] = {
        {"steps", row.steps.mean},
        {"length_km", row.length_km.mean},
        {"coverage_reliability", row.coverage_reliability.mean},
        {"return", row.episode_return.mean},
        {"optimal_return", row.optimal_return},
        {"gap", row.gap.mean},
        {"reached_goal_fraction", row.reached_goal_fraction},
        {"intervals",
         {{"steps", interval(row.steps)},
          {"length_km", interval(row.length_km)},
          {"coverage_reliability", interval(row.coverage_reliability)},
          {"return", interval(row.episode_return)},
          {"gap", interval(row.gap)}}},
        {"per_seed", per_seed},
    };
    if (row.handovers.count > 0) {
      summary["algorithms"][row.algorithm]["handovers"] = row.handovers.mean;
      summary["algorithms"][row.algorithm]["intervals"]["handovers"] = interval(row.handovers);
    }
  }
  return summary;
}

std::string tableMarkdown(const Scenario& scenario, const Experiment& experiment,
                          const std::vector<AlgorithmSummary>& rows) {
  const int seeds = rows.empty() ? 0 : static_cast<int>(rows.front().runs.size());
  std::string md = "**Table II.** " + scenario.name + ", channel model `" +
                   experiment.channel_model + "`, " + std::to_string(seeds) +
                   (seeds == 1 ? " seed" : " seeds") + ", " +
                   std::to_string(scenario.learning.episodes) +
                   " episodes; the greedy path after training, mean ± 95% confidence interval "
                   "across seeds.\n\n";
  const bool handovers = !rows.empty() && rows.front().handovers.count > 0;
  md += "| algorithm | steps | length (km) | coverage reliability (%) | ";
  md += handovers ? "handovers | " : "";
  md += "return | gap to optimum | gap (%) | reached destination |\n";
  md += handovers ? "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n"
                  : "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  char line[512];
  for (const AlgorithmSummary& row : rows) {
    const std::string handover_cell = handovers ? cell("%.1f", row.handovers) + " | " : "";
    std::snprintf(line, sizeof line, "| %s | %s | %s | %s | %s%s | %s | %+.1f | %.0f%% |\n",
                  row.algorithm.c_str(), cell("%.1f", row.steps).c_str(),
                  cell("%.2f", row.length_km).c_str(),
                  cell("%.1f", row.coverage_reliability, 100.0).c_str(), handover_cell.c_str(),
                  cell("%.2f", row.episode_return).c_str(), cell("%.2f", row.gap).c_str(),
                  gapPercent(row), 100.0 * row.reached_goal_fraction);
    md += line;
  }
  if (handovers) {
    md +=
        "\nHandovers: serving-cell changes along the greedy path (A3 offset 3 dB, "
        "time-to-trigger 320 ms, links sampled every 10 m).\n";
  }
  return md;
}

std::string tableCsv(const std::vector<AlgorithmSummary>& rows) {
  std::string csv =
      "algorithm,seeds,steps_mean,steps_ci95,length_km_mean,length_km_ci95,"
      "coverage_reliability_mean,coverage_reliability_ci95,return_mean,return_ci95,gap_mean,"
      "gap_ci95,gap_percent,reached_goal_fraction,optimal_return,handovers_mean,handovers_ci95\n";
  for (const AlgorithmSummary& row : rows) {
    csv += row.algorithm + "," + std::to_string(row.runs.size());
    for (const MeanInterval* m :
         {&row.steps, &row.length_km, &row.coverage_reliability, &row.episode_return, &row.gap}) {
      csv += "," + exactNumber(m->mean) + "," + exactNumber(m->half_width);
    }
    csv += "," + exactNumber(gapPercent(row)) + "," + exactNumber(row.reached_goal_fraction) + "," +
           exactNumber(row.optimal_return) + "," +
           (row.handovers.count > 0
                ? exactNumber(row.handovers.mean) + "," + exactNumber(row.handovers.half_width)
                : std::string(",")) +
           "\n";
  }
  return csv;
}

std::vector<std::string> writeTables(const std::string& directory, const Scenario& scenario,
                                     const Experiment& experiment,
                                     const std::vector<AlgorithmSummary>& rows) {
  const fs::path dir(directory);
  fs::create_directories(dir);
  writeFileAtomically(dir / "table.md", tableMarkdown(scenario, experiment, rows));
  writeFileAtomically(dir / "table.csv", tableCsv(rows));
  return {(dir / "table.md").string(), (dir / "table.csv").string()};
}

void writeOutputs(const std::string& directory, const Scenario& scenario,
                  const Experiment& experiment, const std::vector<AlgorithmSummary>& rows) {
  const fs::path dir(directory);
  fs::create_directories(dir);

  const nlohmann::json summary = summaryJson(scenario, experiment, rows);
  writeFileAtomically(dir / "summary.json", summary.dump(2) + "\n");

  std::string curves = "algorithm,seed,episode,return,steps,coverage_reliability,epsilon\n";
  std::string paths = "algorithm,seed,step,cell_x,cell_y\n";
  for (const RunResult& run : experiment.runs) {
    const std::string prefix = run.algorithm + "," + std::to_string(run.seed) + ",";
    for (const EpisodeRecord& e : run.curve) {
      curves += prefix + std::to_string(e.episode) + "," + exactNumber(e.episode_return) + "," +
                std::to_string(e.steps) + "," + exactNumber(e.coverage_reliability) + "," +
                exactNumber(e.epsilon) + "\n";
    }
    for (std::size_t step = 0; step < run.greedy.path.size(); ++step) {
      paths += prefix + std::to_string(step) + "," + std::to_string(run.greedy.path[step].x) + "," +
               std::to_string(run.greedy.path[step].y) + "\n";
    }
  }
  writeFileAtomically(dir / "curves.csv", curves);
  writeFileAtomically(dir / "paths.csv", paths);
}

}  // namespace skyroute
