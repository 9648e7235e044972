#include "common/disc_index.h"

#include <algorithm>

namespace skyroute {

namespace {
std::vector<Point> centres(const std::vector<Disc>& discs) {
  std::vector<Point> points;
  for (const Disc& d : discs) points.push_back(d.center);
  return points;
}
double largestRadius(const std::vector<Disc>& discs) {
  double r = 0.0;
  for (const Disc& d : discs) r = std::max(r, d.radius_m);
  return r;
}
}  // namespace

thread_local std::vector<int> DiscIndex::ids_;
thread_local std::vector<Disc> DiscIndex::nearby_;

DiscIndex::DiscIndex(const std::vector<Disc>& discs, double bucket_m, Point extent_min,
                     Point extent_max)
    : discs_(discs),
      reach_(largestRadius(discs)),
      index_(centres(discs), std::max(bucket_m, reach_), extent_min, extent_max) {}

const std::vector<Disc>& DiscIndex::near(Point a, Point b) const {
  ids_.clear();
  index_.appendInBox({std::min(a.x, b.x) - reach_, std::min(a.y, b.y) - reach_},
                     {std::max(a.x, b.x) + reach_, std::max(a.y, b.y) + reach_}, ids_);
  std::sort(ids_.begin(), ids_.end());  // the discs' own order, as the plain functions see it
  nearby_.clear();
  for (const int i : ids_) nearby_.push_back(discs_[static_cast<std::size_t>(i)]);
  return nearby_;
}

bool DiscIndex::inside(Point p) const {
  return insideAnyDisc(p, near(p, p));
}

std::vector<Interval> DiscIndex::intervalsInside(Point a, Point b) const {
  return intervalsInsideDiscs(a, b, near(a, b));
}

double DiscIndex::lengthInside(Point a, Point b) const {
  return lengthInsideDiscs(a, b, near(a, b));
}

}  // namespace skyroute
