// The registry of channel models, by the name a scenario gives in `channel.model`.
#include <functional>
#include <map>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/empirical_model.h"
#include "cellular_channel/ideal_disc_model.h"
#include "common/yaml_node.h"

namespace skyroute {
namespace {

using Maker = std::function<std::unique_ptr<ChannelModel>(const ChannelSpec&)>;

const std::map<std::string, Maker>& registry() {
  static const std::map<std::string, Maker> makers = {
      {"empirical",
       [](const ChannelSpec& spec) {
         return std::make_unique<EmpiricalModel>(EmpiricalModel::readParameters(spec));
       }},
      {"ideal_disc",
       [](const ChannelSpec& spec) {
         return std::make_unique<IdealDiscModel>(IdealDiscModel::readParameters(spec));
       }},
  };
  return makers;
}

}  // namespace

std::vector<std::string> channelModelNames() {
  std::vector<std::string> names;
  for (const auto& [name, maker] : registry()) names.push_back(name);
  return names;
}

std::unique_ptr<ChannelModel> makeChannelModel(const ChannelSpec& spec) {
  const auto it = registry().find(spec.model);
  if (it != registry().end()) return it->second(spec);
  std::string known;
  for (const auto& name : channelModelNames()) known += (known.empty() ? "" : ", ") + name;
  throw ConfigError(spec.model_location, "channel.model",
                    "unknown channel model '" + spec.model + "' (known: " + known + ")");
}

}  // namespace skyroute
