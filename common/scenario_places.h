// The places of a scenario: positions and cells given on the map (metres, cell indices)
// or on the earth (WGS84 latitude_deg / longitude_deg, through the map's projection,
// common/geo.h). A place given by coordinates snaps to the cell that holds it, and the
// snap distance is noted for the user. Used by the scenario reader only.
#pragma once

#include <string>
#include <vector>

#include "common/geo.h"
#include "common/geometry.h"
#include "common/yaml_node.h"

namespace skyroute {

// The most cells a map may have (and so the bound of a cell index).
inline constexpr long long kMaxCells = 4'000'000;
// The largest map side and site offset the geometry represents exactly enough (10,000 km:
// squares of distances stay far from overflow and from losing the metres).
inline constexpr double kMaxExtentM = 1e7;

struct PlaceContext {
  const Grid& grid;
  const MapProjection* projection;  // null without area.origin
  std::vector<std::string>& notes;  // what was snapped, and how far
};

// x_m / y_m, or latitude_deg / longitude_deg (needs area.origin); one form only. The
// caller checks which other keys the map may hold.
Point readPosition(const ConfigNode& node, const PlaceContext& places);
// A cell given as [x, y], or as a map with a position (snapped; `what` names it in the
// note). Must be on the grid.
Cell readPlaceCell(const ConfigNode& node, const PlaceContext& places, const std::string& what);
// The cells whose centre lies inside a polygon of positions (at least three).
std::vector<Cell> polygonCells(const ConfigNode& node, const PlaceContext& places);

}  // namespace skyroute
