#include "experiment/sweep.h"

#include <cmath>
#include <cstdio>
#include <ostream>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/handover.h"
#include "cellular_channel/link_profile.h"
#include "common/error.h"
#include "common/number_text.h"
#include "results/result_files.h"

namespace skyroute {
namespace {

double number(const std::string& text, const std::string& whole) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value))
    throw UsageError("--set " + whole + ": '" + text + "' is not a number");
  return value;
}

double rounded(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", value);
  return std::stod(text);
}

}  // namespace

SweepAxis parseSweepAxis(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size())
    throw UsageError("--set " + text + ": expected KEY=A:B:STEP or KEY=VALUE");
  SweepAxis axis;
  axis.key = text.substr(0, equals);
  const std::string range = text.substr(equals + 1);
  const std::size_t first = range.find(':'), second = range.find(':', first + 1);
  if (first == std::string::npos) {
    axis.values = {number(range, text)};
    return axis;
  }
  if (second == std::string::npos || range.find(':', second + 1) != std::string::npos)
    throw UsageError("--set " + text + ": expected KEY=A:B:STEP or KEY=VALUE");
  const double from = number(range.substr(0, first), text);
  const double to = number(range.substr(first + 1, second - first - 1), text);
  const double step = number(range.substr(second + 1), text);
  if (!(step > 0.0) || to < from)
    throw UsageError("--set " + text + ": the step must be > 0 and B >= A");
  const double count = std::floor((to - from) / step + 1e-6) + 1.0;
  if (count > static_cast<double>(kMaxSweepPoints))
    throw UsageError("--set " + text + ": more than " + std::to_string(kMaxSweepPoints) +
                     " values");
  for (int i = 0; i < static_cast<int>(count); ++i) axis.values.push_back(rounded(from + i * step));
  return axis;
}

std::vector<SweepAxis> parseSweepAxes(const std::vector<std::string>& settings) {
  std::vector<SweepAxis> axes;
  for (const std::string& setting : settings) {
    axes.push_back(parseSweepAxis(setting));
    for (std::size_t i = 0; i + 1 < axes.size(); ++i) {
      if (axes[i].key == axes.back().key)
        throw UsageError("--set " + setting + ": " + axes[i].key +
                         " is set twice (give each key once, with all its values)");
    }
  }
  return axes;
}

std::vector<SweepPoint> runSweep(const RunRequest& base, const std::vector<SweepAxis>& axes,
                                 const InProcessSettings& settings, std::ostream& progress,
                                 const SweepPointsFinished& finished) {
  std::size_t total = 1;
  for (const SweepAxis& axis : axes) total *= axis.values.size();
  if (total > kMaxSweepPoints)
    throw UsageError("the sweep has " + std::to_string(total) + " points; at most " +
                     std::to_string(kMaxSweepPoints));
  std::vector<SweepPoint> points;
  for (std::size_t index = 0; index < total; ++index) {
    SweepPoint point;
    std::vector<std::pair<std::string, std::string>> overrides;
    std::string label;
    for (std::size_t a = axes.size(), rest = index; a-- > 0;) {
      const std::size_t k = rest % axes[a].values.size();
      rest /= axes[a].values.size();
      point.values.insert(point.values.begin(), axes[a].values[k]);
      overrides.insert(overrides.begin(), {axes[a].key, plainNumber(axes[a].values[k])});
    }
    for (const auto& [key, value] : overrides)
      label += (label.empty() ? "" : ", ") + key + "=" + value;
    progress << "sweep point " << index + 1 << "/" << total << ": " << label << "\n" << std::flush;
    const InProcessRun run(requestRun(loadScenarioWith(base.scenario.source_file, overrides),
                                      base.algorithms, base.seeds),
                           settings);
    const RunRequest& request = run.request();
    point.scenario = request.scenario;
    point.experiment = run.run(progress);
    point.table = summarise(point.scenario, point.experiment, request.algorithms);
    HandoverCounter handovers(point.scenario, *request.model);
    addHandovers(point.table, handovers);
    OutageCounter outages(point.scenario, *request.model);
    addOutages(point.table, outages);
    points.push_back(std::move(point));
    if (finished) finished(points, total);
  }
  return points;
}

}  // namespace skyroute
