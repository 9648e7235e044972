#include "federated/federation.h"

#include <algorithm>
#include <stdexcept>

#include "common/error.h"
#include "common/parallel.h"
#include "common/rng.h"
#include "common/seeds.h"
#include "federated/held_out.h"
#include "learner/algorithms.h"
#include "learner/learner.h"
#include "learner/training.h"
#include "sim_world/rollout.h"

namespace skyroute {

FederatedLearner::FederatedLearner(const std::string& algorithm, const Scenario& scenario,
                                   GridWorld world, std::uint64_t federation_seed, std::uint32_t id,
                                   std::vector<Mission> missions)
    : scenario_(scenario),
      world_(std::move(world)),
      missions_(std::move(missions)),
      seed_(federatedLearnerSeed(federation_seed, static_cast<int>(id))),
      id_(id),
      learner_(makeLearner(algorithm, scenario_, world_, seed_)),
      actions_(world_.actionCount()),
      network_(learner_->sharesNetwork()) {
  const std::vector<double>* values = learner_->sharedValues();
  if (!values || values->empty())
    throw UsageError("learner '" + algorithm + "' cannot federate its values");
  if (!missions_.empty()) {
    const Mission& first = missions_.front();
    try {
      world_.retarget(first.start, first.start.z, first.goal);
    } catch (const std::logic_error&) {
      throw UsageError(
          "learners of missions of their own need a world without mobility legs "
          "(rewards.handover and rewards.rlf are 0): the legs are one take-off's own");
    }
  }
  for (const Mission& m : missions_)
    if (!network_ && (m.goal.x != scenario.goal.x || m.goal.y != scenario.goal.y))
      throw UsageError("learner '" + algorithm + "' does not see the destination: mission " + m.id +
                       " must fly to the scenario's");
  const std::size_t pairs = values->size();
  visits_.assign(pairs, 0);
  result_.algorithm = algorithm;
  result_.seed = seed_;
  if (network_ && id > 0) {
    // Learner 0's initial network (federatedLearnerSeed(seed, 0) is the seed itself).
    const std::vector<double> common =
        *makeLearner(algorithm, scenario_, world_, federation_seed)->sharedValues();
    std::vector<std::uint32_t> all(common.size());
    for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
    learner_->adoptValues(all, common);
  }
}

FederatedLearner::~FederatedLearner() = default;

bool FederatedLearner::done() const {
  return episodesFlown() >= scenario_.learning.episodes;
}

void FederatedLearner::flyEpisodes(int count) {
  const StateEncoder encoder(scenario_.learning.state, world_.stateCount(), actions_);
  const auto count_visit = [&](const Observation& o, int action) {
    if (!network_) ++visits_[static_cast<std::size_t>(encoder.encode(o) * actions_ + action)];
    ++steps_;
  };
  for (int i = 0; i < count && !done(); ++i) {
    beginMission();
    result_.curve.push_back(flyEpisode(*learner_, world_, seed_, episodesFlown(), count_visit));
  }
}

void FederatedLearner::beginMission() {
  if (missions_.empty()) return;
  const std::size_t next = static_cast<std::size_t>(episodesFlown()) % missions_.size();
  if (next == mission_) return;
  const Mission& m = missions_[next];
  world_.retarget(m.start, m.start.z, m.goal);
  mission_ = next;
}

void FederatedLearner::flySteps(int count) {
  const StateEncoder encoder(scenario_.learning.state, world_.stateCount(), actions_);
  for (int taken = 0; taken < count && !done(); ++taken) {
    if (!in_episode_) {
      beginMission();
      obs_ = world_.reset(seed_);
      action_ = learner_->beginEpisode(0, episodesFlown(), obs_);
      in_episode_ = true;
    }
    if (!network_) ++visits_[static_cast<std::size_t>(encoder.encode(obs_) * actions_ + action_)];
    ++steps_;
    const StepResult step = world_.step(action_);
    obs_ = step.observation;
    action_ = learner_->observe(0, step.reward, step.observation, step.terminated, step.truncated);
    if (action_ < 0) {
      result_.curve.push_back(
          episodeRecord(episodesFlown(), world_.stats(), learner_->explorationRate(0)));
      in_episode_ = false;
    }
  }
}

std::string FederatedLearner::update(std::uint32_t round) {
  const std::vector<double>& own = *learner_->sharedValues();
  // A network's every parameter is its flights' (each weighs as its steps so far), and
  // changes every round: all of them, as the floats they are (model_update.h's kind 2).
  if (network_) {
    std::fill(visits_.begin(), visits_.end(),
              static_cast<std::uint32_t>(std::min<std::uint64_t>(steps_, 0xffffffffu)));
    ModelUpdate whole{id_, round, steps_, pairs(), false, {}, own, visits_};
    whole.network = true;
    return encodeUpdate(whole);
  }
  if (fleet_values_.empty()) {
    sent_visits_ = visits_;
    return encodeUpdate(updateOf(id_, round, steps_, own, visits_, {}, {}));
  }
  // What it learned from its own flights: the pairs it took, where they differ from what
  // the aggregator holds (the fleet's values, and the visits it sent last).
  ModelUpdate u{id_, round, steps_, pairs(), true, {}, {}, {}};
  for (std::size_t i = 0; i < own.size(); ++i) {
    if (visits_[i] == 0 || (own[i] == fleet_values_[i] && visits_[i] == sent_visits_[i])) continue;
    u.index.push_back(static_cast<std::uint32_t>(i));
    u.values.push_back(own[i]);
    u.visits.push_back(visits_[i]);
    sent_visits_[i] = visits_[i];
  }
  return encodeUpdate(u);
}

void FederatedLearner::adopt(const std::string& fleet_update) {
  const ModelUpdate fleet = decodeUpdate(fleet_update, pairs());
  applyUpdate(fleet, fleet_values_, fleet_visits_);
  // The fleet's values where some learner took the pair; its own where none did (the
  // fleet knows nothing there).
  std::vector<std::uint32_t> entries;
  std::vector<double> values;
  for (std::size_t k = 0; k < fleet.values.size(); ++k) {
    const std::uint32_t i = fleet.changed_only ? fleet.index[k] : static_cast<std::uint32_t>(k);
    if (fleet_visits_[i] == 0) continue;
    entries.push_back(i);
    values.push_back(fleet_values_[i]);
  }
  learner_->adoptValues(entries, values);
}

Rollout FederatedLearner::greedy() const {
  if (!missions_.empty()) return greedyOn(missions_.front());
  GridWorld probe = world_;  // an episode may be in flight in world_
  return rollout(
      probe, [&](const Observation& o) { return learner_->greedyAction(o); }, seed_);
}

Rollout FederatedLearner::greedyOn(const Mission& mission) const {
  GridWorld probe = world_.forMission(mission.start, mission.start.z, mission.goal);
  return rollout(
      probe, [&](const Observation& o) { return learner_->greedyAction(o); }, seed_);
}

RunResult FederatedLearner::result() {
  if (!missions_.empty()) {
    const Mission& first = missions_.front();
    world_.retarget(first.start, first.start.z, first.goal);
    mission_ = 0;
  }
  finishRun(result_, *learner_, world_);
  return result_;
}

Aggregator::Aggregator(std::uint32_t pairs, std::unique_ptr<AggregationRule> rule)
    : pairs_(pairs), rule_(std::move(rule)) {}

bool Aggregator::receive(const std::string& bytes) {
  try {
    const ModelUpdate u = decodeUpdate(bytes, pairs_);
    if (u.round != round_) {
      throw std::invalid_argument("an update of round " + std::to_string(u.round) + " in round " +
                                  std::to_string(round_));
    }
    const auto at = static_cast<std::size_t>(std::find(heard_.begin(), heard_.end(), u.learner) -
                                             heard_.begin());
    if (at == heard_.size() && u.changed_only)
      throw std::invalid_argument("changed entries from a learner not heard of before");
    if (at == heard_.size()) {
      heard_.push_back(u.learner);
      tables_.emplace_back();
    }
    LearnerTable& table = tables_[at];
    applyUpdate(u, table.values, table.visits);
    table.steps = u.steps;
    table.network = u.network;
    if (u.changed_only)
      changed_.insert(changed_.end(), u.index.begin(), u.index.end());
    else
      everything_changed_ = true;
    return true;
  } catch (const std::invalid_argument& e) {
    ++dropped_;
    drop_reason_ = e.what();
    return false;
  }
}

std::string Aggregator::publish() {
  if (tables_.empty()) return {};
  std::vector<const LearnerTable*> tables;
  for (const LearnerTable& t : tables_) tables.push_back(&t);
  ModelUpdate fleet{kFleet, round_, 0, pairs_, !everything_changed_ && !fleet_.empty(), {}, {}, {}};
  if (!fleet.changed_only) {
    fleet_ = rule_->combineAll(tables);
    visits_.assign(pairs_, 0);
    for (const LearnerTable& t : tables_)
      for (std::size_t i = 0; i < visits_.size(); ++i) visits_[i] += t.visits[i];
    // Networks' parameters are floats, and each learner rounds the fleet's to floats as it
    // takes them up: rounded here instead, they travel as floats (kind 2), the same bits.
    fleet.network = std::all_of(tables_.begin(), tables_.end(),
                                [](const LearnerTable& t) { return t.network; });
    if (fleet.network)
      for (double& v : fleet_) v = static_cast<double>(static_cast<float>(v));
    fleet.values = fleet_;
    fleet.visits = visits_;
  } else {
    // Only what some update changed: everywhere else every table holds the fleet's value
    // already, and any rule gives it back.
    std::sort(changed_.begin(), changed_.end());
    changed_.erase(std::unique(changed_.begin(), changed_.end()), changed_.end());
    for (std::uint32_t i : changed_) {
      const double value = rule_->combine(tables, i);
      std::uint32_t visits = 0;
      for (const LearnerTable& t : tables_) visits += t.visits[i];
      if (value == fleet_[i] && visits == visits_[i]) continue;
      fleet_[i] = value;
      visits_[i] = visits;
      fleet.index.push_back(i);
      fleet.values.push_back(value);
      fleet.visits.push_back(visits);
    }
  }
  // Every learner takes the fleet's values up: its next update is against them.
  if (fleet.changed_only) {
    for (LearnerTable& t : tables_)
      for (std::uint32_t i : changed_) t.values[i] = fleet_[i];
  } else {
    for (LearnerTable& t : tables_) t.values = fleet_;
  }
  changed_.clear();
  everything_changed_ = false;
  ++round_;
  return encodeUpdate(fleet);
}

std::uint32_t federatedPairs(const std::string& algorithm, const Scenario& scenario,
                             const GridWorld& world) {
  return FederatedLearner(algorithm, scenario, world, 0, 0).pairs();
}

std::vector<std::vector<Mission>> federationMissions(const Scenario& scenario, int learners) {
  if (scenario.learning.federation.missions != FederationMissions::kFromFleet) return {};
  const std::vector<Mission>& fleet = scenario.fleet.missions;
  if (fleet.size() < static_cast<std::size_t>(learners))
    throw UsageError("learning.federation.missions: fleet has " + std::to_string(fleet.size()) +
                     " missions for " + std::to_string(learners) + " learners");
  return dealMissions(fleet, learners);
}

void flyRound(FederatedLearner& learner, const FederationSpec& spec) {
  if (spec.round_steps > 0)
    learner.flySteps(spec.round_steps);
  else
    learner.flyEpisodes(spec.round_episodes);
}

FederatedResult trainFederated(const std::string& algorithm, const Scenario& scenario,
                               const GridWorld& world, std::uint64_t seed,
                               const FederationSpec& spec, const FederationHooks& hooks) {
  if (spec.learners < 1) throw UsageError("a federation needs at least one learner");
  const std::vector<std::vector<Mission>> missions =
      hooks.missions.empty() ? federationMissions(scenario, spec.learners) : hooks.missions;
  if (!missions.empty() && missions.size() != static_cast<std::size_t>(spec.learners))
    throw UsageError("a list of missions per learner, or none");
  for (const std::vector<Mission>& own : missions)
    if (own.empty()) throw UsageError("a learner's list of missions is empty");
  if (spec.round_episodes < 1) throw UsageError("federation.round_episodes must be at least 1");
  std::vector<std::unique_ptr<FederatedLearner>> learners;
  for (int k = 0; k < spec.learners; ++k) {
    const auto id = static_cast<std::uint32_t>(k);
    learners.push_back(std::make_unique<FederatedLearner>(
        algorithm, scenario, world, seed, id,
        missions.empty() ? std::vector<Mission>{} : missions[id]));
  }
  Aggregator aggregator(learners.front()->pairs(), makeAggregationRule(spec.rule, spec.trim));
  FederatedResult out;
  bool stop = false;
  int next_greedy = 0;
  const auto all_done = [&] {
    return std::all_of(learners.begin(), learners.end(), [](const auto& l) { return l->done(); });
  };
  // Rounds of steps end the learners' episodes at different times: until every one is done.
  while (!stop && !all_done()) {
    parallelBlocks(
        spec.learners,
        [&](int begin, int end) {
          for (int k = begin; k < end; ++k) flyRound(*learners[static_cast<std::size_t>(k)], spec);
        },
        1);
    FederatedRound round;
    round.round = aggregator.round();
    round.episodes = learners.front()->episodesFlown();
    const bool greedy = hooks.greedy_every_episodes > 0 && round.episodes >= next_greedy;
    if (greedy) next_greedy = round.episodes + hooks.greedy_every_episodes;
    for (auto& learner : learners) {
      if (greedy) round.greedy.push_back(learner->greedy());
      std::string update = learner->update(aggregator.round());
      if (hooks.tamper)
        hooks.tamper(static_cast<std::uint32_t>(&learner - learners.data()), update);
      round.update_bytes += static_cast<long long>(update.size());
      aggregator.receive(update);
    }
    round.whole_table_bytes = static_cast<long long>(
        learners.size() *
        wholeTableBytes(learners.front()->pairs(), learners.front()->sharesNetwork()));
    const std::string fleet = aggregator.publish();
    round.fleet_bytes = static_cast<long long>(fleet.size());
    round.dropped = aggregator.dropped();
    if (!fleet.empty())
      for (auto& learner : learners) learner->adopt(fleet);
    if (greedy) round.fleet_greedy = learners.front()->greedy();
    stop = hooks.on_round && hooks.on_round(round);
    out.rounds.push_back(std::move(round));
  }
  for (auto& learner : learners) {
    out.learners.push_back(learner->result());
    std::vector<Rollout>& flown = out.held_out.emplace_back();
    for (const Mission& m : hooks.held_out) flown.push_back(learner->greedyOn(m));
  }
  if (hooks.held_out.empty()) out.held_out.clear();
  out.dropped = aggregator.dropped();
  return out;
}

}  // namespace skyroute
