// The scenario's blocks of plain settings (rewards:, vehicle:, metrics:, channel:,
// learning:), each read by a table of its keys (common/config_block.h), for the
// scenario reader (scenario_reader.cc). Each throws ConfigError naming file, line and key.
#pragma once

#include "common/scenario.h"
#include "common/yaml_node.h"

namespace skyroute {

RewardTable readRewards(const ConfigNode& root);
VehicleSpec readVehicle(const ConfigNode& root);
MetricsSpec readMetrics(const ConfigNode& root);
ChannelSpec readChannel(const ConfigNode& root);
// learning:, epsilon: inside it; learning.deep is kept as written for the deep learners.
LearningSpec readLearning(const ConfigNode& root);

}  // namespace skyroute
