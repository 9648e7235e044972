#include "learner/algorithms.h"

#include <map>
#include <mutex>
#include <optional>

#include "common/error.h"
#include "learner/deep_module.h"
#include "learner/model_based_learner.h"
#include "learner/td_learner.h"

namespace skyroute {
namespace {

using LearnerFactory = std::unique_ptr<Learner> (*)(const LearnerSetup&);

struct TabularFactory {
  const char* name;  // a row of common/algorithm_table.h
  LearnerFactory make;
  // What a run holds beyond its Q-table (a learned model); nullptr for none.
  std::uint64_t (*model_bytes)(std::uint64_t states, int actions) = nullptr;
};

StateEncoder encoderFor(const LearnerSetup& s) {
  return StateEncoder(s.scenario.learning.state, s.world.stateCount(), s.world.actionCount());
}

template <TdTarget target>
std::unique_ptr<Learner> makeTd(const LearnerSetup& s) {
  return std::make_unique<TdLearner>(target, s.scenario.learning, encoderFor(s),
                                     s.world.actionCount(), s.seed, s.envs,
                                     ShapingPotential(s.scenario));
}

template <Planning planning>
std::unique_ptr<Learner> makeModelBased(const LearnerSetup& s) {
  std::optional<PredictedModel> predicted;
  if (s.scenario.learning.model == ModelKind::kPredicted) predicted.emplace(s.scenario);
  return std::make_unique<ModelBasedLearner>(planning, s.scenario.learning, encoderFor(s),
                                             s.world.actionCount(), s.seed, s.envs,
                                             ShapingPotential(s.scenario), std::move(predicted));
}

const TabularFactory* tabularFactory(const std::string& name) {
  static const TabularFactory factories[] = {
      {"qlearning", makeTd<TdTarget::kQLearning>},
      {"sarsa", makeTd<TdTarget::kSarsa>},
      {"expected_sarsa", makeTd<TdTarget::kExpectedSarsa>},
      {"qlambda", makeTd<TdTarget::kWatkinsQLambda>},
      {"sarsa_lambda", makeTd<TdTarget::kSarsaLambda>},
      {"dyna_q", makeModelBased<Planning::kDynaQ>, ModelBasedLearner::bytesFor<Planning::kDynaQ>},
      {"prioritized_sweeping", makeModelBased<Planning::kPrioritizedSweeping>,
       ModelBasedLearner::bytesFor<Planning::kPrioritizedSweeping>},
  };
  for (const TabularFactory& f : factories)
    if (name == f.name) return &f;
  return nullptr;
}

AlgorithmKind kindOf(const std::string& name) {
  const AlgorithmRow* row = findAlgorithm(name);
  return row ? row->kind : AlgorithmKind::kPlanner;
}

std::string neededBy(const std::string& name) {
  return "--algo " + name;
}

// The learners registered at run time, by name.
struct Registered {
  std::mutex mutex;
  std::map<std::string, LearnerMaker> makers;
};
Registered& registered() {
  static Registered r;
  return r;
}

std::optional<LearnerMaker> registeredMaker(const std::string& name) {
  Registered& r = registered();
  const std::lock_guard<std::mutex> lock(r.mutex);
  const auto it = r.makers.find(name);
  if (it == r.makers.end()) return std::nullopt;
  return it->second;
}

}  // namespace

std::unique_ptr<Learner> makeLearner(const std::string& name, const Scenario& scenario,
                                     const GridWorld& world, std::uint64_t seed, int envs) {
  const LearnerSetup setup{scenario, world, seed, envs};
  if (const std::optional<LearnerMaker> make = registeredMaker(name)) return (*make)(setup);
  if (kindOf(name) == AlgorithmKind::kDeep) {
    if (std::unique_ptr<Learner> learner = deepModule(neededBy(name)).make(name, setup))
      return learner;
  } else if (const TabularFactory* f = tabularFactory(name)) {
    return f->make(setup);
  }
  throw UsageError("unknown learner '" + name + "'");
}

std::uint64_t learnerModelBytes(const std::string& name, const Scenario& scenario,
                                std::uint64_t states, int world_states, int actions) {
  if (kindOf(name) == AlgorithmKind::kDeep)
    return deepModule(neededBy(name)).planned_bytes(name, scenario, world_states, actions);
  const TabularFactory* f = tabularFactory(name);
  return f && f->model_bytes ? f->model_bytes(states, actions) : 0;
}

void registerLearner(const std::string& name, LearnerMaker make) {
  if (findAlgorithm(name))
    throw UsageError("learner '" + name + "': a name of skyroute's own algorithms");
  if (!isResultKey(name))
    throw UsageError("learner '" + name + "': a name is a-z, 0-9 and _, from a letter");
  Registered& r = registered();
  const std::lock_guard<std::mutex> lock(r.mutex);
  r.makers[name] = std::move(make);
}

void clearRegisteredLearners() {
  Registered& r = registered();
  const std::lock_guard<std::mutex> lock(r.mutex);
  r.makers.clear();
}

void checkLearners(const std::vector<std::string>& names, const Scenario& scenario,
                   OtherLearners others) {
  checkAlgorithmNames(names, [&](const std::string& name) {
    if (registeredMaker(name)) return true;
    return others == OtherLearners::kServedByLearnerExe && isResultKey(name);
  });
  for (const std::string& name : names)
    if (kindOf(name) == AlgorithmKind::kDeep) deepModule(neededBy(name)).check(scenario);
}

}  // namespace skyroute
