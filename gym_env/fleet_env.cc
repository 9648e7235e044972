#include "gym_env/fleet_env.h"

#include <cmath>
#include <stdexcept>

#include "common/error.h"
#include "planner/fleet_planner.h"

namespace skyroute {

FleetEnv::FleetEnv(const Scenario& scenario, const RadioMap& radio, std::uint64_t seed)
    : scenario_(scenario), seed_(seed) {
  if (scenario.fleet.missions.empty())
    throw InputError(scenario.source_file + ": the scenario has no fleet: missions");
  const GridWorld base(missionScenario(scenario, scenario.fleet.missions.front()), radio);
  for (const Mission& m : scenario.fleet.missions) {
    worlds_.push_back(missionWorld(base, m));
    inputs_.emplace_back(missionScenario(scenario, m), base.stateCount(), base.actionCount());
  }
  flying_.assign(worlds_.size(), 0);
  cells_.assign(worlds_.size(), -1);
  layers_.assign(worlds_.size(), 0);
}

const std::string& FleetEnv::agentId(int agent) const {
  return scenario_.fleet.missions.at(static_cast<std::size_t>(agent)).id;
}

void FleetEnv::observe(int agent, const Observation& o, float* observations) {
  const std::size_t i = static_cast<std::size_t>(agent);
  inputs_[i].encode(o, observations + i * static_cast<std::size_t>(observationSize()));
  cells_[i] = o.cell;
  layers_[i] = o.position.z;
}

void FleetEnv::reset(std::optional<std::uint64_t> seed, float* observations) {
  if (seed) seed_ = *seed;
  for (int a = 0; a < agents(); ++a) {
    const std::size_t i = static_cast<std::size_t>(a);
    observe(a, worlds_[i].reset(seed_ + i), observations);
    flying_[i] = 1;
  }
  started_ = true;
  findConflicts();
}

void FleetEnv::step(const std::int64_t* actions, float* observations, double* rewards,
                    std::uint8_t* terminated, std::uint8_t* truncated) {
  if (!started_) throw std::invalid_argument("step before reset: call reset() first");
  for (int a = 0; a < agents(); ++a) {
    if (flying(a) && (actions[a] < 0 || actions[a] >= actionCount()))
      throw std::invalid_argument("agent " + agentId(a) + ": action " + std::to_string(actions[a]) +
                                  " is outside the action set (0.." +
                                  std::to_string(actionCount() - 1) + ")");
  }
  for (int a = 0; a < agents(); ++a) {
    const std::size_t i = static_cast<std::size_t>(a);
    rewards[i] = 0.0;
    terminated[i] = truncated[i] = 0;
    if (!flying(a)) continue;
    const StepResult r = worlds_[i].step(static_cast<int>(actions[a]));
    observe(a, r.observation, observations);
    rewards[i] = r.reward;
    terminated[i] = r.terminated ? 1 : 0;
    truncated[i] = r.truncated ? 1 : 0;
  }
  findConflicts();
  for (int a = 0; a < agents(); ++a)
    if (terminated[a] || truncated[a]) flying_[static_cast<std::size_t>(a)] = 0;
}

void FleetEnv::findConflicts() {
  conflicts_.clear();
  const auto height = [&](int layer) {
    return scenario_.altitudes_m.empty() ? scenario_.altitude_m
                                         : scenario_.altitudes_m[static_cast<std::size_t>(layer)];
  };
  for (int a = 0; a < agents(); ++a) {
    for (int b = a + 1; b < agents(); ++b) {
      if (!flying(a) || !flying(b)) continue;
      const std::size_t i = static_cast<std::size_t>(a), j = static_cast<std::size_t>(b);
      const Point p = scenario_.grid.center(scenario_.grid.cellAt(cells_[i]));
      const Point q = scenario_.grid.center(scenario_.grid.cellAt(cells_[j]));
      const bool apart_in_height = std::abs(height(layers_[i]) - height(layers_[j])) >=
                                   scenario_.fleet.vertical_separation_m;
      if (!apart_in_height && std::hypot(p.x - q.x, p.y - q.y) < scenario_.fleet.separation_m)
        conflicts_.push_back({a, b});
    }
  }
}

}  // namespace skyroute
