#include "cellular_channel/empirical_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/yaml_node.h"

namespace skyroute {
LogDistanceFit readLogDistanceFit(const ConfigNode& parameters, const char* key,
                                  LogDistanceFit fit) {
  const auto node = parameters.optionalChild(key);
  if (!node) return fit;
  node->allowOnlyKeys({"intercept_db", "log_distance_db", "height_db_per_m"});
  fit.intercept_db = node->number("intercept_db", fit.intercept_db, -300.0, 100.0);
  fit.log_distance_db =
      node->number("log_distance_db", fit.log_distance_db, -200.0, 0.0, false, true);
  fit.height_db_per_m = node->number("height_db_per_m", fit.height_db_per_m, -10.0, 10.0);
  return fit;
}

double LogDistanceFit::at(double distance_m, double height_m) const {
  return atLog10(std::log10(distance_m), height_m);
}

double LogDistanceFit::distanceAtLevel(double level_db, double height_m) const {
  return std::pow(10.0, (level_db - intercept_db - height_db_per_m * height_m) / log_distance_db);
}

EmpiricalParameters EmpiricalModel::readParameters(const ChannelSpec& spec) {
  EmpiricalParameters p;
  if (!spec.parameters) return p;
  const ConfigNode& node = *spec.parameters;
  node.allowOnlyKeys(
      {"rsrp", "rsrq", "reference_tx_power_dbm", "reference_frequency_mhz", "min_distance_m"});
  p.rsrp = readLogDistanceFit(node, "rsrp", p.rsrp);
  p.rsrq = readLogDistanceFit(node, "rsrq", p.rsrq);
  p.reference_tx_power_dbm =
      node.number("reference_tx_power_dbm", p.reference_tx_power_dbm, -30.0, 80.0);
  p.reference_frequency_mhz =
      node.number("reference_frequency_mhz", p.reference_frequency_mhz, 400.0, 100000.0);
  p.min_distance_m = node.number("min_distance_m", p.min_distance_m, 0.0, 10000.0, true);
  return p;
}

double siteRsrpOffsetDb(const Site& site, double reference_tx_power_dbm,
                        double reference_frequency_mhz) {
  // On the reference carrier the logarithm is 0 exactly: the same bits without it.
  const double carrier_db = site.frequency_mhz == reference_frequency_mhz
                                ? 0.0
                                : 20.0 * std::log10(site.frequency_mhz / reference_frequency_mhz);
  return site.tx_power_dbm - reference_tx_power_dbm - carrier_db;
}

double largestRsrpOffsetDb(const std::vector<Site>& sites, double reference_tx_power_dbm,
                           double reference_frequency_mhz) {
  double largest = -std::numeric_limits<double>::infinity();
  for (const Site& site : sites) {
    largest =
        std::max(largest, siteRsrpOffsetDb(site, reference_tx_power_dbm, reference_frequency_mhz));
  }
  return largest;
}

double smallestRsrpOffsetDb(const std::vector<Site>& sites, double reference_tx_power_dbm,
                            double reference_frequency_mhz) {
  double smallest = std::numeric_limits<double>::infinity();
  for (const Site& site : sites) {
    smallest =
        std::min(smallest, siteRsrpOffsetDb(site, reference_tx_power_dbm, reference_frequency_mhz));
  }
  return smallest;
}

double EmpiricalModel::rsrpFloorDbm(const std::vector<Site>& sites, double distance_2d_m,
                                    double altitude_m) const {
  return p_.rsrp.at(std::max(distance_2d_m, p_.min_distance_m), altitude_m) +
         smallestRsrpOffsetDb(sites, p_.reference_tx_power_dbm, p_.reference_frequency_mhz);
}

double EmpiricalModel::rsrpCeilingDbm(const std::vector<Site>& sites, double distance_2d_m,
                                      double altitude_m) const {
  return p_.rsrp.at(std::max(distance_2d_m, p_.min_distance_m), altitude_m) +
         largestRsrpOffsetDb(sites, p_.reference_tx_power_dbm, p_.reference_frequency_mhz);
}

double EmpiricalModel::rsrpOffset(const Site& site) const {
  return siteRsrpOffsetDb(site, p_.reference_tx_power_dbm, p_.reference_frequency_mhz);
}

LinkMeasurement EmpiricalModel::link(const std::vector<Site>& sites, int site, Point uav,
                                     double altitude_m) const {
  const Site& s = sites[static_cast<std::size_t>(site)];
  const double d = distance(uav, s.position);
  const double d_fit = std::max(d, p_.min_distance_m);
  LinkMeasurement m;
  m.site = site;
  m.distance_m = d;
  const double log10_d = std::log10(d_fit);
  m.rsrp_dbm = p_.rsrp.atLog10(log10_d, altitude_m) + rsrpOffset(s);
  m.rsrq_db = p_.rsrq.atLog10(log10_d, altitude_m);
  return m;
}

std::vector<Disc> EmpiricalModel::reliableZone(const std::vector<Site>& sites, double altitude_m,
                                               const ReliableZoneSpec& spec) const {
  std::vector<Disc> zone;
  if (altitude_m > spec.max_altitude_m) return zone;
  // Within the clamp distance the level is flat: the whole clamp disc meets a threshold
  // or none of the zone does.
  const auto radiusFor = [&](const LogDistanceFit& fit, double level_db) {
    if (fit.at(p_.min_distance_m, altitude_m) < level_db) return 0.0;
    return std::max(p_.min_distance_m, fit.distanceAtLevel(level_db, altitude_m));
  };
  for (const Site& site : sites) {
    double radius = spec.max_distance_m;
    if (spec.min_rsrp_dbm) {
      radius = std::min(radius, radiusFor(p_.rsrp, *spec.min_rsrp_dbm - rsrpOffset(site)));
    }
    if (spec.min_rsrq_db) radius = std::min(radius, radiusFor(p_.rsrq, *spec.min_rsrq_db));
    if (radius > 0.0) zone.push_back({site.position, radius});
  }
  return zone;
}

EmpiricalModel::Budget EmpiricalModel::budget(const Site& site, double d2d,
                                              double altitude_m) const {
  Budget b;
  b.path_loss_db = site.tx_power_dbm -
                   (p_.rsrp.at(std::max(d2d, p_.min_distance_m), altitude_m) + rsrpOffset(site));
  return b;
}

}  // namespace skyroute
