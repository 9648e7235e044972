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

double lengthInsideDiscs(Point a, Point b, const std::vector<Disc>& discs) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double length = std::hypot(dx, dy);
  if (length == 0.0) return 0.0;

  // Segment a + t (b - a), t in [0, 1]; |a + t d - c|^2 <= r^2 is a quadratic in t.
  std::vector<std::pair<double, double>> intervals;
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
    if (t1 > t0) intervals.emplace_back(t0, t1);
  }
  std::sort(intervals.begin(), intervals.end());

  double covered = 0.0;
  double run_start = -1.0;
  double run_end = -1.0;
  for (const auto& [t0, t1] : intervals) {
    if (t0 > run_end) {
      covered += run_end - run_start;
      run_start = t0;
      run_end = t1;
    } else {
      run_end = std::max(run_end, t1);
    }
  }
  covered += run_end - run_start;
  return covered * length;
}

}  // namespace skyroute
