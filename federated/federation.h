// Federated training (issue 34): K learners of one algorithm, each flying environments of
// its own with a seed of its own, share what they learned without sharing their flights,
// every `round_episodes` episodes or every `round_steps` steps of each (within episodes).
// Each round every learner publishes its table's update (federated/model_update.h: its
// values of the pairs it took itself that changed since the fleet values it last took up,
// with its visit counts); the aggregator checks each (an update of the wrong shape or
// round, or with a value that is not finite, is counted and dropped, never applied),
// combines the learners' latest tables by its rule (federated/aggregation.h) and publishes
// the fleet's values, which every learner takes up (Learner::adoptValues) wherever some
// learner took the pair, keeping its own elsewhere. DQN shares its online network's
// parameters instead (Learner::sharesNetwork): every parameter weighs as the learner's
// steps so far, so fedavg and visit_weighted are FedAvg's step-weighted mean (McMahan et
// al. 2017) and median / trimmed_mean are coordinate-wise; the learners start from
// learner 0's network, and their parameters travel as floats. A learner flies the
// scenario's mission, or missions of its own in turn (FederationHooks::missions,
// learning.federation.missions: fleet). Here the K learners run on threads and
// the updates pass by hand as bytes, the form the topics carry them in; the learners and
// the aggregator as DDS processes (federated/node/) make the same calls in the same order
// (the aggregator takes a round's updates in learner order), so they give the same bits.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/fleet_spec.h"
#include "common/run_result.h"
#include "federated/aggregation.h"
#include "federated/model_update.h"
#include "sim_world/grid_world.h"

namespace skyroute {

class Learner;

// The learners' seeds: federatedLearnerSeed (common/seeds.h).

// One learner of a federation with its world: flies its episodes, counting how often it
// takes each (state, action) pair, and makes and takes up the updates.
class FederatedLearner {
 public:
  // Learner `id` of the federation seeded `federation_seed`: its own seed is
  // federatedLearnerSeed(federation_seed, id). A network starts as learner 0's (FedAvg's
  // common initial model), so that averaging the learners' parameters means something.
  // With `missions` it flies them in turn, episode e the (e mod size)-th (`world`, any
  // mission's over the map, turned to each); a learner that does not see the destination (a table)
  // refuses missions to another destination than the scenario's (UsageError): its values are of
  // one.
  FederatedLearner(const std::string& algorithm, const Scenario& scenario, GridWorld world,
                   std::uint64_t federation_seed, std::uint32_t id,
                   std::vector<Mission> missions = {});
  ~FederatedLearner();

  // The next `count` episodes (fewer when the scenario's episodes run out).
  void flyEpisodes(int count);
  // The next `count` steps, an episode carried over from one call to the next.
  void flySteps(int count);
  bool done() const;
  int episodesFlown() const { return static_cast<int>(result_.curve.size()); }
  // Its learning curve so far.
  const std::vector<EpisodeRecord>& curve() const { return result_.curve; }
  // Its update for `round`, encoded.
  std::string update(std::uint32_t round);
  // Takes up the fleet's values (an encoded fleet update against the last one).
  void adopt(const std::string& fleet_update);
  // Its greedy route now (on its first mission).
  Rollout greedy() const;
  // Its greedy route on `mission`, one it may never have flown.
  Rollout greedyOn(const Mission& mission) const;
  // Its run as a result: curve, greedy route, state values.
  RunResult result();

  std::uint32_t pairs() const { return static_cast<std::uint32_t>(visits_.size()); }
  bool sharesNetwork() const { return network_; }

 private:
  // Turns its world to the mission of the episode about to begin.
  void beginMission();

  Scenario scenario_;  // its own: a learner may explore by a schedule of its own
  GridWorld world_;
  std::vector<Mission> missions_;
  std::size_t mission_ = 0;  // the one world_ flies
  std::uint64_t seed_;
  std::uint32_t id_;
  std::unique_ptr<Learner> learner_;
  int actions_;
  bool network_;  // it shares a network's parameters, not a table of pairs
  std::vector<std::uint32_t> visits_, sent_visits_;
  std::vector<double> fleet_values_;  // the fleet's values as last taken up
  std::vector<std::uint32_t> fleet_visits_;
  std::uint64_t steps_ = 0;
  RunResult result_;
  bool in_episode_ = false;
  Observation obs_;
  int action_ = -1;
};

// The aggregator: the latest table of every learner heard from, and the fleet's values.
class Aggregator {
 public:
  Aggregator(std::uint32_t pairs, std::unique_ptr<AggregationRule> rule);
  // Takes learner's update for the current round; false when it was dropped (counted,
  // the reason in lastDropReason()).
  bool receive(const std::string& bytes);
  // Combines the tables heard of, publishes the fleet's values for this round (encoded
  // against the last ones) and opens the next round. Empty when nobody was heard of yet.
  std::string publish();
  std::uint32_t round() const { return round_; }
  long long dropped() const { return dropped_; }
  const std::string& lastDropReason() const { return drop_reason_; }
  const std::vector<double>& fleetValues() const { return fleet_; }

 private:
  std::uint32_t pairs_;
  std::unique_ptr<AggregationRule> rule_;
  std::vector<std::uint32_t> heard_;  // learner ids, in the order first heard
  std::vector<LearnerTable> tables_;  // by position in heard_
  std::vector<double> fleet_;
  std::vector<std::uint32_t> visits_;  // the fleet's: every learner's together
  // The entries this round's updates changed, or all of them.
  std::vector<std::uint32_t> changed_;
  bool everything_changed_ = false;
  std::uint32_t round_ = 0;
  long long dropped_ = 0;
  std::string drop_reason_;
};

// What a round did: each learner's greedy route before the exchange (when flown:
// FederationHooks::greedy_every_episodes), the bytes the updates took (and would take as
// whole tables), the updates dropped.
struct FederatedRound {
  std::uint32_t round = 0;
  int episodes = 0;  // each learner's episodes so far
  std::vector<Rollout> greedy;
  Rollout fleet_greedy;  // the fleet's values' greedy route (learner 0's after taking them up)
  long long update_bytes = 0, whole_table_bytes = 0, fleet_bytes = 0;
  long long dropped = 0;
};

// Called after every round; returning true ends the training there.
using RoundObserver = std::function<bool(const FederatedRound&)>;
// May rewrite learner k's encoded update before the aggregator gets it (the robustness
// tests' poisoned learners, federated/poisoning.h).
using UpdateTamper = std::function<void(std::uint32_t learner, std::string& update)>;

// What a caller may add to a federation's training.
struct FederationHooks {
  RoundObserver on_round;
  // > 0: the round's greedy routes (FederatedRound::greedy, fleet_greedy) are flown at
  // the first round end after every this many episodes of learner 0 (K + 1 rollouts).
  int greedy_every_episodes = 0;
  UpdateTamper tamper;
  // One list per learner, or none (then learning.federation.missions's, federationMissions):
  // learner k flies missions[k] in turn, one an episode, its rounds' greedy routes on
  // missions[k][0] (the heterogeneous case). A table's
  // missions share the scenario's destination (its values are of one task); a network,
  // which sees the destination (learner/deep_inputs.h), may fly to any.
  std::vector<std::vector<Mission>> missions;
  // Flown greedily by every learner at the end (FederatedResult::held_out): missions it
  // may never have flown, to measure how it generalises.
  std::vector<Mission> held_out;
};

struct FederatedResult {
  std::vector<RunResult> learners;  // by learner, seeds federatedLearnerSeed(seed, k)
  std::vector<FederatedRound> rounds;
  long long dropped = 0;
  std::vector<std::vector<Rollout>> held_out;  // [learner][mission], with hooks.held_out
};

// The entries of the table `algorithm`'s learners share in `world` (what an aggregator
// of its federation expects of every update). Throws UsageError when it cannot federate.
std::uint32_t federatedPairs(const std::string& algorithm, const Scenario& scenario,
                             const GridWorld& world);

// The learners' missions of learning.federation.missions: none (every learner the
// scenario's), or with `fleet` learner k's the fleet's missions k, k + K, ... (UsageError
// when the fleet has fewer missions than `learners`).
std::vector<std::vector<Mission>> federationMissions(const Scenario& scenario, int learners);

// One round's flight of `learner`: spec.round_steps steps, or spec.round_episodes episodes.
void flyRound(FederatedLearner& learner, const FederationSpec& spec);

// The federation `spec` (a run's: scenario.learning.federation) of `algorithm` seeded
// `seed`. Throws UsageError for a bad spec or a learner that cannot federate its values.
FederatedResult trainFederated(const std::string& algorithm, const Scenario& scenario,
                               const GridWorld& world, std::uint64_t seed,
                               const FederationSpec& spec, const FederationHooks& hooks = {});

}  // namespace skyroute
