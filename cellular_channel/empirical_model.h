// The paper's empirical aerial channel (its reference [14], Behjati et al., Sensors
// 22(15):5522, 2022): RSRP and RSRQ fall with log distance and with flight height,
// and reliable coverage reaches 500 m from a site up to 85 m altitude.
//
//   RSRP(d, h) = a_p + b_p log10(max(d, d_min)) + c_p h + (P_tx - P_ref) - 20 log10(f / f_ref)
//   RSRQ(d, h) = a_q + b_q log10(max(d, d_min)) + c_q h
//
// d: horizontal distance UAV to site (m), h: UAV height above ground (m), P_tx: the
// site's tx_power_dbm, f: the site's carrier frequency. The default coefficients are the
// plain least-squares fit to the 8,456 samples of the suburban campaign in
// shared/data/suburban_lte_drone_measurements.csv (UKM Bangi, four eNBs, 6-119 m,
// 11-1045 m), as given in shared/data/README.md: RSRP residual RMSE 4.68 dB, RSRQ
// 2.80 dB. The campaign's eNBs are taken as 46 dBm at 1800 MHz (P_ref, f_ref); the
// frequency term is free-space scaling, an assumption for sites on other carriers.
//
// Parameters (`channel.parameters`, all optional):
//   rsrp: {intercept_db: -49.6, log_distance_db: -10.55, height_db_per_m: -0.0126}
//   rsrq: {intercept_db: -1.67, log_distance_db: -3.72, height_db_per_m: -0.0151}
//   reference_tx_power_dbm: 46      reference_frequency_mhz: 1800
//   min_distance_m: 10              (the fit holds from 11 m; closer is clamped)
// log_distance_db must be negative so that the thresholded zone of a site is a disc.
//
// Reliable zone of site i: the disc of radius min(max_distance_m, r_rsrp, r_rsrq)
// around it if the altitude is at most max_altitude_m, where r_rsrp (r_rsrq) is the
// distance at which RSRP (RSRQ) falls to its optional threshold.
#pragma once

#include "cellular_channel/channel_model.h"

namespace skyroute {

struct LogDistanceFit {
  double intercept_db = 0.0;
  double log_distance_db = 0.0;  // dB per decade of distance
  double height_db_per_m = 0.0;

  double at(double distance_m, double height_m) const;
  // The same from log10 of the distance, so that two fits at one distance take it once.
  double atLog10(double log10_distance, double height_m) const {
    return intercept_db + log_distance_db * log10_distance + height_db_per_m * height_m;
  }
  // Distance at which the fit falls to `level_db` at `height_m` (log_distance_db < 0).
  double distanceAtLevel(double level_db, double height_m) const;
};

class ConfigNode;
// Reads the coefficients of one fit (`rsrp:` / `rsrq:` under `parameters`), keeping
// `fit`'s values for keys not given.
LogDistanceFit readLogDistanceFit(const ConfigNode& parameters, const char* key,
                                  LogDistanceFit fit);

// The RSRP offset of a site against a fit's reference transmitter: its transmit power
// and carrier (free-space 20 log10 scaling) relative to the fit's.
double siteRsrpOffsetDb(const Site& site, double reference_tx_power_dbm,
                        double reference_frequency_mhz);
// The largest (smallest) of those offsets over `sites`: -inf (+inf) for none.
double largestRsrpOffsetDb(const std::vector<Site>& sites, double reference_tx_power_dbm,
                           double reference_frequency_mhz);
double smallestRsrpOffsetDb(const std::vector<Site>& sites, double reference_tx_power_dbm,
                            double reference_frequency_mhz);

struct EmpiricalParameters {
  LogDistanceFit rsrp{-49.6, -10.55, -0.0126};
  LogDistanceFit rsrq{-1.67, -3.72, -0.0151};
  double reference_tx_power_dbm = 46.0;
  double reference_frequency_mhz = 1800.0;
  double min_distance_m = 10.0;
};

class EmpiricalModel final : public ChannelModel {
 public:
  explicit EmpiricalModel(EmpiricalParameters parameters = {}, std::string name = "empirical")
      : p_(parameters), name_(std::move(name)) {}

  static EmpiricalParameters readParameters(const ChannelSpec& spec);

  std::string name() const override { return name_; }
  LinkMeasurement link(const std::vector<Site>& sites, int site, Point uav,
                       double altitude_m) const override;
  // The fit falls with log distance (log_distance_db < 0), the site's offset is constant.
  bool rsrpFallsWithDistance() const override { return true; }
  std::vector<Disc> reliableZone(const std::vector<Site>& sites, double altitude_m,
                                 const ReliableZoneSpec& spec) const override;

  // The fit at the distance plus the largest site offset (the fit falls with distance).
  double rsrpCeilingDbm(const std::vector<Site>& sites, double distance_2d_m,
                        double altitude_m) const override;
  double rsrpFloorDbm(const std::vector<Site>& sites, double distance_2d_m,
                      double altitude_m) const override;
  // The loss from the site's transmit power to the fitted RSRP.
  Budget budget(const Site& site, double distance_2d_m, double altitude_m) const override;

  const EmpiricalParameters& parameters() const { return p_; }

 private:
  // The site-specific RSRP offset: transmit power and carrier relative to the fit's.
  double rsrpOffset(const Site& site) const;

  EmpiricalParameters p_;
  std::string name_;
};

}  // namespace skyroute
