// The learning-curve figure, as the paper's Fig. 3: return per episode of every
// algorithm, the per-episode mean over seeds faint, its moving average strong, a 95%
// band across seeds, and the exact optimum's return as a dashed reference line.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "viz_render/render_input.h"

namespace skyroute {

// One algorithm's curve as drawn, for tests and the table.
struct CurveSummary {
  std::vector<double> raw_mean;     // per episode, mean over seeds
  std::vector<double> smooth_mean;  // trailing moving average, mean over seeds
  std::vector<double> band_low;     // smooth_mean -/+ the 95% half-width across seeds
  std::vector<double> band_high;
};

// Trailing moving average: element e is the mean of values[max(0, e - window + 1) .. e].
std::vector<double> movingAverage(const std::vector<double>& values, int window);

// The window the figure uses for `episodes` episodes: about 2% of them, at least 1.
int smoothingWindow(int episodes);

CurveSummary summariseCurves(const CurvesToDraw& curves, int window);

struct CurveGeometry {
  cv::Rect plot;
  double x_min = 0.0;  // episodes
  double x_max = 0.0;
  double y_min = 0.0;
  double y_max = 0.0;
  cv::Point toPixel(double episode, double value) const;
};

// The figure has two panels: the whole training run, and its second half zoomed in on
// the returns there (where the algorithms' differences and the gap to the optimum
// show; early random-walk episodes cost a hundred times more and flatten them above).
struct CurveFigureGeometry {
  CurveGeometry full;
  CurveGeometry zoom;
};

cv::Mat drawLearningCurves(const RenderInput& input, const RenderOptions& options,
                           CurveFigureGeometry* geometry = nullptr);

}  // namespace skyroute
