#include "apps/render_command.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>

#include <CLI/CLI.hpp>

#include "apps/bad_input.h"
#include "apps/live_run.h"
#include "apps/report.h"
#include "cellular_channel/channel_model.h"
#include "cellular_channel/coverage_sampler.h"
#include "cellular_channel/handover.h"
#include "viz_render/render.h"

namespace skyroute {

namespace {

// The most samples the coverage raster takes: keeps rendering well under a second.
constexpr double kMaxCoverageSamples = 400000.0;

double coverageSpacing(const Scenario& scenario, double requested_m) {
  if (requested_m > 0.0) return requested_m;
  const double width_m = scenario.grid.cols() * scenario.grid.cellSize();
  const double height_m = scenario.grid.rows() * scenario.grid.cellSize();
  return std::max(scenario.grid.cellSize() / 10.0,
                  std::sqrt(width_m * height_m / kMaxCoverageSamples));
}

std::string seedList(const std::vector<std::uint64_t>& seeds) {
  std::string text;
  for (const std::uint64_t s : seeds) text += (text.empty() ? "" : ", ") + std::to_string(s);
  return text;
}

// The greedy path most of `runs` share (the earliest seed's on a tie), the others faint.
PathToDraw pathOf(const std::string& label, const std::vector<const RunResult*>& runs,
                  int colour_index) {
  std::map<std::vector<Cell>, int> counts;
  for (const RunResult* r : runs) ++counts[r->greedy.path];
  const RunResult* best = runs.front();
  for (const RunResult* r : runs) {
    if (counts[r->greedy.path] > counts[best->greedy.path]) best = r;
  }
  PathToDraw path;
  path.label = label;
  path.colour_index = colour_index;
  path.cells = best->greedy.path;
  path.length_km = best->greedy.stats.length_m / 1000.0;
  path.coverage_reliability = best->greedy.stats.coverageReliability();
  path.reached_goal = best->greedy.stats.reached_goal;
  path.seeds_sharing = counts[best->greedy.path];
  path.seeds_total = static_cast<int>(runs.size());
  for (const RunResult* r : runs) {
    const auto& drawn = path.other_paths;
    if (r->greedy.path == best->greedy.path ||
        std::find(drawn.begin(), drawn.end(), r->greedy.path) != drawn.end()) {
      continue;
    }
    path.other_paths.push_back(r->greedy.path);
  }
  return path;
}

}  // namespace

std::string displayName(const std::string& algorithm) {
  if (algorithm == "qlearning") return "Q-learning";
  if (algorithm == "sarsa") return "SARSA";
  if (algorithm == "expected_sarsa") return "Expected SARSA";
  if (algorithm == kOptimalName) return "exact optimum";
  return algorithm;
}

std::unique_ptr<ChannelModel> channelModelOf(const RunFileContents& run) {
  if (!run.scenario) {
    throw UsageError(run.path + " holds no readable scenario: there is no map to draw");
  }
  return makeChannelModel(*run.scenario);
}

RenderInput renderInputFor(const RunFileContents& run, const ChannelModel& model,
                           HandoverCounter& handovers, double sample_m,
                           std::vector<std::string>& missing) {
  RenderInput input;
  input.scenario = *run.scenario;
  input.channel_model = run.channel_model.empty() ? model.name() : run.channel_model;
  input.coverage = sampleCoverage(input.scenario, model, coverageSpacing(input.scenario, sample_m));

  if (run.optimum) {
    input.paths.push_back(pathOf(displayName(kOptimalName), {&*run.optimum}, 0));
    input.paths.back().handovers = handovers.count(run.optimum->greedy.path);
    input.optimal_return = run.optimum->greedy.stats.episode_return;
  } else {
    missing.push_back("the exact optimum: the run has no optimal policy (yet)");
  }
  int colour_index = 0;
  for (const std::string& algorithm : run.algorithms) {
    if (algorithm == kOptimalName) continue;
    std::vector<const RunResult*> runs;
    std::vector<std::uint64_t> absent;
    for (const std::uint64_t seed : run.seeds) {
      const auto it = run.policies.find({algorithm, seed});
      if (it == run.policies.end()) {
        absent.push_back(seed);
      } else {
        runs.push_back(&it->second);
      }
    }
    if (!absent.empty()) {
      missing.push_back(algorithm + ": no policy for seed" + (absent.size() > 1 ? "s " : " ") +
                        seedList(absent));
    }
    const int colour = colour_index++;
    if (runs.empty()) continue;
    input.paths.push_back(pathOf(displayName(algorithm), runs, colour));
    input.paths.back().handovers = handovers.count(input.paths.back().cells);
    CurvesToDraw curves;
    curves.label = displayName(algorithm);
    curves.colour_index = colour;
    for (const RunResult* r : runs) {
      std::vector<double> returns;
      returns.reserve(r->curve.size());
      for (const EpisodeRecord& e : r->curve) returns.push_back(e.episode_return);
      curves.returns_by_seed.push_back(std::move(returns));
    }
    input.curves.push_back(std::move(curves));
  }
  return input;
}

void addRenderOptions(CLI::App& app, RenderCommandOptions& options, bool with_live) {
  app.add_option("run_file", options.run_file, "Run file (SQLite) written by --record");
  app.add_option("--out", options.out, "Directory for the images and tables")
      ->capture_default_str();
  app.add_option("--size", options.figure.width_px, "Width of every image in pixels")
      ->check(CLI::Range(320, 12000))
      ->capture_default_str();
  app.add_option("--scale", options.figure.scale,
                 "Text and line size factor, like a dpi setting (1 = the default look)")
      ->check(CLI::Range(0.25, 8.0))
      ->capture_default_str();
  app.add_option("--sample", options.sample_m,
                 "Coverage raster spacing in metres (default: a tenth of a cell)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--quiet", options.quiet, "Print only errors");
  if (!with_live) return;
  app.add_flag("--live", options.live,
               "Subscribe to a running (or replayed) run and draw it when it ends");
  app.add_option("--domain", options.domain, "DDS domain of the live run")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  app.add_option("--run-id", options.run_id, "Live run to wait for (default: the first seen)");
  app.add_option("--timeout", options.timeout_s,
                 "Seconds to wait for a live run to appear and to end")
      ->capture_default_str();
}

CLI::App* addRenderCommand(CLI::App& app, RenderCommandOptions& options) {
  CLI::App* render = app.add_subcommand(
      "render",
      "Draw a run's coverage heatmaps (RSRP, RSRQ, SINR), greedy paths and learning curves "
      "as PNG, and Table II as Markdown and CSV");
  addRenderOptions(*render, options, /*with_live=*/true);
  return render;
}

int runRender(const RenderCommandOptions& options, std::ostream& out, std::ostream& err) {
  if (options.live == !options.run_file.empty()) {
    err << "error: give either a run file or --live\n";
    return kExitBadInput;
  }
  RunFileContents run;
  if (options.live) {
    try {
      run = collectLiveRun({options.domain, options.run_id, options.timeout_s,
                            !options.quiet && isatty(STDERR_FILENO) != 0},
                           err);
    } catch (const ConfigError& e) {
      err << "error: the live run's scenario: " << e.what() << "\n";
      return kExitBadInput;
    } catch (const std::runtime_error& e) {
      err << "error: " << e.what() << "\n";
      return 1;
    }
  } else if (const int status = reportingBadInput(err, [&] {
               return run = readRunFile(options.run_file, /*with_topic_summaries=*/false), 0;
             })) {
    return status;
  }
  return renderRun(run, options, /*from_file=*/!options.live, out, err);
}

RunFileContents runContentsOf(const Scenario& scenario, const Experiment& experiment,
                              const std::vector<std::string>& algorithms,
                              const std::vector<std::uint64_t>& seeds) {
  RunFileContents run;
  run.path = "the run";
  run.metadata.complete = true;
  run.scenario = scenario;
  run.algorithms = algorithms;
  run.seeds = seeds;
  run.channel_model = experiment.channel_model;
  run.optimum = experiment.optimum;
  for (const RunResult& r : experiment.runs) {
    if (r.algorithm != kOptimalName) run.policies[{r.algorithm, r.seed}] = r;
  }
  return run;
}

int renderRun(const RunFileContents& run, const RenderCommandOptions& options, bool from_file,
              std::ostream& out, std::ostream& err) {
  std::vector<std::string> missing;
  if (from_file && !run.metadata.complete) {
    missing.push_back(run.path +
                      " is INCOMPLETE (its recorder stopped early): drawn from what it holds");
  }
  std::unique_ptr<ChannelModel> model;
  if (const int status = reportingBadInput(err, [&] { return model = channelModelOf(run), 0; })) {
    return status;
  }
  // Counts each distinct path once for the legend and Table II alike.
  HandoverCounter handovers(*run.scenario, *model);
  const RenderInput input = renderInputFor(run, *model, handovers, options.sample_m, missing);
  std::vector<std::string> written;
  try {
    const RenderReport report = renderFigures(input, options.figure, options.out);
    written = report.written;
    missing.insert(missing.end(), report.missing.begin(), report.missing.end());
    if (run.optimum && !input.curves.empty()) {
      Experiment experiment;
      experiment.channel_model = input.channel_model;
      experiment.optimum = *run.optimum;
      std::vector<std::string> algorithms;
      for (const std::string& algorithm : run.algorithms) {
        bool any = false;
        for (const std::uint64_t seed : run.seeds) {
          if (algorithm == kOptimalName) {
            RunResult optimum = *run.optimum;
            optimum.seed = seed;
            experiment.runs.push_back(std::move(optimum));
            any = true;
          } else if (const auto it = run.policies.find({algorithm, seed});
                     it != run.policies.end()) {
            experiment.runs.push_back(it->second);
            any = true;
          }
        }
        if (any) algorithms.push_back(algorithm);
      }
      std::vector<AlgorithmSummary> rows = summarise(experiment, algorithms);
      addHandovers(rows, handovers);
      const auto tables = writeTables(options.out, input.scenario, experiment, rows);
      written.insert(written.end(), tables.begin(), tables.end());
    } else {
      missing.push_back("table.md, table.csv: the run has no optimum or no learner policy yet");
    }
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return 1;
  }
  if (!options.quiet) {
    for (const std::string& path : written) out << path << "\n";
  }
  for (const std::string& note : missing) err << "note: not drawn: " << note << "\n";
  return 0;
}

}  // namespace skyroute
