#include "viz_render/canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace skyroute {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
// Cap height of FONT_HERSHEY_SIMPLEX at font scale 1, in pixels (its glyphs are 21 high).
constexpr double kFontCapPx = 21.0;

int thicknessFor(double size_px, bool bold) {
  return std::max(1, static_cast<int>(std::lround(size_px / 11.0))) + (bold ? 1 : 0);
}

const cv::Mat& viridisTable() {
  static const cv::Mat table = [] {
    cv::Mat ramp(256, 1, CV_8UC1);
    for (int i = 0; i < 256; ++i) ramp.at<unsigned char>(i) = static_cast<unsigned char>(i);
    cv::Mat coloured;
    cv::applyColorMap(ramp, coloured, cv::COLORMAP_VIRIDIS);
    return coloured;
  }();
  return table;
}

}  // namespace

cv::Scalar seriesColour(int index) {
  if (index < 0) return colour::kBlack;
  static const cv::Scalar palette[] = {
      colour::kOrange,     colour::kSkyBlue, colour::kReddishPurple, colour::kBluishGreen,
      colour::kVermillion, colour::kBlue,    colour::kYellow,        colour::kGrey,
      colour::kWine,       colour::kTeal};
  return palette[static_cast<std::size_t>(index) % (sizeof palette / sizeof palette[0])];
}

cv::Vec3b viridis(double value, double lo, double hi) {
  const double t = hi > lo ? std::clamp((value - lo) / (hi - lo), 0.0, 1.0) : 0.5;
  return viridisTable().at<cv::Vec3b>(static_cast<int>(std::lround(t * 255.0)));
}

std::vector<double> niceTicks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || target < 1) return ticks;
  const double raw = (hi - lo) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step) {
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  }
  return ticks;
}

std::string tickLabel(double value, double step) {
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

int drawTicks(Canvas& c, TickSide side, double lo, double hi, int target, double text_size,
              const std::function<cv::Point(double)>& where,
              const std::function<void(cv::Point)>& gridline) {
  const std::vector<double> ticks = niceTicks(lo, hi, target);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  int widest = 0;
  for (const double t : ticks) {
    const cv::Point p = where(t);
    if (gridline) gridline(p);
    const std::string label = tickLabel(t, step);
    widest = std::max(widest, c.textSize(label, text_size).width);
    switch (side) {
      case TickSide::kBelow:
        c.line(p, {p.x, p.y + c.px(5)}, colour::kBlack, 1);
        c.text(label, {p.x, p.y + c.px(19)}, text_size, colour::kBlack, Anchor::kCentre);
        break;
      case TickSide::kLeft:
        c.line(p, {p.x - c.px(5), p.y}, colour::kBlack, 1);
        c.text(label, {p.x - c.px(8), p.y + c.px(text_size / 2)}, text_size, colour::kBlack,
               Anchor::kRight);
        break;
      case TickSide::kRight:
        c.line(p, {p.x + c.px(5), p.y}, colour::kBlack, 1);
        c.text(label, {p.x + c.px(8), p.y + c.px(text_size / 2)}, text_size, colour::kBlack);
        break;
    }
  }
  return c.px(8) + widest;
}

void leftAxisTitle(Canvas& c, const std::string& title, const cv::Rect& panel, double offset,
                   int ticks_reach, double text_size) {
  // verticalText puts the baseline a third of the glyphs' height right of its centre, and
  // descenders reach about as far again.
  const int height = c.textSize(title, text_size).height;
  const int clear = ticks_reach + c.px(6) + 2 * height / 3;
  // Never past the image's left edge (verticalText is about 2 heights wide): where the
  // margin is too narrow for both, the title is kept whole.
  const int x = std::max(panel.x - std::max(c.px(offset), clear), height + c.px(2));
  c.verticalText(title, {x, panel.y + panel.height / 2}, text_size, colour::kBlack);
}

std::string formatted(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

Canvas::Canvas(int width_px, int height_px, double unit_px)
    : image_(height_px, width_px, CV_8UC3, colour::kWhite), unit_px_(unit_px) {}

int Canvas::px(double units) const {
  return std::max(1, static_cast<int>(std::lround(units * unit_px_)));
}

cv::Size Canvas::textSize(const std::string& s, double size, bool bold) const {
  const double size_px = size * unit_px_;
  int baseline = 0;
  return cv::getTextSize(s, kFont, size_px / kFontCapPx, thicknessFor(size_px, bold), &baseline);
}

void Canvas::text(const std::string& s, cv::Point at, double size, const cv::Scalar& colour,
                  Anchor anchor, bool halo, bool bold) {
  const double size_px = size * unit_px_;
  const double font_scale = size_px / kFontCapPx;
  const int thickness = thicknessFor(size_px, bold);
  const cv::Size extent = textSize(s, size, bold);
  if (anchor == Anchor::kCentre) at.x -= extent.width / 2;
  if (anchor == Anchor::kRight) at.x -= extent.width;
  if (halo) {
    const cv::Scalar behind = colour == colour::kWhite ? colour::kBlack : colour::kWhite;
    cv::putText(image_, s, at, kFont, font_scale, behind, thickness + px(0.35) * 2, cv::LINE_AA);
  }
  cv::putText(image_, s, at, kFont, font_scale, colour, thickness, cv::LINE_AA);
}

void Canvas::verticalText(const std::string& s, cv::Point centre, double size,
                          const cv::Scalar& colour) {
  const cv::Size extent = textSize(s, size);
  const int pad = px(0.5);
  Canvas strip(extent.width + 2 * pad, extent.height * 2 + 2 * pad, unit_px_);
  strip.text(s, {pad, pad + extent.height + extent.height / 3}, size, colour);
  cv::Mat rotated;
  cv::rotate(strip.image(), rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect whole(centre.x - rotated.cols / 2, centre.y - rotated.rows / 2, rotated.cols,
                       rotated.rows);
  const cv::Rect target = whole & cv::Rect(0, 0, image_.cols, image_.rows);
  if (target.empty()) return;
  // Clipped at the image's edge, the part of the text that is inside is copied.
  rotated(target - whole.tl()).copyTo(image_(target));
}

void Canvas::line(cv::Point a, cv::Point b, const cv::Scalar& colour, double width) {
  cv::line(image_, a, b, colour, px(width), cv::LINE_AA);
}

void Canvas::polyline(const std::vector<cv::Point>& points, const cv::Scalar& colour,
                      double width) {
  if (points.size() < 2) return;
  cv::polylines(image_, points, false, colour, px(width), cv::LINE_AA);
}

void Canvas::dashedPolyline(const std::vector<cv::Point>& points, const cv::Scalar& colour,
                            double width, double dash) {
  const double dash_px = std::max(1.0, dash * unit_px_);
  double phase = 0.0;  // distance along the polyline where the segment starts
  for (std::size_t i = 1; i < points.size(); ++i) {
    const cv::Point2d a = points[i - 1], b = points[i];
    const double length = cv::norm(b - a);
    double at = 0.0;
    while (at < length) {
      // Dash k covers [k, k + 1) dash lengths along the line; even ones are drawn.
      const double k = std::floor((phase + at) / dash_px);
      const double end = std::min(length, std::max((k + 1.0) * dash_px - phase, at + 0.5));
      if (std::fmod(k, 2.0) == 0.0) {
        const cv::Point2d p = a + (b - a) * (at / length);
        const cv::Point2d q = a + (b - a) * (end / length);
        cv::line(image_, cv::Point(cvRound(p.x), cvRound(p.y)),
                 cv::Point(cvRound(q.x), cvRound(q.y)), colour, px(width), cv::LINE_AA);
      }
      at = end;
    }
    phase += length;
  }
}

void Canvas::fillTranslucent(const std::vector<cv::Point>& polygon, const cv::Scalar& colour,
                             double alpha) {
  if (polygon.size() < 3) return;
  // Blended within the polygon's bounds only (and the antialiased edge's pixel beyond):
  // a whole-image copy per fill made a figure of many shaded stretches slow.
  const cv::Rect bounds =
      (cv::boundingRect(polygon) + cv::Size(4, 4) - cv::Point(2, 2)) & cv::Rect({}, image_.size());
  if (bounds.empty()) return;
  cv::Mat region = image_(bounds);
  cv::Mat overlay = region.clone();
  std::vector<cv::Point> shifted = polygon;
  for (cv::Point& p : shifted) p -= bounds.tl();
  cv::fillPoly(overlay, std::vector<std::vector<cv::Point>>{shifted}, colour, cv::LINE_AA);
  cv::addWeighted(overlay, alpha, region, 1.0 - alpha, 0.0, region);
}

void Canvas::rectangle(cv::Rect r, const cv::Scalar& colour, double width) {
  cv::rectangle(image_, r, colour, width < 0 ? cv::FILLED : px(width), cv::LINE_AA);
}

}  // namespace skyroute
