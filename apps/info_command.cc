#include "apps/info_command.h"

#include <algorithm>
#include <cstdio>
#include <ostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cellular_channel/channel_model.h"
#include "common/error.h"
#include "recorder/playback/run_file.h"
#include "recorder/sqlite_run_storage.h"
#include "results/result_files.h"
#include "results/table.h"
#include "transport/topics.h"

namespace skyroute {

CLI::App* addInfoCommand(CLI::App& app, InfoOptions& options) {
  CLI::App* info = app.add_subcommand("info", "Show what a recorded run file holds");
  info->add_option("run_file", options.run_file, "Run file (SQLite) written by --record")
      ->required();
  info->add_flag("--json", options.json, "Print JSON for scripts");
  return info;
}

namespace {

// Table II of the run, when every policy is in it.
struct RunResults {
  std::optional<Experiment> experiment;
  ResultsTable table;
};

RunResults resultsOf(const RunFileContents& run) {
  RunResults results;
  if (!run.scenario) return results;
  results.experiment = run.experiment();
  if (!results.experiment) return results;
  results.experiment->seconds = run.durationSeconds();
  results.table = summarise(*run.scenario, *results.experiment, run.algorithms);
  try {
    const auto model = makeChannelModel(*run.scenario);
    HandoverCounter handovers(*run.scenario, *model);
    addHandovers(results.table, handovers);
    OutageCounter outages(*run.scenario, *model);
    addOutages(results.table, outages);
  } catch (const ConfigError&) {
    // The run's channel model needs files this machine lacks: no handover column.
  }
  return results;
}

double rateOf(const TopicSummary& t, double duration) {
  return duration > 0 ? static_cast<double>(t.count) / duration : 0.0;
}

void printJson(const RunFileContents& run, const RunResults& results, std::ostream& out) {
  const double duration = run.durationSeconds();
  nlohmann::json j;
  j["file"] = run.path;
  j["complete"] = run.metadata.complete;
  for (const auto& [k, v] : run.metadata.values)
    if (k != "scenario_yaml") j["metadata"][k] = v;
  j["duration_s"] = duration;
  if (run.links_from_map) j["link_queries_answered_by"] = *run.links_from_map ? "world" : "channel";
  j["topics"] = nlohmann::json::array();
  for (const TopicSummary& t : run.topics) {
    j["topics"].push_back(
        {{"name", t.name}, {"type", t.type}, {"count", t.count}, {"rate_hz", rateOf(t, duration)}});
  }
  if (results.experiment) {
    const nlohmann::json summary = summaryJson(*run.scenario, *results.experiment, results.table);
    j["scenario"] = summary["scenario"];
    j["algorithms"] = summary["algorithms"];
  }
  out << jsonText(j);
}

void printRunAndScenario(const RunFileContents& run, std::ostream& out) {
  const auto value = [&](const char* key) {
    const auto it = run.metadata.values.find(key);
    return it == run.metadata.values.end() ? std::string() : it->second;
  };
  out << "run file: " << run.path
      << (run.metadata.complete
              ? " (complete)"
              : " (INCOMPLETE: the recorder did not finish it; what was committed is here)")
      << "\n";
  out << "run " << value("run_id") << ", skyroute " << value("version") << ", started "
      << value("started_at") << (value("ended_at").empty() ? "" : ", ended " + value("ended_at"))
      << ", " << run.durationSeconds() << " s of samples\n";
  if (!run.scenario) {
    out << "scenario: not in the run file\n";
    return;
  }
  const Scenario& s = *run.scenario;
  out << "scenario " << s.name << " (" << s.source_file << "): " << s.grid.cols() << "x"
      << s.grid.rows() << " cells of " << s.grid.cellSize() << " m, " << s.sites.size()
      << " sites, start [" << s.start.x << ", " << s.start.y << "], goal [" << s.goal.x << ", "
      << s.goal.y << "], " << actionSetName(s.actions) << " moves, channel "
      << (run.channel_model.empty() ? s.channel.model : run.channel_model) << ", parallel_envs "
      << s.parallel_envs << "\n";
  if (run.links_from_map)
    out << (*run.links_from_map
                ? "link queries: answered by the world from the channel's radio map\n"
                : "link queries: answered by the channel every step (--answer-every-query)\n");
}

void printText(const RunFileContents& run, const RunResults& results, std::ostream& out) {
  printRunAndScenario(run, out);
  const double duration = run.durationSeconds();
  char line[256];
  std::snprintf(line, sizeof line, "%-26s %-34s %10s %12s\n", "topic", "type", "samples",
                "rate /s");
  out << line;
  for (const TopicSummary& t : run.topics) {
    std::snprintf(line, sizeof line, "%-26s %-34s %10lld %12.1f\n", t.name.c_str(), t.type.c_str(),
                  static_cast<long long>(t.count), rateOf(t, duration));
    out << line;
  }
  if (results.experiment) {
    printTable(out, *run.scenario, *results.experiment, results.table);
  } else if (run.undecodable > 0) {
    out << "results: none: " << run.undecodable
        << " samples of the scenario, radio map and policy topics do not decode (a damaged "
           "run file, or one of another skyroute's messages)\n";
  } else if (std::any_of(run.topics.begin(), run.topics.end(),
                         [](const TopicSummary& t) { return t.name == topic::kFleetPlan; })) {
    out << "results: a fleet flown by processes (skyroute fleet --worlds --record): its fleet "
           "table is in that command's folder; each UAV's states and links are here, keyed by "
           "UAV\n";
  } else {
    out << "results: not in the run file (the run did not get as far as publishing every policy)\n";
  }
}

}  // namespace

int runInfo(const InfoOptions& options, std::ostream& out, std::ostream& err) {
  RunFileContents run;
  if (const int status = reportingBadInput(err, [&] {
        return run = readRunFile(SqliteRunReader(options.run_file), options.run_file), 0;
      })) {
    return status;
  }
  const RunResults results = resultsOf(run);
  if (options.json) {
    printJson(run, results, out);
  } else {
    printText(run, results, out);
  }
  return 0;
}

}  // namespace skyroute
