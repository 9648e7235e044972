// The interface every channel model implements. A model answers two questions: what
// link does a UAV at a point measure from a site, and where is the reliable zone.
// Models are chosen by name from the scenario (`channel.model`) via makeChannelModel.
#pragma once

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
};

// Builds the model named in `spec.model` with its `spec.parameters`. Throws ConfigError
// for an unknown name or a bad parameter.
std::unique_ptr<ChannelModel> makeChannelModel(const ChannelSpec& spec);

std::vector<std::string> channelModelNames();

// Evaluates `model` over every cell centre of the scenario's grid at its altitude.
RadioMap buildRadioMap(const Scenario& scenario, const ChannelModel& model);

}  // namespace skyroute
