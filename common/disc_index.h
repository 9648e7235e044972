// The discs of a reliable zone by position, so that a point or a segment is tested only
// against the discs that can reach it (point_index.h). The answers are those of the
// plain functions of geometry.h over every disc, bit for bit: a disc that cannot touch
// the query adds no interval, and intervals are sorted before they are merged.
#pragma once

#include <vector>

#include "common/geometry.h"
#include "common/point_index.h"

namespace skyroute {

class DiscIndex {
 public:
  // `extent_*`: the box queries lie in (the map); buckets are at least `bucket_m`.
  DiscIndex(const std::vector<Disc>& discs, double bucket_m, Point extent_min, Point extent_max);

  bool inside(Point p) const;                                     // insideAnyDisc
  std::vector<Interval> intervalsInside(Point a, Point b) const;  // intervalsInsideDiscs
  double lengthInside(Point a, Point b) const;                    // lengthInsideDiscs

 private:
  // The discs whose buckets overlap the box around [a, b] grown by the largest radius.
  const std::vector<Disc>& near(Point a, Point b) const;

  std::vector<Disc> discs_;
  double reach_ = 0.0;
  PointIndex index_;
  // Scratch of near(): one per thread, so one index serves parallel queries.
  static thread_local std::vector<int> ids_;
  static thread_local std::vector<Disc> nearby_;
};

}  // namespace skyroute
