#include "transport/process_roles.h"

#include "common/error.h"
#include "common/seeds.h"
#include "transport/topics.h"

namespace skyroute {

const std::vector<ProcessRole>& processRoles() {
  using namespace topic;
  static const std::vector<ProcessRole> roles = [] {
    std::vector<std::string> recordable(std::begin(kRecordable), std::end(kRecordable));
    return std::vector<ProcessRole>{
        {"channel",
         {kLinkQuery, kControl, kFleetPlan, kFleetState, kFleetStatesSent},
         {kRadioMap, kLinkReport, kControl, kHeartbeat, kFleetLink, kFleetSites}},
        {"world",
         {kRadioMap, kAction, kLinkReport, kControl, kFleetPlan, kFleetSites},
         {kLinkQuery, kObservation, kControl, kHeartbeat, kFleetState, kFleetStatesSent}},
        // A federation's learners (skyroute-learner --learner-index) also exchange
        // models with the aggregator.
        {"learner",
         {kRadioMap, kObservation, kControl, kFleetModel},
         {kScenario, kAction, kEpisodeStats, kPolicy, kControl, kHeartbeat, kModelUpdate}},
        {"aggregator", {kRadioMap, kModelUpdate, kControl}, {kFleetModel, kControl, kHeartbeat}},
        // The recorder reads every topic but the heartbeat, and aborts through control.
        {"recorder", recordable, {kControl, kHeartbeat}},
        {"launcher",
         {kPolicy, kEpisodeStats, kRadioMap, kControl, kHeartbeat, kFleetLink, kFleetSites},
         {kFleetPlan}},
        {"renderer", {kScenario, kRadioMap, kPolicy, kControl}, {}},
        // Replay writes back whatever the file recorded.
        {"replay", {}, recordable},
    };
  }();
  return roles;
}

const ProcessRole& processRole(const std::string& name) {
  std::vector<std::string> names;
  for (const ProcessRole& role : processRoles()) {
    if (role.name == name) return role;
    names.push_back(role.name);
  }
  throw UsageError("no process role '" + name + "' (roles: " + joinNames(names) + ")");
}

}  // namespace skyroute
