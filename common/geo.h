// Places on the earth and the map's local projection. Every conversion between WGS84
// (EPSG:4326) and the map's metres goes through PROJ; nothing here is hand-written
// geodesy.
//
// The projection is a transverse Mercator on the WGS84 ellipsoid with scale 1 on its
// central meridian, which runs through the middle of the map (PROJ `+proj=tmerc +k=1`).
// The map's x is east and y north of `area.origin`, the south-west corner, in that
// projection. Transverse Mercator is conformal (angles and so headings are true) and
// its scale error grows with the square of the distance from the central meridian:
// k = 1 + x^2 / (2 R^2), 7.7 ppm at 25 km, so a 50 km wide map measures every distance
// within 8 ppm (0.4 m over 50 km); docs/geography.md gives the measured figures. UTM
// would put the map in a fixed zone with k = 0.9996 (400 ppm, 20 m over 50 km).
#pragma once

#include <memory>
#include <string>

#include "common/geometry.h"

namespace skyroute {

// WGS84 latitude and longitude in degrees.
struct GeoPoint {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
};

class MapProjection {
 public:
  // The projection of a map `width_m` x `height_m` whose south-west corner is `origin`.
  // Throws std::runtime_error if PROJ cannot make it (no proj.db).
  MapProjection(GeoPoint origin, double width_m, double height_m);
  ~MapProjection();
  MapProjection(MapProjection&&) noexcept;
  MapProjection& operator=(MapProjection&&) noexcept;

  Point toMap(GeoPoint p) const;
  GeoPoint toGeo(Point p) const;
  GeoPoint origin() const { return origin_; }
  // The PROJ definition of the projected system, for documents and metadata.
  const std::string& definition() const { return definition_; }

 private:
  struct Transform;
  GeoPoint origin_;
  std::string definition_;
  std::unique_ptr<Transform> transform_;  // one PROJ context each: not shared by threads
  Point origin_projected_;
};

// The geodesic (ellipsoidal) distance in metres between two points on WGS84 (PROJ's
// geodesic routines, Karney's algorithm).
double geodesicDistanceM(GeoPoint a, GeoPoint b);

}  // namespace skyroute
