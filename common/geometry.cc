#include "common/geometry.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace skyroute {

double distance(Point a, Point b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

bool insideAnyDisc(Point p, const std::vector<Disc>& discs) {
  return std::any_of(discs.begin(), discs.end(),
                     [p](const Disc& d) { return distance(p, d.center) <= d.radius_m; });
}

std::vector<Interval> intervalsInsideDiscs(Point a, Point b, const std::vector<Disc>& discs) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  std::vector<Interval> merged;
  if (dx == 0.0 && dy == 0.0) return merged;

  // Segment a + t (b - a), t in [0, 1]; |a + t d - c|^2 <= r^2 is a quadratic in t.
  std::vector<Interval> intervals;
  const double qa = dx * dx + dy * dy;
  for (const Disc& disc : discs) {
    const double fx = a.x - disc.center.x;
    const double fy = a.y - disc.center.y;
    const double qb = 2.0 * (fx * dx + fy * dy);
    const double qc = fx * fx + fy * fy - disc.radius_m * disc.radius_m;
    const double discriminant = qb * qb - 4.0 * qa * qc;
    if (discriminant <= 0.0) continue;  // misses, or only touches
    const double root = std::sqrt(discriminant);
    const double t0 = std::max(0.0, (-qb - root) / (2.0 * qa));
    const double t1 = std::min(1.0, (-qb + root) / (2.0 * qa));
    if (t1 > t0) intervals.push_back({t0, t1});
  }
  std::sort(intervals.begin(), intervals.end(), [](const Interval& x, const Interval& y) {
    return x.begin != y.begin ? x.begin < y.begin : x.end < y.end;
  });
  for (const Interval& i : intervals) {
    if (merged.empty() || i.begin > merged.back().end) {
      merged.push_back(i);
    } else {
      merged.back().end = std::max(merged.back().end, i.end);
    }
  }
  return merged;
}

double lengthInsideDiscs(Point a, Point b, const std::vector<Disc>& discs) {
  double covered = 0.0;
  for (const Interval& i : intervalsInsideDiscs(a, b, discs)) covered += i.end - i.begin;
  return covered * distance(a, b);
}

}  // namespace skyroute
