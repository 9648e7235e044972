// `empirical_disc`: the paper's channel assumption alone. Links as the `empirical` model
// gives them (empirical_model.h: the suburban least-squares fit of RSRP and RSRQ), and
// the reliable zone is exactly the constraint of the paper's reference [14]: a disc of
// channel.reliable_zone.max_distance_m (500 m) around every site, up to max_altitude_m
// (85 m). RSRP / RSRQ thresholds are refused: they belong to the `empirical` model.
//
// Parameters (`channel.parameters`): those of the `empirical` model, same units and
// defaults.
#pragma once

#include <memory>

#include "cellular_channel/channel_model.h"

namespace skyroute {

// Throws ConfigError when the scenario sets min_rsrp_dbm or min_rsrq_db.
std::unique_ptr<ChannelModel> makeEmpiricalDiscModel(const ChannelSpec& spec);

}  // namespace skyroute
