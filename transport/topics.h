// The names processes agree on: the DDS topics of a run (docs/architecture.md,
// "Processes") and the QoS profiles of skyroute_qos.xml. Plain constants, so that what
// only names topics (the process roles, the recorder's selection) needs no DDS header.
#pragma once

namespace skyroute {

// Topic names: the contract between processes (docs/architecture.md).
namespace topic {
inline constexpr const char* kScenario = "skyroute_scenario";
inline constexpr const char* kRadioMap = "skyroute_radio_map";
inline constexpr const char* kAction = "skyroute_action";
inline constexpr const char* kLinkQuery = "skyroute_link_query";
inline constexpr const char* kLinkReport = "skyroute_link_report";
inline constexpr const char* kObservation = "skyroute_observation";
inline constexpr const char* kEpisodeStats = "skyroute_episode_stats";
inline constexpr const char* kPolicy = "skyroute_policy";
inline constexpr const char* kControl = "skyroute_control";
inline constexpr const char* kHeartbeat = "skyroute_heartbeat";  // to the launcher, not recorded
// A fleet flown by processes (idl/skyroute_fleet.idl).
inline constexpr const char* kFleetPlan = "skyroute_fleet_plan";
inline constexpr const char* kFleetState = "skyroute_fleet_state";  // keyed by UAV
inline constexpr const char* kFleetLink = "skyroute_fleet_link";    // keyed by UAV
// A world's states of a sample are out (keyed by world): the states are sent as they change.
inline constexpr const char* kFleetStatesSent = "skyroute_fleet_states_sent";
inline constexpr const char* kFleetSites = "skyroute_fleet_sites";
// Federated training (idl/skyroute_federation.idl): each learner's update of a round, and
// the aggregator's fleet model of it.
inline constexpr const char* kModelUpdate = "skyroute_model_update";
inline constexpr const char* kFleetModel = "skyroute_fleet_model";
// The topics every tick of a lockstep run carries (a single UAV's batches and a fleet's
// samples): the traffic whose protection the governance may lighten (security/).
inline constexpr const char* kPerTick[] = {kAction,     kObservation, kLinkQuery,      kLinkReport,
                                           kFleetState, kFleetLink,   kFleetStatesSent};
// Every topic a recorder can record (all but the heartbeat).
inline constexpr const char* kRecordable[] = {
    kScenario,     kRadioMap,        kAction,      kLinkQuery, kLinkReport, kObservation,
    kEpisodeStats, kPolicy,          kControl,     kFleetPlan, kFleetState, kFleetLink,
    kFleetSites,   kFleetStatesSent, kModelUpdate, kFleetModel};
}  // namespace topic

// QoS profile names in skyroute_qos.xml.
namespace profile {
inline constexpr const char* kLockstep = "lockstep";
inline constexpr const char* kLatched = "latched";
inline constexpr const char* kRecords = "records";
inline constexpr const char* kHeartbeat = "heartbeat";
inline constexpr const char* kFleetLockstep = "fleet_lockstep";  // keyed: one instance per UAV
inline constexpr const char* kFleetRecords = "fleet_records";
inline constexpr const char* kFederation = "federation";  // model_update, fleet_model
}  // namespace profile

}  // namespace skyroute
