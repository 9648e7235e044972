#include "results/run_figures.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>

#include "cellular_channel/coverage_sampler.h"
#include "cellular_channel/link_profile.h"
#include "common/algorithm_table.h"
#include "common/error.h"
#include "results/result_files.h"
#include "viz_render/render.h"

namespace skyroute {

// The most samples the coverage raster takes: keeps rendering well under a second.
namespace {

std::string seedList(const std::vector<std::uint64_t>& seeds) {
  std::string text;
  for (const std::uint64_t s : seeds) text += (text.empty() ? "" : ", ") + std::to_string(s);
  return text;
}

// The greedy path most of `runs` share (the earliest seed's on a tie), the others faint.
PathToDraw pathOf(const std::string& label, const std::vector<const RunResult*>& runs,
                  int colour_index) {
  int sharing = 0;
  const RunResult* best = mostSharedPath(runs, sharing);
  PathToDraw path;
  path.label = label;
  path.colour_index = colour_index;
  path.cells = best->greedy.path;
  path.length_km = best->greedy.stats.length_m / 1000.0;
  path.coverage_reliability = best->greedy.stats.coverageReliability();
  path.reached_goal = best->greedy.stats.reached_goal;
  path.seeds_sharing = sharing;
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

// The link profile's data of a path: the samples of linkProfile, the stretches whose
// samples lie in the reliable zone (boundaries midway between samples), and where the
// handover count's serving cell changes.
LinkTrace linkTraceOf(const Scenario& scenario, const ChannelModel& model,
                      const std::vector<Cell>& cells, const std::vector<Disc>& zone) {
  LinkTrace trace;
  const LinkProfile profile = linkProfile(scenario, model, cells);
  const auto& samples = profile.samples;
  bool inside = false;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    trace.flown_m.push_back(samples[i].flown_m);
    trace.rsrp_dbm.push_back(samples[i].rsrp_dbm);
    trace.sinr_db.push_back(samples[i].sinr_db);
    const bool now = insideAnyDisc(samples[i].at, zone);
    const double edge = i == 0 ? 0.0 : 0.5 * (samples[i - 1].flown_m + samples[i].flown_m);
    if (now && !inside) trace.reliable.push_back({edge, profile.length_m});
    if (!now && inside) trace.reliable.back().second = edge;
    inside = now;
  }
  for (const MobilityEvent& e : flyPath(scenario, model, cells).events) {
    if (e.kind == MobilityEventKind::kHandover) trace.handovers_m.push_back(e.flown_m);
    if (e.kind == MobilityEventKind::kRadioLinkFailure ||
        e.kind == MobilityEventKind::kHandoverFailure)
      trace.failures_m.push_back(e.flown_m);
  }
  return trace;
}

}  // namespace

std::unique_ptr<ChannelModel> channelModelOf(const RunContents& run) {
  if (!run.scenario) {
    throw UsageError(run.path + " holds no readable scenario: there is no map to draw");
  }
  return makeChannelModel(*run.scenario);
}

RenderInput renderInputFor(const RunContents& run, const ChannelModel& model,
                           HandoverCounter& handovers, double sample_m,
                           std::vector<std::string>& missing) {
  RenderInput input;
  input.scenario = *run.scenario;
  input.channel_model = run.channel_model.empty() ? model.name() : run.channel_model;
  input.coverage = sampleCoverage(input.scenario, model, coverageSpacing(input.scenario, sample_m));

  if (run.optimum) {
    input.paths.push_back(
        pathOf(displayName(kOptimalName), {&*run.optimum}, colourOf(kOptimalName)));
    input.paths.back().handovers = handovers.metrics(run.optimum->greedy.path).handovers;
    input.optimal_return = run.optimum->greedy.stats.episode_return;
  } else {
    missing.push_back("the exact optimum: the run has no optimal policy (yet)");
  }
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
    const int colour = colourOf(algorithm);
    if (runs.empty()) continue;
    input.paths.push_back(pathOf(displayName(algorithm), runs, colour));
    input.paths.back().handovers = handovers.metrics(input.paths.back().cells).handovers;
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
  const std::vector<Disc> zone = model.reliableZone(input.scenario.sites, input.scenario.altitude_m,
                                                    input.scenario.channel.reliable_zone);
  for (PathToDraw& path : input.paths)
    path.link = linkTraceOf(input.scenario, model, path.cells, zone);
  return input;
}

int renderRun(const RunContents& run, const RunFigureOptions& options, bool from_file,
              std::ostream& out, std::ostream& err) {
  std::vector<std::string> missing;
  if (from_file && !run.complete) {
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
      std::vector<std::string> algorithms;
      Experiment experiment = run.availableExperiment(algorithms);
      experiment.channel_model = input.channel_model;
      ResultsTable table = summarise(input.scenario, experiment, algorithms);
      addHandovers(table, handovers);
      OutageCounter outages(input.scenario, *model);
      addOutages(table, outages);
      const auto tables = writeTables(options.out, input.scenario, experiment, table);
      written.insert(written.end(), tables.begin(), tables.end());
    } else {
      missing.push_back("table.md, table.csv: the run has no optimum or no learner policy yet");
    }
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return kExitFailed;
  }
  if (!options.quiet) {
    for (const std::string& path : written) out << path << "\n";
  }
  for (const std::string& note : missing) err << "note: not drawn: " << note << "\n";
  return 0;
}

}  // namespace skyroute
