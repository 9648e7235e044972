// The scenario: everything one experiment needs, read from one YAML file. The defaults
// are the paper's (reward Table I, 250 m cells, the 500 m / 85 m reliable-coverage
// constraint of its reference [14]). See docs/scenario.md for every key.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/actions.h"
#include "common/error.h"
#include "common/fleet_spec.h"
#include "common/geo.h"
#include "common/geometry.h"
#include "common/mobility_spec.h"
#include "common/named.h"

namespace skyroute {

class ConfigNode;

struct Site {
  std::string name;
  Point position;                  // metres on the map
  double antenna_height_m = 30.0;  // above ground
  double tx_power_dbm = 46.0;      // reference-signal power budget of the site
  double frequency_mhz = 1800.0;   // carrier
  std::vector<int> pcis;           // LTE / NR physical cell ids of its cells (measurements)
};

// The paper's Table I. Move costs are per cell of length, so a diagonal move costs
// sqrt(2) times a straight one; the goal reward replaces the move cost of the last move.
struct RewardTable {
  double goal = 10.0;           // the move that reaches the destination
  double move = -1.0;           // a move to a valid cell outside the reliable zone
  double invalid = -10.0;       // a move off the grid or into a no-fly cell; the UAV stays
  double reliable_move = -0.3;  // a move to a valid cell inside the reliable zone
  // Per metre of height changed by a climb / a descent between altitude layers (not in
  // the paper, which flies at one altitude). Defaults: a metre of descent costs what a
  // metre flown level costs at the paper's `move` over its 250 m cells (-1 / 250), a
  // metre climbed two and a half times that, as climbing needs more power.
  double climb_per_m = -0.01;
  double descend_per_m = -0.004;
  // Reward per kJ of propulsion energy a move takes (sim_world/flight_energy.h), added to
  // every flown move, the last one too; <= 0. Off (0) in the paper.
  double energy_per_kj = 0.0;
  // Reward per expected second in outage (the form SNARM uses, -1 - w P_out per step):
  // a move adds outage_per_s x P_out of its destination cell's centre x the move's
  // flight time; <= 0. Off (0) in the paper. P_out: cellular_channel/outage_probability.h.
  double outage_per_s = 0.0;
  // Reward per completed handover and per link failure (a radio link failure or a
  // handover failure, both of which lose the C2 link until re-establishment) of the UE
  // state machine (channel.mobility) over a move; <= 0. Off (0) in the paper. The world
  // and the exact optimum then run on (cell, serving cell): common/mobility_legs.h.
  double handover = 0.0;
  double rlf = 0.0;
  bool paysMobility() const { return handover != 0.0 || rlf != 0.0; }
};

// A point is in the reliable zone when some site is within max_distance_m horizontally,
// the UAV flies at most max_altitude_m high, and that site's RSRP / RSRQ meet the
// optional thresholds (the paper's constraint from its reference [14]).
struct ReliableZoneSpec {
  double max_distance_m = 500.0;
  double max_altitude_m = 85.0;
  std::optional<double> min_rsrp_dbm;
  std::optional<double> min_rsrq_db;
};

// How SINR is formed from the links of all sites: every other site interferes with
// `load` times its received reference-signal power (the fraction of its resource
// elements in use), over thermal noise in one resource element of `subcarrier_khz`
// with the UAV receiver's `noise_figure_db`.
struct InterferenceSpec {
  double load = 0.5;             // 0..1
  double noise_figure_db = 9.0;  // UE receiver
  double subcarrier_khz = 15.0;  // LTE numerology
  // Unset: every site's power is summed. Set: sites this close are summed exactly and
  // farther ones in aggregate, with a stated bound on the error (site_search.h).
  std::optional<double> exact_within_m;

  // Thermal noise power in one resource element: -174 dBm/Hz + 10 log10(B) + NF.
  double noisePerResourceElementDbm() const;
};

// Small-scale fading of the serving link for the expected outage probability
// (cellular_channel/outage_probability.h): Rician with factor K in line of sight,
// Rayleigh without, weighted by the model's LoS probability. The radio map and the
// rewards stay deterministic; only the expected outage sees it. The default K is
// TR 38.901's mean UMa / UMi LoS K-factor (Table 7.5-6).
struct FadingSpec {
  double rician_k_db = 9.0;
};

struct ChannelSpec {
  std::string model = "empirical";
  SourceLocation model_location;  // where `channel.model` was given, for messages
  int neighbours = 3;             // nearest sites reported in an observation
  ReliableZoneSpec reliable_zone;
  InterferenceSpec interference;
  std::optional<FadingSpec> fading;  // channel.fading: off unless given
  MobilitySpec mobility;             // channel.mobility: handovers and link failures
  // The model's own parameters (`channel.parameters`), read by the model's factory so
  // that errors still name file, line and key. Null when absent.
  std::shared_ptr<const ConfigNode> parameters;
};

enum class EpsilonSchedule { kConstant, kLinear, kExponential };
inline constexpr Named<EpsilonSchedule> kEpsilonScheduleNames[] = {
    {"constant", EpsilonSchedule::kConstant},
    {"linear", EpsilonSchedule::kLinear},
    {"exponential", EpsilonSchedule::kExponential}};

// Epsilon for episode k: constant = start; linear goes from start to end over
// decay_episodes; exponential multiplies by a constant factor so it reaches end after
// decay_episodes. After decay_episodes it stays at end.
struct EpsilonSpec {
  double start = 1.0;
  double end = 0.01;
  EpsilonSchedule schedule = EpsilonSchedule::kExponential;
  int decay_episodes = 1000;
};

enum class StateEncoding { kCell, kCellHeading };
inline constexpr Named<StateEncoding> kStateEncodingNames[] = {
    {"cell", StateEncoding::kCell}, {"cell_heading", StateEncoding::kCellHeading}};

// What a model-based learner's model says of a move it has not tried
// (learner/predicted_model.h): nothing, or a prediction from its radio estimate.
enum class ModelKind { kTried, kPredicted };
inline constexpr Named<ModelKind> kModelKindNames[] = {{"tried", ModelKind::kTried},
                                                       {"predicted", ModelKind::kPredicted}};

// Potential-based reward shaping (learner/shaping.h); off in the paper.
enum class Shaping { kNone, kDistance };
inline constexpr Named<Shaping> kShapingNames[] = {{"none", Shaping::kNone},
                                                   {"distance", Shaping::kDistance}};

// How a federation combines its learners' tables (federated/aggregation.h).
enum class AggregationKind { kFedAvg, kVisitWeighted, kTrimmedMean, kMedian, kMinimum };
inline constexpr Named<AggregationKind> kAggregationNames[] = {
    {"fedavg", AggregationKind::kFedAvg},
    {"visit_weighted", AggregationKind::kVisitWeighted},
    {"trimmed_mean", AggregationKind::kTrimmedMean},
    {"median", AggregationKind::kMedian},
    {"minimum", AggregationKind::kMinimum}};

// learning.federation (federated/federation.h): K learners of each algorithm and seed,
// exchanging their tables every round_episodes episodes, or with round_steps > 0 every
// round_steps steps of each (within its episodes); one learner is no federation.
// `missions`: every learner flies the scenario's mission, or with `fleet` learner k flies
// the fleet's missions k, k + K, k + 2K, ... in turn, one an episode.
enum class FederationMissions { kScenario, kFromFleet };
inline constexpr Named<FederationMissions> kFederationMissionNames[] = {
    {"scenario", FederationMissions::kScenario}, {"fleet", FederationMissions::kFromFleet}};
struct FederationSpec {
  int learners = 1;
  int round_episodes = 10;
  int round_steps = 0;
  AggregationKind rule = AggregationKind::kVisitWeighted;
  double trim = 0.2;  // trimmed_mean's share cut from each end
  FederationMissions missions = FederationMissions::kScenario;
};

// What a path over the battery's usable energy is: flagged in the tables, or counted as
// not reaching the destination.
enum class OverBattery { kFlag, kFail };
inline constexpr Named<OverBattery> kOverBatteryNames[] = {{"flag", OverBattery::kFlag},
                                                           {"fail", OverBattery::kFail}};

// The UAV's airframe for the rotary-wing propulsion model (sim_world/propulsion.h):
// the `vehicle:` block. Defaults are Zeng, Xu & Zhang (IEEE TWC 18(4), 2019), Table I.
struct VehicleSpec {
  double weight_n = 20.0;                   // W, aircraft weight
  double air_density = 1.225;               // rho, kg/m^3
  double rotor_radius_m = 0.4;              // R
  double rotor_disc_area_m2 = 0.503;        // A
  double blade_angular_velocity = 300;      // Omega, rad/s
  double rotor_solidity = 0.05;             // s
  double fuselage_drag_ratio = 0.6;         // d0 = S_FP / (s A), S_FP = 0.0151 m^2
  double induced_power_correction = 0.1;    // k
  double profile_drag_coefficient = 0.012;  // delta
  // How a path is flown (sim_world/flight_energy.h): the UAV stops at every turn and
  // climb, hovers `turn_hover_s` there, and climbs and descends vertically at the given
  // rates (PX4's MPC_Z_V_AUTO_UP / _DN defaults).
  double turn_hover_s = 0.0;
  double climb_mps = 3.0;
  double descent_mps = 1.5;
  // The battery's energy, when given: a path needing more than (1 - battery_reserve) of
  // it is over the battery.
  std::optional<double> battery_wh;
  double battery_reserve = 0.2;
  OverBattery over_battery = OverBattery::kFlag;
};

// When the UAV's command-and-control link is out (cellular_channel/link_profile.h): the
// serving site's SINR below sinr_db, or, when rsrp_dbm is given, its RSRP below that.
// Links are sampled at most sample_m apart along the path, and each change between in
// and out is located between its two samples to a millimetre.
struct OutageSpec {
  double sinr_db = 0.0;
  std::optional<double> rsrp_dbm;
  double sample_m = 10.0;
};

// How paths are measured (`metrics:`).
struct MetricsSpec {
  OutageSpec outage;
};

struct LearningSpec {
  double alpha = 0.1;   // step size of eq. 1 and 2
  double gamma = 1.0;   // discount factor
  double lambda = 0.9;  // trace decay of Q(lambda) and SARSA(lambda)
  // Model-based learners (learner/model_based_learner.h): backups from the learned
  // model after every real step, and the smallest priority prioritised sweeping queues.
  int planning_steps = 10;
  double priority_threshold = 1e-4;
  Shaping shaping = Shaping::kNone;
  ModelKind model = ModelKind::kTried;
  int episodes = 2000;
  double q_init = 0.0;
  StateEncoding state = StateEncoding::kCell;
  EpsilonSpec epsilon;
  FederationSpec federation;
  // learning.deep, as written: the deep learners' module reads it (deep_learner/deep_spec.h),
  // as a channel model reads channel.parameters; null when not given.
  std::shared_ptr<const ConfigNode> deep;
};

// The most altitude layers a scenario may give (flight.altitudes_m).
inline constexpr int kMaxLayers = 64;

struct Scenario {
  std::string name;
  std::string description;
  std::string source_file;  // as given on the command line
  Grid grid;
  std::optional<GeoPoint> geo_origin;  // area.origin: the south-west corner on the earth
  double altitude_m = 80.0;            // of the take-off layer: what one-altitude code reads
  // The altitude layers, ascending (flight.altitudes_m); one entry, altitude_m, unless
  // given. The UAV takes off in layer start_layer and arrives over the goal in any.
  std::vector<double> altitudes_m = {80.0};
  int start_layer = 0;
  double speed_mps = 15.0;
  std::vector<Site> sites;
  Cell start;
  Cell goal;
  std::vector<Cell> no_fly;
  ActionSet actions = ActionSet::kStandard;
  RewardTable rewards;
  VehicleSpec vehicle;
  MetricsSpec metrics;
  int max_steps = 1000;
  ChannelSpec channel;
  LearningSpec learning;
  std::vector<std::uint64_t> seeds = {1};
  // Episodes of one learner run side by side in lockstep, sharing its Q-table; 1 is the
  // paper's single UAV.
  int parallel_envs = 1;
  // Many UAVs over this map (common/fleet_spec.h); empty for the paper's one.
  FleetSpec fleet;
  // What the loader decided that the user should see: places snapped to cells, the
  // sites a tower list gave.
  std::vector<std::string> placement_notes;
};

// The map's projection (common/geo.h). Throws InputError when the scenario has no
// area.origin, naming what needed it.
MapProjection mapProjection(const Scenario& scenario, const std::string& needed_by);

// Reads and validates a scenario. Throws ConfigError naming file, line, column and key.
// A scenario file is text a person or a script wrote (the paper's is 3 kB; no-fly
// rectangles cover any area in a line). More than 4 MB is a mistake, or /dev/zero, and
// is refused before it is read: yaml-cpp needs about 130 bytes per byte of YAML.
inline constexpr std::uintmax_t kMaxScenarioBytes = 4'000'000;

Scenario loadScenario(const std::string& path);
// The same with `overrides` applied first: each a dotted key into the file's maps and a
// YAML value ("rewards.reliable_move", "-0.5"); a key the file lacks is added. A bad
// value or key is a UsageError naming the overrides (`skyroute sweep --set`).
Scenario loadScenarioWith(const std::string& path,
                          const std::vector<std::pair<std::string, std::string>>& overrides);
// The same for YAML text; `source_name` is used in messages.
Scenario parseScenario(const std::string& yaml_text, const std::string& source_name);

const char* epsilonScheduleName(EpsilonSchedule schedule);
const char* stateEncodingName(StateEncoding encoding);

}  // namespace skyroute
