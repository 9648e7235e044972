#include "sim_world/rollout.h"

namespace skyroute {

Rollout rollout(GridWorld& world, const Policy& policy, std::uint64_t seed) {
  Rollout result;
  Observation obs = world.reset(seed);
  result.path.push_back(obs.position);
  while (!world.done()) {
    const StepResult step = world.step(policy(obs));
    obs = step.observation;
    result.path.push_back(obs.position);
  }
  result.stats = world.stats();
  return result;
}

}  // namespace skyroute
