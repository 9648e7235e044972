// An idealised channel: free-space propagation and a reliable zone that is a plain disc
// around every site, at any altitude. It is the "coverage disc" picture that the paper
// itself names as the limit of its assumption, and a second model to swap in: the
// empirical model has no reliable zone above 85 m, this one has.
//
//   RSRP = P_tx - 10 log10(n_sc) - FSPL(d3D, f),  FSPL = 20 log10(d3D / m) + 20 log10(f / MHz)
//   - 27.55 RSRQ = rsrq_db (no interference or load in this model)
//
// d3D from the antenna (site height) to the UAV; n_sc subcarriers share the power.
//
// Parameters (`channel.parameters`, all optional):
//   radius_m: 500        reliable-zone radius around every site (m)
//   subcarriers: 600     n_sc, 50 resource blocks of 12 subcarriers (10 MHz LTE)
//   rsrq_db: -3          the RSRQ reported everywhere (dB)
// `channel.reliable_zone` is not used: the disc is the whole of this model's zone.
#pragma once

#include "cellular_channel/channel_model.h"

namespace skyroute {

struct IdealDiscParameters {
  double radius_m = 500.0;
  double subcarriers = 600.0;
  double rsrq_db = -3.0;
};

class IdealDiscModel final : public ChannelModel {
 public:
  explicit IdealDiscModel(IdealDiscParameters parameters = {}) : p_(parameters) {}
  static IdealDiscParameters readParameters(const ChannelSpec& spec);

  std::string name() const override { return "ideal_disc"; }
  LinkMeasurement link(const std::vector<Site>& sites, int site, Point uav,
                       double altitude_m) const override;
  // Free space over the 3D distance, which grows with the horizontal one.
  bool rsrpFallsWithDistance() const override { return true; }
  std::vector<Disc> reliableZone(const std::vector<Site>& sites, double altitude_m,
                                 const ReliableZoneSpec& spec) const override;
  Budget budget(const Site& site, double distance_2d_m, double altitude_m) const override;
  // Free space over the horizontal distance (never longer than the 3-D one).
  double rsrpCeilingDbm(const std::vector<Site>& sites, double distance_2d_m,
                        double altitude_m) const override;
  double rsrpFloorDbm(const std::vector<Site>& sites, double distance_2d_m,
                      double altitude_m) const override;

 private:
  IdealDiscParameters p_;
};

}  // namespace skyroute
