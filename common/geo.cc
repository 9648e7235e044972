#include "common/geo.h"

#include <proj.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <geodesic.h>

namespace skyroute {
namespace {

std::string tmercDefinition(double lat_0, double lon_0) {
  char text[200];
  std::snprintf(text, sizeof text,
                "+proj=tmerc +lat_0=%.10f +lon_0=%.10f +k=1 +x_0=0 +y_0=0 +ellps=WGS84 "
                "+units=m +no_defs +type=crs",
                lat_0, lon_0);
  return text;
}

}  // namespace

// EPSG:4326 to the projected system, with axes in (longitude, latitude) order.
struct MapProjection::Transform {
  PJ_CONTEXT* context = nullptr;
  PJ* transform = nullptr;

  explicit Transform(const std::string& definition) {
    context = proj_context_create();
    PJ* raw = proj_create_crs_to_crs(context, "EPSG:4326", definition.c_str(), nullptr);
    if (raw) {
      transform = proj_normalize_for_visualization(context, raw);
      proj_destroy(raw);
    }
    if (!transform) {
      const std::string why = proj_context_errno_string(context, proj_context_errno(context));
      proj_context_destroy(context);
      throw std::runtime_error("PROJ cannot make the map projection '" + definition + "': " + why);
    }
  }
  ~Transform() {
    proj_destroy(transform);
    proj_context_destroy(context);
  }
  PJ_COORD run(PJ_DIRECTION direction, double a, double b) const {
    return proj_trans(transform, direction, proj_coord(a, b, 0.0, 0.0));
  }
};

MapProjection::MapProjection(GeoPoint origin, double width_m, double height_m) : origin_(origin) {
  // The central meridian runs through the map's middle: found with a first projection
  // whose meridian is the origin's, by taking the middle of the map back to WGS84.
  const Transform first(tmercDefinition(origin.latitude_deg, origin.longitude_deg));
  const PJ_COORD middle = first.run(PJ_INV, width_m / 2.0, height_m / 2.0);
  definition_ = tmercDefinition(origin.latitude_deg, middle.lpzt.lam);
  transform_ = std::make_unique<Transform>(definition_);
  const PJ_COORD o = transform_->run(PJ_FWD, origin.longitude_deg, origin.latitude_deg);
  origin_projected_ = {o.xy.x, o.xy.y};
}

MapProjection::~MapProjection() = default;
MapProjection::MapProjection(MapProjection&&) noexcept = default;
MapProjection& MapProjection::operator=(MapProjection&&) noexcept = default;

Point MapProjection::toMap(GeoPoint p) const {
  const PJ_COORD c = transform_->run(PJ_FWD, p.longitude_deg, p.latitude_deg);
  return {c.xy.x - origin_projected_.x, c.xy.y - origin_projected_.y};
}

GeoPoint MapProjection::toGeo(Point p) const {
  const PJ_COORD c = transform_->run(PJ_INV, p.x + origin_projected_.x, p.y + origin_projected_.y);
  return {c.lpzt.phi, c.lpzt.lam};
}

double geodesicDistanceM(GeoPoint a, GeoPoint b) {
  geod_geodesic wgs84;
  geod_init(&wgs84, 6378137.0, 1.0 / 298.257223563);
  double s12 = 0.0;
  geod_inverse(&wgs84, a.latitude_deg, a.longitude_deg, b.latitude_deg, b.longitude_deg, &s12,
               nullptr, nullptr);
  return s12;
}

}  // namespace skyroute
