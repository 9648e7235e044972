// The registry of channel models, by the name a scenario gives in `channel.model`.
#include <functional>
#include <map>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/empirical_disc_model.h"
#include "cellular_channel/empirical_fit_model.h"
#include "cellular_channel/empirical_model.h"
#include "cellular_channel/ideal_disc_model.h"
#include "cellular_channel/measured_map_model.h"
#include "cellular_channel/tr36777_model.h"
#include "common/yaml_node.h"

namespace skyroute {
namespace {

using Maker = std::function<std::unique_ptr<ChannelModel>(const Scenario&)>;

const std::map<std::string, Maker>& registry() {
  const auto aerial = [](AerialScenario kind) {
    return [kind](const Scenario& s) {
      return std::make_unique<Tr36777Model>(kind, Tr36777Model::readParameters(s.channel),
                                            s.channel, s.sites);
    };
  };
  static const std::map<std::string, Maker> makers = {
      {"empirical",
       [](const Scenario& s) {
         return std::make_unique<EmpiricalModel>(EmpiricalModel::readParameters(s.channel));
       }},
      {"empirical_disc", [](const Scenario& s) { return makeEmpiricalDiscModel(s.channel); }},
      {"empirical_fit",
       [](const Scenario& s) {
         return std::make_unique<EmpiricalFitModel>(
             EmpiricalFitModel::readParameters(s.channel, s.source_file), s.sites);
       }},
      {"ideal_disc",
       [](const Scenario& s) {
         return std::make_unique<IdealDiscModel>(IdealDiscModel::readParameters(s.channel));
       }},
      {"measured_map", [](const Scenario& s) { return std::make_unique<MeasuredMapModel>(s); }},
      {"tr36777_rma_av", aerial(AerialScenario::kRma)},
      {"tr36777_uma_av", aerial(AerialScenario::kUma)},
      {"tr36777_umi_av", aerial(AerialScenario::kUmi)},
  };
  return makers;
}

}  // namespace

std::vector<std::string> channelModelNames() {
  std::vector<std::string> names;
  for (const auto& [name, maker] : registry()) names.push_back(name);
  return names;
}

std::unique_ptr<ChannelModel> makeChannelModel(const Scenario& scenario) {
  const ChannelSpec& spec = scenario.channel;
  const auto it = registry().find(spec.model);
  if (it != registry().end()) return it->second(scenario);
  std::string known;
  for (const auto& name : channelModelNames()) known += (known.empty() ? "" : ", ") + name;
  throw ConfigError(spec.model_location, "channel.model",
                    "unknown channel model '" + spec.model + "' (known: " + known + ")");
}

}  // namespace skyroute
