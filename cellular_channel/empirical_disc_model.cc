#include "cellular_channel/empirical_disc_model.h"

#include "cellular_channel/empirical_model.h"

namespace skyroute {

std::unique_ptr<ChannelModel> makeEmpiricalDiscModel(const ChannelSpec& spec) {
  if (spec.reliable_zone.min_rsrp_dbm || spec.reliable_zone.min_rsrq_db) {
    throw ConfigError(spec.model_location, "channel.model",
                      "empirical_disc is the 500 m / 85 m constraint alone: RSRP / RSRQ "
                      "thresholds in channel.reliable_zone need the 'empirical' model");
  }
  return std::make_unique<EmpiricalModel>(EmpiricalModel::readParameters(spec), "empirical_disc");
}

}  // namespace skyroute
