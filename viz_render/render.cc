#include "viz_render/render.h"

#include <filesystem>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "viz_render/curve_figure.h"
#include "viz_render/map_figure.h"

namespace skyroute {

void writePng(const cv::Mat& image, const std::string& path) {
  // The temporary name keeps the .png ending: imwrite picks the format from it.
  const std::string partial = path + ".partial.png";
  bool ok = false;
  try {
    ok = cv::imwrite(partial, image);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write " + path + ": " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write " + path);
  std::error_code error;
  std::filesystem::rename(partial, path, error);
  if (error) throw std::runtime_error("cannot write " + path + ": " + error.message());
}

RenderReport renderFigures(const RenderInput& input, const RenderOptions& options,
                           const std::string& directory) {
  std::filesystem::create_directories(directory);
  RenderReport report;
  const auto write = [&](const cv::Mat& image, const std::string& name) {
    const std::string path = (std::filesystem::path(directory) / name).string();
    writePng(image, path);
    report.written.push_back(path);
  };
  const CoverageField& field = input.coverage;
  write(drawCoverageMap(input, {"RSRP", "dBm", &field.rsrp}, options), "coverage_rsrp.png");
  write(drawCoverageMap(input, {"RSRQ", "dB", &field.rsrq}, options), "coverage_rsrq.png");
  write(drawCoverageMap(input, {"SINR", "dB", &field.sinr}, options), "coverage_sinr.png");
  if (input.paths.empty()) {
    report.missing.push_back("paths.png: the run has no greedy paths yet");
  } else {
    write(drawPathsMap(input, options), "paths.png");
  }
  bool any_curve = false;
  for (const CurvesToDraw& c : input.curves) any_curve = any_curve || !c.returns_by_seed.empty();
  if (!any_curve) {
    report.missing.push_back("learning_curves.png: the run has no learning curves yet");
  } else {
    write(drawLearningCurves(input, options), "learning_curves.png");
  }
  return report;
}

}  // namespace skyroute
