// Drawing primitives for the figures, on an OpenCV BGR image: text with a halo, dashed
// lines, translucent fills, "nice" axis ticks, and the colour-blind-safe palettes (the
// Okabe-Ito colours for lines, viridis for fields). All sizes are in layout units that
// `Canvas::px` turns into pixels, so a figure looks the same at every image size.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace skyroute {

namespace colour {
inline const cv::Scalar kBlack{0, 0, 0};
inline const cv::Scalar kWhite{255, 255, 255};
inline const cv::Scalar kGrey{128, 128, 128};
inline const cv::Scalar kLightGrey{220, 220, 220};
// Okabe & Ito (2008), distinguishable with every common colour-vision deficiency. BGR.
inline const cv::Scalar kOrange{0, 159, 230};
inline const cv::Scalar kSkyBlue{233, 180, 86};
inline const cv::Scalar kBluishGreen{115, 158, 0};
inline const cv::Scalar kVermillion{0, 94, 213};
inline const cv::Scalar kBlue{178, 114, 0};
inline const cv::Scalar kReddishPurple{167, 121, 204};
inline const cv::Scalar kYellow{66, 228, 240};
// Beyond Okabe & Ito's eight: Paul Tol's wine and teal (his muted scheme).
inline const cv::Scalar kWine{85, 34, 136};
inline const cv::Scalar kTeal{153, 170, 68};
}  // namespace colour

// The colour of series `index`: the exact optimum black, learners from the palette.
cv::Scalar seriesColour(int index);

// The viridis colour of `value` on [lo, hi] (clamped).
cv::Vec3b viridis(double value, double lo, double hi);

// Ticks at 1, 2 or 5 times a power of ten inside [lo, hi], about `target` of them.
std::vector<double> niceTicks(double lo, double hi, int target);
// A tick's label with as many decimals as the step needs.
std::string tickLabel(double value, double step);

// printf-style text of one number ("%.2f km").
std::string formatted(const char* format, double value);

enum class Anchor { kLeft, kCentre, kRight };

class Canvas {
 public:
  Canvas(int width_px, int height_px, double unit_px);

  cv::Mat& image() { return image_; }
  int width() const { return image_.cols; }
  int height() const { return image_.rows; }
  // Layout units to pixels.
  int px(double units) const;
  double unit() const { return unit_px_; }

  // Text with its baseline at y; `size` in layout units of cap height.
  void text(const std::string& s, cv::Point at, double size, const cv::Scalar& colour,
            Anchor anchor = Anchor::kLeft, bool halo = false, bool bold = false);
  cv::Size textSize(const std::string& s, double size, bool bold = false) const;
  // Text rotated by 90 degrees counter-clockwise, centred on `centre` (axis titles).
  void verticalText(const std::string& s, cv::Point centre, double size, const cv::Scalar& colour);

  void line(cv::Point a, cv::Point b, const cv::Scalar& colour, double width);
  void polyline(const std::vector<cv::Point>& points, const cv::Scalar& colour, double width);
  void dashedPolyline(const std::vector<cv::Point>& points, const cv::Scalar& colour, double width,
                      double dash);
  // Blends `colour` over the polygon with opacity `alpha`.
  void fillTranslucent(const std::vector<cv::Point>& polygon, const cv::Scalar& colour,
                       double alpha);
  void rectangle(cv::Rect r, const cv::Scalar& colour, double width);  // width < 0: filled

 private:
  cv::Mat image_;
  double unit_px_;
};

// Where an axis's tick labels go: below an x axis, left of a y axis, right of a colour bar.
enum class TickSide { kBelow, kLeft, kRight };

// Draws the ticks of the nice values in [lo, hi] (about `target` of them): a 5-unit mark
// on `side` of where(value) and the label with as many decimals as the step needs, in
// black at `text_size`. With `gridline`, each tick first draws its gridline. Returns how
// far the labels reach from the axis, in pixels (the widest label and its gap), so that
// an axis title can be placed clear of them.
int drawTicks(Canvas& c, TickSide side, double lo, double hi, int target, double text_size,
              const std::function<cv::Point(double)>& where,
              const std::function<void(cv::Point)>& gridline = nullptr);
// A y axis title left of `panel`, centred on its height: `offset` units from the panel,
// or further where the tick labels reach beyond that (`ticks_reach` px, drawTicks').
void leftAxisTitle(Canvas& c, const std::string& title, const cv::Rect& panel, double offset,
                   int ticks_reach, double text_size);
}  // namespace skyroute
