// Writes the figures of a run into a directory: coverage_rsrp.png, coverage_rsrq.png,
// coverage_sinr.png, paths.png and learning_curves.png. Draws what exists and says
// what it could not draw (no paths or no curves yet).
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "viz_render/render_input.h"

namespace skyroute {

struct RenderReport {
  std::vector<std::string> written;  // paths of the files written
  std::vector<std::string> missing;  // what was not drawn, and why
};

// Throws std::runtime_error when a file cannot be written. Each PNG is written under a
// temporary name and renamed, so a reader never sees half an image.
RenderReport renderFigures(const RenderInput& input, const RenderOptions& options,
                           const std::string& directory);

// Writes `image` as PNG to `path` (temporary name, then rename).
void writePng(const cv::Mat& image, const std::string& path);

}  // namespace skyroute
