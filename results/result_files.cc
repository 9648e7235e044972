#include "results/result_files.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "common/error.h"
#include "common/file_io.h"
#include "results/json_input.h"

namespace skyroute {
namespace {

// paths.csv's columns; `layer` is the altitude layer (0 the lowest of flight.altitudes_m).
constexpr const char* kPathsHeader = "algorithm,seed,step,cell_x,cell_y,layer";

namespace fs = std::filesystem;

nlohmann::json interval(const MeanInterval& m) {
  return {{"mean", m.mean}, {"ci95_half_width", m.half_width}, {"n", m.count}};
}

nlohmann::json metricValue(const MetricColumn& column, double value) {
  return column.integral ? nlohmann::json(static_cast<int>(value)) : nlohmann::json(value);
}

nlohmann::json scenarioJson(const Scenario& scenario, const Experiment& experiment) {
  return {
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
}

nlohmann::json rowJson(const ResultsTable& table, const AlgorithmSummary& row) {
  const auto& columns = pathMetrics();
  nlohmann::json json = {{"optimal_return", row.optimal_return},
                         {"reached_goal_fraction", row.reached_goal_fraction}};
  nlohmann::json per_seed = nlohmann::json::array();
  for (std::size_t i = 0; i < row.runs.size(); ++i) {
    nlohmann::json seed = {{"seed", row.runs[i]->seed}, {"reached_goal", row.reached[i] != 0}};
    for (int m = 0; m < kPathMetricCount; ++m)
      if (table.shows(PathMetric(m)))
        seed[columns[m].key] = metricValue(columns[m], row.per_run[i][m]);
    per_seed.push_back(seed);
  }
  for (int m = 0; m < kPathMetricCount; ++m) {
    if (!table.shows(PathMetric(m))) continue;
    json[columns[m].key] = row.metric[m].mean;
    json["intervals"][columns[m].key] = interval(row.metric[m]);
  }
  json["per_seed"] = per_seed;
  return json;
}

std::string curvesCsv(const Experiment& experiment) {
  std::string curves = "algorithm,seed,episode,return,steps,coverage_reliability,epsilon\n";
  for (const RunResult& run : experiment.runs) {
    const std::string prefix = run.algorithm + "," + std::to_string(run.seed) + ",";
    for (const EpisodeRecord& e : run.curve) {
      curves += prefix + std::to_string(e.episode) + "," + exactNumber(e.episode_return) + "," +
                std::to_string(e.steps) + "," + exactNumber(e.coverage_reliability) + "," +
                exactNumber(e.epsilon) + "\n";
    }
  }
  return curves;
}

std::string pathsCsv(const Experiment& experiment) {
  std::string paths = std::string(kPathsHeader) + "\n";
  for (const RunResult& run : experiment.runs) {
    const std::string prefix = run.algorithm + "," + std::to_string(run.seed) + ",";
    for (std::size_t step = 0; step < run.greedy.path.size(); ++step) {
      const Cell c = run.greedy.path[step];
      paths += prefix + std::to_string(step) + "," + std::to_string(c.x) + "," +
               std::to_string(c.y) + "," + std::to_string(c.z) + "\n";
    }
  }
  return paths;
}

}  // namespace

std::string jsonText(const nlohmann::json& json) {
  return json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

nlohmann::json summaryJson(const Scenario& scenario, const Experiment& experiment,
                           const ResultsTable& table) {
  nlohmann::json summary;
  summary["scenario"] = scenarioJson(scenario, experiment);
  summary["algorithms"] = nlohmann::json::object();
  for (const AlgorithmSummary& row : table.rows)
    summary["algorithms"][row.algorithm] = rowJson(table, row);
  return summary;
}

void writeOutputs(const std::string& directory, const Scenario& scenario,
                  const Experiment& experiment, const ResultsTable& table) {
  const fs::path dir(directory);
  fs::create_directories(dir);
  std::vector<std::pair<std::string, std::string>> files = {
      {(dir / "summary.json").string(), jsonText(summaryJson(scenario, experiment, table))},
      {(dir / "curves.csv").string(), curvesCsv(experiment)},
      {(dir / "paths.csv").string(), pathsCsv(experiment)}};
  for (const RunResult& run : experiment.runs) {
    if (run.weights.empty()) continue;
    fs::create_directories(dir / "weights");
    files.push_back({weightsPath(directory, run.algorithm, run.seed), run.weights});
  }
  writeFilesAtomically(files);
}

std::string weightsPath(const std::string& directory, const std::string& algorithm,
                        std::uint64_t seed) {
  return (fs::path(directory) / "weights" / (algorithm + "-seed" + std::to_string(seed) + ".pt"))
      .string();
}

std::vector<std::string> writeTables(const std::string& directory, const Scenario& scenario,
                                     const Experiment& experiment, const ResultsTable& table) {
  const fs::path dir(directory);
  fs::create_directories(dir);
  const std::string md = (dir / "table.md").string(), csv = (dir / "table.csv").string();
  writeFilesAtomically({{md, tableMarkdown(scenario, experiment, table)}, {csv, tableCsv(table)}});
  return {md, csv};
}

namespace {

nlohmann::json readJsonFile(const fs::path& path) {
  const std::optional<std::string> text = readFile(path.string());
  if (!text) throw InputError(path.string() + ": cannot read it (is this a train --out folder?)");
  nlohmann::json json = parseBoundedJson(*text, path.string());
  if (json.is_discarded()) throw InputError(path.string() + ": not JSON");
  return json;
}

// paths.csv rows: kPathsHeader; folders written before altitude layers have no `layer`.
void readPaths(const fs::path& path, PolicyMap& policies, std::vector<std::string>& algorithms) {
  const std::optional<std::string> text = readFile(path.string());
  if (!text) throw InputError(path.string() + ": cannot read it");
  std::istringstream in(*text);
  std::string line;
  std::getline(in, line);
  const bool layered = line == kPathsHeader;
  for (int number = 2; std::getline(in, line); ++number) {
    std::istringstream fields(line);
    std::string algorithm, seed, step, x, y, layer = "0";
    if (!std::getline(fields, algorithm, ',') || !std::getline(fields, seed, ',') ||
        !std::getline(fields, step, ',') || !std::getline(fields, x, ',') ||
        !std::getline(fields, y, layered ? ',' : '\n') ||
        (layered && !std::getline(fields, layer))) {
      throw InputError(path.string() + ":" + std::to_string(number) + ": expected " +
                       (layered ? kPathsHeader : "algorithm,seed,step,cell_x,cell_y"));
    }
    try {
      RunResult& run = policies[{algorithm, std::stoull(seed)}];
      run.algorithm = algorithm;
      run.seed = std::stoull(seed);
      run.greedy.path.push_back({std::stoi(x), std::stoi(y), std::stoi(layer)});
    } catch (const std::exception&) {
      throw InputError(path.string() + ":" + std::to_string(number) + ": not a number");
    }
    if (std::find(algorithms.begin(), algorithms.end(), algorithm) == algorithms.end())
      algorithms.push_back(algorithm);
  }
}

}  // namespace

RunContents readOutputDirectory(const std::string& directory, const std::string& scenario_file) {
  const fs::path dir(directory);
  const nlohmann::json summary = readJsonFile(dir / "summary.json");
  RunContents run;
  run.path = directory;
  run.complete = true;
  std::string file = scenario_file;
  if (file.empty()) {
    if (!summary.contains("scenario") || !summary["scenario"].contains("file")) {
      throw InputError((dir / "summary.json").string() +
                       ": names no scenario file (give --scenario)");
    }
    file = summary["scenario"]["file"].get<std::string>();
  }
  run.scenario = loadScenario(file);
  run.channel_model = summary["scenario"].value("channel_model", run.scenario->channel.model);
  PolicyMap paths;
  readPaths(dir / "paths.csv", paths, run.algorithms);
  for (auto& [key, policy] : paths) {
    const auto& per_seed = summary["algorithms"][key.first]["per_seed"];
    for (const auto& row : per_seed) {
      if (row.value("seed", 0ULL) != key.second) continue;
      policy.greedy.stats.episode_return = row.value("return", 0.0);
      policy.greedy.stats.length_m = 1000.0 * row.value("length_km", 0.0);
      policy.greedy.stats.reached_goal = row.value("reached_goal", false);
      policy.greedy.stats.steps = row.value("steps", 0);
    }
    if (!std::count(run.seeds.begin(), run.seeds.end(), key.second))
      run.seeds.push_back(key.second);
    run.addPolicy(policy);
  }
  return run;
}

}  // namespace skyroute
