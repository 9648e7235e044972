#include "common/scenario_places.h"

#include <cmath>
#include <cstdio>

namespace skyroute {
namespace {

bool hasAny(const ConfigNode& node, std::initializer_list<const char*> keys) {
  for (const char* key : keys)
    if (node.has(key)) return true;
  return false;
}

Cell readCellIndices(const ConfigNode& node) {
  if (!node.isSequence() || node.size() != 2) {
    node.fail("expected a cell as [x, y] or a place as {latitude_deg, longitude_deg}");
  }
  // Bounded before it becomes an int, so 4294967297 is not cell 1.
  const auto coordinate = [&](std::size_t i) {
    const ConfigNode c = node.at(i);
    const long long v = c.asInteger();
    if (v < 0 || v >= kMaxCells) {
      c.fail("must be a cell index in 0.." + std::to_string(kMaxCells - 1) + ", got " +
             std::to_string(v));
    }
    return static_cast<int>(v);
  };
  return {coordinate(0), coordinate(1)};
}

void requireOnGrid(const ConfigNode& node, Cell cell, const Grid& grid) {
  if (!grid.contains(cell)) {
    node.fail("cell [" + std::to_string(cell.x) + ", " + std::to_string(cell.y) +
              "] is off the grid (columns 0.." + std::to_string(grid.cols() - 1) + ", rows 0.." +
              std::to_string(grid.rows() - 1) + ")");
  }
}

// Even-odd rule: a horizontal ray from p crosses the boundary an odd number of times.
bool insidePolygon(Point p, const std::vector<Point>& polygon) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Point a = polygon[i], b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) {
      inside = !inside;
    }
  }
  return inside;
}

}  // namespace

Point readPosition(const ConfigNode& node, const PlaceContext& places) {
  node.requireMap();
  const bool on_map = hasAny(node, {"x_m", "y_m"});
  const bool on_earth = hasAny(node, {"latitude_deg", "longitude_deg"});
  if (on_map && on_earth) {
    node.fail("give either x_m / y_m or latitude_deg / longitude_deg, not both");
  }
  if (!on_earth) {
    for (const char* key : {"x_m", "y_m"}) node.child(key);  // required: names a missing one
    return {node.number("x_m", 0.0, -kMaxExtentM, kMaxExtentM),
            node.number("y_m", 0.0, -kMaxExtentM, kMaxExtentM)};
  }
  for (const char* key : {"latitude_deg", "longitude_deg"}) node.child(key);
  if (!places.projection) {
    node.fail("latitude_deg / longitude_deg need area.origin to place them on the map");
  }
  const GeoPoint geo{node.number("latitude_deg", 0.0, -90.0, 90.0),
                     node.number("longitude_deg", 0.0, -180.0, 180.0)};
  const Point p = places.projection->toMap(geo);
  if (!(std::fabs(p.x) <= kMaxExtentM && std::fabs(p.y) <= kMaxExtentM)) {
    node.fail("the place is more than 10,000 km from area.origin");
  }
  return p;
}

Cell readPlaceCell(const ConfigNode& node, const PlaceContext& places, const std::string& what) {
  if (!node.isMap()) {
    const Cell cell = readCellIndices(node);
    requireOnGrid(node, cell, places.grid);
    return cell;
  }
  node.allowOnlyKeys({"x_m", "y_m", "latitude_deg", "longitude_deg"});
  const Point p = readPosition(node, places);
  const double size = places.grid.cellSize();
  const Cell cell{static_cast<int>(std::floor(p.x / size)),
                  static_cast<int>(std::floor(p.y / size))};
  if (!(p.x >= 0.0 && p.y >= 0.0) || !places.grid.contains(cell)) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "the place is off the map: %.1f m east, %.1f m north of "
                  "area.origin, the map is %.0f m x %.0f m",
                  p.x, p.y, places.grid.cols() * size, places.grid.rows() * size);
    node.fail(text);
  }
  char note[200];
  std::snprintf(note, sizeof note,
                "%s: snapped to cell [%d, %d], %.1f m from the place given (%s:%lld)", what.c_str(),
                cell.x, cell.y, distance(p, places.grid.center(cell)), node.file().c_str(),
                node.location().line);
  places.notes.emplace_back(note);
  return cell;
}

std::vector<Cell> polygonCells(const ConfigNode& node, const PlaceContext& places) {
  node.requireSequence();
  if (node.size() < 3) node.fail("a polygon needs at least three places");
  std::vector<Point> polygon;
  for (std::size_t i = 0; i < node.size(); ++i) {
    node.at(i).allowOnlyKeys({"x_m", "y_m", "latitude_deg", "longitude_deg"});
    polygon.push_back(readPosition(node.at(i), places));
  }
  std::vector<Cell> cells;
  for (int i = 0; i < places.grid.cellCount(); ++i) {
    const Cell c = places.grid.cellAt(i);
    if (insidePolygon(places.grid.center(c), polygon)) cells.push_back(c);
  }
  if (cells.empty()) node.fail("the polygon holds no cell centre of the map");
  return cells;
}

}  // namespace skyroute
