// The deep learners' module's one entry point (learner/deep_module.h): the table through
// which the learner registry builds DQN and PPO without linking libtorch itself.
#include "deep_learner/deep_network.h"
#include "deep_learner/deep_spec.h"
#include "deep_learner/dqn_learner.h"
#include "deep_learner/ppo_learner.h"
#include "learner/deep_module.h"

namespace skyroute {
namespace {

std::unique_ptr<Learner> makeDeepLearner(const std::string& name, const LearnerSetup& s) {
  const int states = s.world.stateCount(), actions = s.world.actionCount();
  if (name == "dqn")
    return std::make_unique<DqnLearner>(s.scenario, states, actions, s.seed, s.envs);
  if (name == "ppo")
    return std::make_unique<PpoLearner>(s.scenario, states, actions, s.seed, s.envs);
  return nullptr;
}

void checkDeepSpec(const Scenario& scenario) {
  readDeepSpec(scenario);
}

std::uint64_t plannedDeepBytes(const std::string& name, const Scenario& scenario, int world_states,
                               int actions) {
  if (name == "dqn") return DqnLearner::plannedMemoryBytes(scenario, world_states, actions);
  if (name == "ppo") return PpoLearner::plannedMemoryBytes(scenario, world_states, actions);
  return 0;
}

int blasThreads() {
  useOneTorchThread();
  return openBlasThreads();
}

constexpr DeepModule kModule{kDeepModuleVersion, makeDeepLearner, checkDeepSpec, blasThreads,
                             plannedDeepBytes};

}  // namespace
}  // namespace skyroute

extern "C" __attribute__((visibility("default"))) const skyroute::DeepModule*
skyroute_deep_module_v1() {
  return &skyroute::kModule;
}
