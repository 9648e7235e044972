#include "cellular_channel/ideal_disc_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/yaml_node.h"

namespace skyroute {

IdealDiscParameters IdealDiscModel::readParameters(const ChannelSpec& spec) {
  IdealDiscParameters p;
  if (!spec.parameters) return p;
  const ConfigNode& node = *spec.parameters;
  node.allowOnlyKeys({"radius_m", "subcarriers", "rsrq_db"});
  p.radius_m = node.number("radius_m", p.radius_m, 0.0, 1e6);
  p.subcarriers = node.number("subcarriers", p.subcarriers, 1.0, 1e5);
  p.rsrq_db = node.number("rsrq_db", p.rsrq_db, -40.0, 0.0);
  return p;
}

LinkMeasurement IdealDiscModel::link(const std::vector<Site>& sites, int site, Point uav,
                                     double altitude_m) const {
  const Site& s = sites[static_cast<std::size_t>(site)];
  const double d2 = distance(uav, s.position);
  const double dz = altitude_m - s.antenna_height_m;
  const double d3 = std::max(1.0, std::hypot(d2, dz));
  const double fspl = 20.0 * std::log10(d3) + 20.0 * std::log10(s.frequency_mhz) - 27.55;
  LinkMeasurement m;
  m.site = site;
  m.distance_m = d2;
  m.rsrp_dbm = s.tx_power_dbm - 10.0 * std::log10(p_.subcarriers) - fspl;
  m.rsrq_db = p_.rsrq_db;
  return m;
}

double IdealDiscModel::rsrpCeilingDbm(const std::vector<Site>& sites, double distance_2d_m,
                                      double altitude_m) const {
  (void)altitude_m;
  double strongest = -std::numeric_limits<double>::infinity();
  for (const Site& s : sites) {
    strongest = std::max(strongest, s.tx_power_dbm - 20.0 * std::log10(s.frequency_mhz));
  }
  return strongest - 10.0 * std::log10(p_.subcarriers) + 27.55 -
         20.0 * std::log10(std::max(1.0, distance_2d_m));
}

double IdealDiscModel::rsrpFloorDbm(const std::vector<Site>& sites, double distance_2d_m,
                                    double altitude_m) const {
  double weakest = std::numeric_limits<double>::infinity(), height_gap = 0.0;
  for (const Site& s : sites) {
    weakest = std::min(weakest, s.tx_power_dbm - 20.0 * std::log10(s.frequency_mhz));
    height_gap = std::max(height_gap, std::abs(altitude_m - s.antenna_height_m));
  }
  return weakest - 10.0 * std::log10(p_.subcarriers) + 27.55 -
         20.0 * std::log10(std::max(1.0, std::hypot(distance_2d_m, height_gap)));
}

std::vector<Disc> IdealDiscModel::reliableZone(const std::vector<Site>& sites, double,
                                               const ReliableZoneSpec&) const {
  std::vector<Disc> zone;
  if (p_.radius_m <= 0.0) return zone;
  for (const Site& site : sites) zone.push_back({site.position, p_.radius_m});
  return zone;
}

IdealDiscModel::Budget IdealDiscModel::budget(const Site& site, double d2d,
                                              double altitude_m) const {
  Budget b;
  b.los_probability = 1.0;  // free space
  Site at_origin = site;
  at_origin.position = {0.0, 0.0};
  b.path_loss_db = site.tx_power_dbm - 10.0 * std::log10(p_.subcarriers) -
                   link({at_origin}, 0, {d2d, 0.0}, altitude_m).rsrp_dbm;
  return b;
}

}  // namespace skyroute
