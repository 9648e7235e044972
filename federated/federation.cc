#include "federated/federation.h"

#include <algorithm>
#include <stdexcept>

#include "common/error.h"
#include "common/parallel.h"
#include "common/rng.h"
#include "common/seeds.h"
#include "learner/algorithms.h"
#include "learner/learner.h"
#include "learner/training.h"
#include "sim_world/rollout.h"

namespace skyroute {

FederatedLearner::FederatedLearner(const std::string& algorithm, const Scenario& scenario,
                                   GridWorld world, std::uint64_t seed, std::uint32_t id)
    : scenario_(scenario),
      world_(std::move(world)),
      seed_(seed),
      id_(id),
      learner_(makeLearner(algorithm, scenario_, world_, seed)),
      actions_(world_.actionCount()) {
  const std::size_t pairs = learner_->sharedValues().size();
  if (pairs == 0) throw UsageError("learner '" + algorithm + "' cannot federate its values");
  visits_.assign(pairs, 0);
  result_.algorithm = algorithm;
  result_.seed = seed;
}

FederatedLearner::~FederatedLearner() = default;

bool FederatedLearner::done() const {
  return episodesFlown() >= scenario_.learning.episodes;
}

void FederatedLearner::flyEpisodes(int count) {
  const StateEncoder encoder(scenario_.learning.state, world_.stateCount(), actions_);
  const auto count_visit = [&](const Observation& o, int action) {
    ++visits_[static_cast<std::size_t>(encoder.encode(o) * actions_ + action)];
    ++steps_;
  };
  for (int i = 0; i < count && !done(); ++i)
    result_.curve.push_back(flyEpisode(*learner_, world_, seed_, episodesFlown(), count_visit));
}

std::string FederatedLearner::update(std::uint32_t round) {
  // What it learned from its own flights: the pairs it took. The others it holds as the
  // fleet gave them (or as it started, before the first exchange).
  std::vector<double> shared = learner_->sharedValues();
  if (!fleet_values_.empty()) {
    for (std::size_t i = 0; i < shared.size(); ++i)
      if (visits_[i] == 0) shared[i] = fleet_values_[i];
  }
  const std::string bytes =
      encodeUpdate(updateOf(id_, round, steps_, shared, visits_, fleet_values_, sent_visits_));
  sent_visits_ = visits_;
  return bytes;
}

void FederatedLearner::adopt(const std::string& fleet_update) {
  const ModelUpdate fleet = decodeUpdate(fleet_update, pairs());
  applyUpdate(fleet, fleet_values_, fleet_visits_);
  // The fleet's values where some learner took the pair; its own where none did (the
  // fleet knows nothing there).
  std::vector<double> values = learner_->sharedValues();
  for (std::size_t i = 0; i < values.size(); ++i)
    if (fleet_visits_[i] > 0) values[i] = fleet_values_[i];
  learner_->adoptValues(values);
}

Rollout FederatedLearner::greedy() {
  return rollout(
      world_, [&](const Observation& o) { return learner_->greedyAction(o); }, seed_);
}

RunResult FederatedLearner::result() {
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
  const std::vector<double> previous = fleet_;
  const std::vector<std::uint32_t> previous_visits = visits_;
  fleet_ = rule_->combine(tables);
  // The fleet's visits: every learner's together.
  visits_.assign(pairs_, 0);
  for (const LearnerTable& t : tables_)
    for (std::size_t i = 0; i < visits_.size(); ++i) visits_[i] += t.visits[i];
  const std::string bytes =
      encodeUpdate(updateOf(kFleet, round_, 0, fleet_, visits_, previous, previous_visits));
  // Every learner takes the fleet's values up: its next update is against them.
  for (LearnerTable& t : tables_) t.values = fleet_;
  ++round_;
  return bytes;
}

FederatedResult trainFederated(const std::string& algorithm, const Scenario& scenario,
                               const GridWorld& world, std::uint64_t seed,
                               const FederationSpec& spec, const RoundObserver& on_round,
                               const UpdateTamper& tamper, const std::vector<Cell>& takeoffs) {
  if (spec.learners < 1) throw UsageError("a federation needs at least one learner");
  if (!takeoffs.empty() && takeoffs.size() != static_cast<std::size_t>(spec.learners))
    throw UsageError("a take-off per learner, or none");
  if (spec.round_episodes < 1) throw UsageError("federation.round_episodes must be at least 1");
  std::vector<std::unique_ptr<FederatedLearner>> learners;
  for (int k = 0; k < spec.learners; ++k) {
    const std::uint64_t learner_seed = federatedLearnerSeed(seed, k);
    const auto id = static_cast<std::uint32_t>(k);
    learners.push_back(
        takeoffs.empty()
            ? std::make_unique<FederatedLearner>(algorithm, scenario, world, learner_seed, id)
            : std::make_unique<FederatedLearner>(
                  algorithm, scenario,
                  world.forMission(takeoffs[id], scenario.start_layer, scenario.goal), learner_seed,
                  id));
  }
  Aggregator aggregator(learners.front()->pairs(), makeAggregationRule(spec.rule, spec.trim));
  FederatedResult out;
  bool stop = false;
  while (!stop && !learners.front()->done()) {
    parallelBlocks(
        spec.learners,
        [&](int begin, int end) {
          for (int k = begin; k < end; ++k)
            learners[static_cast<std::size_t>(k)]->flyEpisodes(spec.round_episodes);
        },
        1);
    FederatedRound round;
    round.round = aggregator.round();
    round.episodes = learners.front()->episodesFlown();
    for (auto& learner : learners) {
      round.greedy.push_back(learner->greedy());
      std::string update = learner->update(aggregator.round());
      if (tamper) tamper(static_cast<std::uint32_t>(&learner - learners.data()), update);
      round.update_bytes += static_cast<long long>(update.size());
      aggregator.receive(update);
    }
    round.whole_table_bytes =
        static_cast<long long>(learners.size() * wholeTableBytes(learners.front()->pairs()));
    const std::string fleet = aggregator.publish();
    round.fleet_bytes = static_cast<long long>(fleet.size());
    round.dropped = aggregator.dropped();
    if (!fleet.empty())
      for (auto& learner : learners) learner->adopt(fleet);
    round.fleet_greedy = learners.front()->greedy();
    stop = on_round && on_round(round);
    out.rounds.push_back(std::move(round));
  }
  for (auto& learner : learners) out.learners.push_back(learner->result());
  out.dropped = aggregator.dropped();
  return out;
}

}  // namespace skyroute
