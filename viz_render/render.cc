#include "viz_render/render.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>
#include <future>
#include <stdexcept>

#include "common/file_io.h"
#include "viz_render/curve_figure.h"
#include "viz_render/link_profile_figure.h"
#include "viz_render/map_figure.h"
#include "viz_render/png_writer.h"
#include "viz_render/profile_figure.h"

namespace skyroute {

void writePng(const cv::Mat& image, const std::string& path) {
  writeFileAtomically(path, encodePng(image));
}

RenderReport renderFigures(const RenderInput& input, const RenderOptions& options,
                           const std::string& directory) {
  std::filesystem::create_directories(directory);
  RenderReport report;
  // Each figure is drawn and written on its own thread (they share only the input); the
  // report lists them in this order whatever order they finish in.
  std::vector<std::pair<std::string, std::function<cv::Mat()>>> figures;
  const CoverageField& field = input.coverage;
  for (const FieldLayer& layer :
       {FieldLayer{"RSRP", "dBm", &field.rsrp}, FieldLayer{"RSRQ", "dB", &field.rsrq},
        FieldLayer{"SINR", "dB", &field.sinr}}) {
    std::string name = layer.quantity;
    std::transform(name.begin(), name.end(), name.begin(), [](char c) { return std::tolower(c); });
    figures.emplace_back("coverage_" + name + ".png", [&input, &options, layer] {
      return drawCoverageMap(input, layer, options);
    });
  }
  if (input.paths.empty()) {
    report.missing.push_back("paths.png: the run has no greedy paths yet");
  } else {
    figures.emplace_back("paths.png", [&] {
      cv::Mat map = drawPathsMap(input, options);
      if (input.scenario.altitudes_m.size() <= 1) return map;
      cv::Mat with_profile;  // the map, and under it the altitude along each path
      cv::vconcat(map, drawAltitudeProfile(input, options), with_profile);
      return with_profile;
    });
  }
  if (hasLinkTraces(input)) {
    figures.emplace_back("link_profile.png", [&] { return drawLinkProfile(input, options); });
  } else if (!input.paths.empty()) {
    report.missing.push_back("link_profile.png: the paths' links were not measured");
  }
  bool any_curve = false;
  for (const CurvesToDraw& c : input.curves) any_curve = any_curve || !c.returns_by_seed.empty();
  if (!any_curve) {
    report.missing.push_back("learning_curves.png: the run has no learning curves yet");
  } else {
    figures.emplace_back("learning_curves.png", [&] { return drawLearningCurves(input, options); });
  }
  std::vector<std::future<std::string>> written;
  for (const auto& [name, draw] : figures) {
    written.push_back(std::async(std::launch::async, [&directory, name = name, draw = draw] {
      const std::string path = (std::filesystem::path(directory) / name).string();
      writePng(draw(), path);
      return path;
    }));
  }
  for (auto& w : written) report.written.push_back(w.get());  // rethrows a failed write
  return report;
}

}  // namespace skyroute
