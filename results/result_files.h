// The files a run leaves for scripts and plots: summary.json (Table II with every seed's
// values), curves.csv (the learning curves), paths.csv (every greedy path), the deep
// learners' networks (weights/), and Table II as table.md / table.csv. Each set is written to
// temporary names and renamed once all are written (common/file_io.h), so a reader never sees half
// a file, nor a new file beside an old one after a full disk or a Ctrl-C.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/number_text.h"
#include "results/run_contents.h"
#include "results/table.h"

namespace skyroute {

nlohmann::json summaryJson(const Scenario& scenario, const Experiment& experiment,
                           const ResultsTable& table);

// Writes summary.json, curves.csv and paths.csv into `directory` (created if needed),
// and each deep learner's network as weights/<algorithm>-seed<seed>.pt (a state dict in
// torch.save's format: torch.load in Python).
void writeOutputs(const std::string& directory, const Scenario& scenario,
                  const Experiment& experiment, const ResultsTable& table);

// Where writeOutputs puts the network of `algorithm`'s run with `seed`.
std::string weightsPath(const std::string& directory, const std::string& algorithm,
                        std::uint64_t seed);

// Writes table.md and table.csv into `directory`; returns their paths.
std::vector<std::string> writeTables(const std::string& directory, const Scenario& scenario,
                                     const Experiment& experiment, const ResultsTable& table);

// What `train` / `launch --out DIR` left in DIR, read back: the scenario (loaded again
// from the file summary.json names, or `scenario_file` when given), every greedy path of
// paths.csv with its per-seed metrics from summary.json. Throws InputError naming what
// is missing or unreadable; ConfigError for the scenario.
RunContents readOutputDirectory(const std::string& directory,
                                const std::string& scenario_file = "");

// JSON text, indented by two; text that is not UTF-8 (a Latin-1 scenario name, a file
// name with any bytes) is written with U+FFFD in place of each bad byte, never refused.
std::string jsonText(const nlohmann::json& json);

}  // namespace skyroute
