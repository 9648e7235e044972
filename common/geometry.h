// Grid geometry: cells of the planning grid, metres on the map, and the exact length of
// a straight segment that lies inside a union of discs (the reliable zone, eq. 4).
#pragma once

#include <vector>

namespace skyroute {

struct Point {
  double x = 0.0;  // metres east of the map's south-west corner
  double y = 0.0;  // metres north of the map's south-west corner
};

struct Cell {
  int x = 0;  // column, 0 at the west edge
  int y = 0;  // row, 0 at the south edge
  int z = 0;  // altitude layer (flight.altitudes_m), 0 the lowest
  friend bool operator==(Cell a, Cell b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
  friend bool operator!=(Cell a, Cell b) { return !(a == b); }
  // Layer, then row-major order, so paths (vectors of cells) can key a map.
  friend bool operator<(Cell a, Cell b) {
    return a.z != b.z ? a.z < b.z : a.y != b.y ? a.y < b.y : a.x < b.x;
  }
};

// A rectangular grid of square cells. Cells are indexed row-major: index = y * cols + x.
class Grid {
 public:
  Grid() = default;
  Grid(int cols, int rows, double cell_size_m)
      : cols_(cols), rows_(rows), cell_size_m_(cell_size_m) {}

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  int cellCount() const { return cols_ * rows_; }
  double cellSize() const { return cell_size_m_; }

  bool contains(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < cols_ && c.y < rows_; }
  int index(Cell c) const { return c.y * cols_ + c.x; }
  Cell cellAt(int index) const { return {index % cols_, index / cols_}; }
  Point center(Cell c) const { return {(c.x + 0.5) * cell_size_m_, (c.y + 0.5) * cell_size_m_}; }

 private:
  int cols_ = 0;
  int rows_ = 0;
  double cell_size_m_ = 0.0;
};

struct Disc {
  Point center;
  double radius_m = 0.0;
};

double distance(Point a, Point b);

// A part of a segment a + t (b - a), t from `begin` to `end` in [0, 1].
struct Interval {
  double begin = 0.0;
  double end = 0.0;
};

// The parts of the segment a-b inside at least one of the discs, merged and in order.
std::vector<Interval> intervalsInsideDiscs(Point a, Point b, const std::vector<Disc>& discs);

// Length in metres of the segment a-b that lies inside at least one of the discs.
// Exact: each disc cuts the segment in one interval; the union of intervals is measured.
double lengthInsideDiscs(Point a, Point b, const std::vector<Disc>& discs);

bool insideAnyDisc(Point p, const std::vector<Disc>& discs);

}  // namespace skyroute
