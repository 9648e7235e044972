#include "common/point_index.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace skyroute {

PointIndex::PointIndex(const std::vector<Point>& points, double bucket_m, Point extent_min,
                       Point extent_max)
    : bucket_m_(bucket_m), origin_(extent_min) {
  if (!(bucket_m > 0.0)) throw std::invalid_argument("site index bucket must be positive");
  Point top = extent_max;
  for (const Point& q : points) {
    origin_ = {std::min(origin_.x, q.x), std::min(origin_.y, q.y)};
    top = {std::max(top.x, q.x), std::max(top.y, q.y)};
  }
  cols_ = static_cast<int>(std::floor((top.x - origin_.x) / bucket_m)) + 1;
  rows_ = static_cast<int>(std::floor((top.y - origin_.y) / bucket_m)) + 1;
  // Counting sort by bucket: members_ holds each bucket's points in ascending index.
  std::vector<int> count(static_cast<std::size_t>(cols_) * rows_ + 1, 0);
  std::vector<int> bucket_of(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    bucket_of[i] = bucketY(points[i].y) * cols_ + bucketX(points[i].x);
    ++count[static_cast<std::size_t>(bucket_of[i]) + 1];
  }
  for (std::size_t b = 1; b < count.size(); ++b) count[b] += count[b - 1];
  first_ = count;
  members_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    members_[static_cast<std::size_t>(count[static_cast<std::size_t>(bucket_of[i])]++)] =
        static_cast<int>(i);
  }
}

int PointIndex::bucketX(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - origin_.x) / bucket_m_)), 0, cols_ - 1);
}
int PointIndex::bucketY(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - origin_.y) / bucket_m_)), 0, rows_ - 1);
}

void PointIndex::appendRing(Point p, int ring, std::vector<int>& out) const {
  const int cx = bucketX(p.x), cy = bucketY(p.y);
  const auto add = [&](int bx, int by) {
    if (bx < 0 || by < 0 || bx >= cols_ || by >= rows_) return;
    const std::size_t b = static_cast<std::size_t>(by) * cols_ + bx;
    out.insert(out.end(), members_.begin() + first_[b], members_.begin() + first_[b + 1]);
  };
  if (ring == 0) return add(cx, cy);
  for (int bx = cx - ring; bx <= cx + ring; ++bx) {
    add(bx, cy - ring);
    add(bx, cy + ring);
  }
  for (int by = cy - ring + 1; by <= cy + ring - 1; ++by) {
    add(cx - ring, by);
    add(cx + ring, by);
  }
}

double PointIndex::ringMinDistance(Point p, int ring) const {
  if (ring <= 0) return 0.0;
  // Ring `ring` and beyond lie outside the square of rings 0 .. ring-1; the distance to
  // its nearest edge bounds theirs (0 when p lies outside that square).
  const int cx = bucketX(p.x), cy = bucketY(p.y);
  const double left = origin_.x + (cx - ring + 1) * bucket_m_;
  const double right = origin_.x + (cx + ring) * bucket_m_;
  const double bottom = origin_.y + (cy - ring + 1) * bucket_m_;
  const double top = origin_.y + (cy + ring) * bucket_m_;
  const double inside = std::min({p.x - left, right - p.x, p.y - bottom, top - p.y});
  return std::max(0.0, inside);
}

void PointIndex::appendInBox(Point lo, Point hi, std::vector<int>& out) const {
  for (int by = bucketY(lo.y); by <= bucketY(hi.y); ++by) {
    for (int bx = bucketX(lo.x); bx <= bucketX(hi.x); ++bx) {
      const std::size_t b = static_cast<std::size_t>(by) * cols_ + bx;
      out.insert(out.end(), members_.begin() + first_[b], members_.begin() + first_[b + 1]);
    }
  }
}

bool PointIndex::covers(Point p) const {
  return p.x >= origin_.x && p.y >= origin_.y && p.x < origin_.x + cols_ * bucket_m_ &&
         p.y < origin_.y + rows_ * bucket_m_;
}

int PointIndex::lastRing(Point p) const {
  const int cx = bucketX(p.x), cy = bucketY(p.y);
  return std::max({cx, cols_ - 1 - cx, cy, rows_ - 1 - cy});
}

}  // namespace skyroute
