// A bucket grid over points on the map (sites, reliable-zone discs), so that a cell asks
// only the sites that can matter rather than all of them. Buckets are squares of
// `bucket_m`; ring r around a point's bucket is the square frame of buckets at Chebyshev
// distance r from it. No point in ring r or beyond is closer to the query than
// ringMinDistance(p, r), so a search that goes ring by ring can stop as soon as that
// bound says nothing farther can change its answer.
#pragma once

#include <vector>

#include "common/geometry.h"

namespace skyroute {

class PointIndex {
 public:
  // `extent` is a box the queries lie in (the map); points outside it are indexed too.
  PointIndex(const std::vector<Point>& points, double bucket_m, Point extent_min, Point extent_max);

  // Appends the indices of the points in ring `ring` around `p` (ascending within a bucket).
  void appendRing(Point p, int ring, std::vector<int>& out) const;
  // A lower bound on the distance from `p` to any point in ring `ring` or beyond.
  double ringMinDistance(Point p, int ring) const;
  // The smallest ring beyond which no bucket lies: rings > lastRing(p) are empty.
  int lastRing(Point p) const;

  // The grid itself, for sums over buckets: row-major bucket numbers.
  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double bucketSize() const { return bucket_m_; }
  int bucketX(double x) const;
  int bucketY(double y) const;
  int countIn(int bucket) const {
    return first_[static_cast<std::size_t>(bucket) + 1] - first_[static_cast<std::size_t>(bucket)];
  }
  // True when `p` lies in the grid's box (its bucket numbers are not clamped).
  bool covers(Point p) const;
  // Appends the indices of the points in the buckets that overlap the box [lo, hi].
  void appendInBox(Point lo, Point hi, std::vector<int>& out) const;

 private:
  double bucket_m_;
  Point origin_;
  int cols_ = 0, rows_ = 0;
  std::vector<int> first_;  // per bucket (row-major), into members_; size cols*rows + 1
  std::vector<int> members_;
};

}  // namespace skyroute
