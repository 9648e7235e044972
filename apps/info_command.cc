#include "apps/info_command.h"

#include <cstdio>
#include <ostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "apps/bad_input.h"
#include "apps/report.h"
#include "apps/run_file.h"
#include "common/error.h"

namespace skyroute {

CLI::App* addInfoCommand(CLI::App& app, InfoOptions& options) {
  CLI::App* info = app.add_subcommand("info", "Show what a recorded run file holds");
  info->add_option("run_file", options.run_file, "Run file (SQLite) written by --record")
      ->required();
  info->add_flag("--json", options.json, "Print JSON for scripts");
  return info;
}

int runInfo(const InfoOptions& options, std::ostream& out, std::ostream& err) {
  RunFileContents run;
  if (const int status =
          reportingBadInput(err, [&] { return run = readRunFile(options.run_file), 0; })) {
    return status;
  }
  const auto& values = run.metadata.values;
  const auto value = [&](const char* key) {
    const auto it = values.find(key);
    return it == values.end() ? std::string() : it->second;
  };
  const double duration = run.durationSeconds();
  auto experiment = run.experiment();
  if (experiment) experiment->seconds = duration;
  std::vector<AlgorithmSummary> rows;
  if (experiment && run.scenario) {
    rows = summarise(*experiment, run.algorithms);
    try {
      addHandovers(rows, *run.scenario);
    } catch (const ConfigError&) {
      // The run's channel model needs files this machine lacks: no handover column.
    }
  }

  if (options.json) {
    nlohmann::json j;
    j["file"] = run.path;
    j["complete"] = run.metadata.complete;
    for (const auto& [k, v] : values)
      if (k != "scenario_yaml") j["metadata"][k] = v;
    j["duration_s"] = duration;
    j["topics"] = nlohmann::json::array();
    for (const TopicSummary& t : run.topics) {
      j["topics"].push_back(
          {{"name", t.name},
           {"type", t.type},
           {"count", t.count},
           {"rate_hz", duration > 0 ? static_cast<double>(t.count) / duration : 0.0}});
    }
    if (experiment && run.scenario) {
      const nlohmann::json summary = summaryJson(*run.scenario, *experiment, rows);
      j["scenario"] = summary["scenario"];
      j["algorithms"] = summary["algorithms"];
    }
    out << j.dump(2) << "\n";
    return 0;
  }

  out << "run file: " << run.path
      << (run.metadata.complete
              ? " (complete)"
              : " (INCOMPLETE: the recorder did not finish it; what was committed is here)")
      << "\n";
  out << "run " << value("run_id") << ", skyroute " << value("version") << ", started "
      << value("started_at") << (value("ended_at").empty() ? "" : ", ended " + value("ended_at"))
      << ", " << duration << " s of samples\n";
  if (run.scenario) {
    const Scenario& s = *run.scenario;
    out << "scenario " << s.name << " (" << s.source_file << "): " << s.grid.cols() << "x"
        << s.grid.rows() << " cells of " << s.grid.cellSize() << " m, " << s.sites.size()
        << " sites, start [" << s.start.x << ", " << s.start.y << "], goal [" << s.goal.x << ", "
        << s.goal.y << "], " << actionSetName(s.actions) << " moves, channel "
        << (run.channel_model.empty() ? s.channel.model : run.channel_model) << ", parallel_envs "
        << s.parallel_envs << "\n";
  } else {
    out << "scenario: not in the run file\n";
  }
  char line[256];
  std::snprintf(line, sizeof line, "%-26s %-34s %10s %12s\n", "topic", "type", "samples",
                "rate /s");
  out << line;
  for (const TopicSummary& t : run.topics) {
    std::snprintf(line, sizeof line, "%-26s %-34s %10lld %12.1f\n", t.name.c_str(), t.type.c_str(),
                  static_cast<long long>(t.count),
                  duration > 0 ? static_cast<double>(t.count) / duration : 0.0);
    out << line;
  }
  if (experiment && run.scenario) {
    printTable(out, *run.scenario, *experiment, rows);
  } else {
    out << "results: not in the run file (the run did not get as far as publishing every policy)\n";
  }
  return 0;
}

}  // namespace skyroute
