// The interface every channel model implements. A model answers two questions: what
// link does a UAV at a point measure from a site, and where is the reliable zone.
// Models are chosen by name from the scenario (`channel.model`) via makeChannelModel.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "common/radio_map.h"
#include "common/scenario.h"

namespace skyroute {

class ChannelModel {
 public:
  virtual ~ChannelModel() = default;

  virtual std::string name() const = 0;

  // The link a UAV at `uav` (metres on the map), `altitude_m` above ground, measures
  // from `sites[site]`.
  virtual LinkMeasurement link(const std::vector<Site>& sites, int site, Point uav,
                               double altitude_m) const = 0;

  // The reliable zone at `altitude_m` as a union of discs (empty: no reliable coverage).
  virtual std::vector<Disc> reliableZone(const std::vector<Site>& sites, double altitude_m,
                                         const ReliableZoneSpec& spec) const = 0;

  // True when the RSRQ of link() is that of the site alone and the radio map must form
  // it from every site's power (interference.h); false when the model's RSRQ already
  // describes a loaded network (a fit to measurements).
  virtual bool rsrqFromInterference() const { return false; }

  // True when link()'s RSRP from a site, at a given altitude, depends only on the UAV's
  // horizontal distance to it and never rises with it (no shadowing, no LoS draw): its
  // least and greatest over a straight leg are then at the leg's farthest and nearest
  // points, which shows most legs quiet without sampling them (leg_bounds.h).
  virtual bool rsrpFallsWithDistance() const { return false; }

  // An upper bound on the RSRP any of `sites` gives a UAV at `altitude_m` that is
  // `distance_2d_m` or farther from it, non-increasing in the distance: the radio map
  // asks sites nearest first and stops where no farther one can be the strongest
  // (site_search.h). +inf, the default, means "no bound": every site is asked.
  virtual double rsrpCeilingDbm(const std::vector<Site>& sites, double distance_2d_m,
                                double altitude_m) const {
    (void)sites, (void)distance_2d_m, (void)altitude_m;
    return std::numeric_limits<double>::infinity();
  }
  // A lower bound on the RSRP any of `sites` gives a UAV `distance_2d_m` or closer,
  // non-increasing in the distance: with rsrpCeilingDbm it brackets the power of far
  // sites summed in aggregate. -inf, the default: far sites are summed one by one.
  virtual double rsrpFloorDbm(const std::vector<Site>& sites, double distance_2d_m,
                              double altitude_m) const {
    (void)sites, (void)distance_2d_m, (void)altitude_m;
    return -std::numeric_limits<double>::infinity();
  }

  // The shadowing in link()'s RSRP at `uav`: the realised value (subtracted from the
  // median) and the sigma of its distribution; zeros for a model without shadowing or
  // with it off. The expected outage probability treats it as unknown (link_profile.h).
  struct Shadowing {
    double realised_db = 0.0;
    double sigma_db = 0.0;
  };
  virtual Shadowing shadowing(const std::vector<Site>& sites, int site, Point uav,
                              double altitude_m) const {
    (void)sites, (void)site, (void)uav, (void)altitude_m;
    return {};
  }

  // The parts of a link's budget, for `skyroute channel probe`; NaN where the model has
  // no such notion.
  struct Budget {
    double path_loss_db = std::numeric_limits<double>::quiet_NaN();
    double los_probability = std::numeric_limits<double>::quiet_NaN();
    double shadowing_sigma_db = std::numeric_limits<double>::quiet_NaN();
  };
  virtual Budget budget(const Site& site, double distance_2d_m, double altitude_m) const {
    (void)site, (void)distance_2d_m, (void)altitude_m;
    return {};
  }
};

// Builds the model named in the scenario's `channel.model` with its
// `channel.parameters` (a model may need the sites, for their shadowing streams, or the
// scenario file's folder, for a fit file). Throws ConfigError for an unknown name or a
// bad parameter.
std::unique_ptr<ChannelModel> makeChannelModel(const Scenario& scenario);

std::vector<std::string> channelModelNames();

// Every site's link at `p` at the flight altitude, with RSRQ formed from all of them
// where the model asks for it (rsrqFromInterference), and their RSRP in `rsrp_dbm`:
// what the radio map, the coverage field and the handover count all start from.
void linksAt(const Scenario& scenario, const ChannelModel& model, Point p,
             std::vector<LinkMeasurement>& links, std::vector<double>& rsrp_dbm);

// Evaluates `model` over every cell centre of the scenario's grid at its altitude
// (and, with rewards.outage_per_s, the outage probability there).
RadioMap buildRadioMap(const Scenario& scenario, const ChannelModel& model);

}  // namespace skyroute
