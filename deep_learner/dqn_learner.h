// Deep Q-learning (Mnih et al. 2015) with the improvements SNARM flies with (Zeng et al.,
// IEEE TWC 2021): double DQN's target (van Hasselt et al. 2016), the dueling network
// (Wang et al. 2016), n-step returns and a uniform replay memory:
//   y = R_n + gamma^n Q_target(s_n, argmax_a Q(s_n, a)),  R_n = sum_{k<n} gamma^k r_k
// (y = R_k where the episode terminates after k < n steps; a truncated episode still
// bootstraps), minimising the Huber loss of Q(s, a) - y with Adam, gradients clipped to
// norm 10. The target network copies the online one every deep.target_update learner
// steps; a gradient step every deep.train_every steps once deep.warmup steps are stored.
// Exploration is the tabular learners' epsilon-greedy schedule (learning.epsilon).
// Rewards are divided by the reward table's largest magnitude, and shaped as the
// tabular learners' are when learning.shaping is on. Inputs: learner/deep_inputs.h.
// In a federation it shares its online network's parameters (FedAvg's model averaging,
// McMahan et al. 2017); its replay memory and Adam's moments stay its own.
#pragma once

#include <memory>

#include "learner/learner.h"

namespace skyroute {

class DqnLearner final : public Learner {
 public:
  DqnLearner(const Scenario& scenario, int world_states, int actions, std::uint64_t seed,
             int envs = 1);
  ~DqnLearner() override;

  int envs() const override;
  int beginEpisode(int env, int episode, const Observation& first) override;
  int observe(int env, double reward, const Observation& next, bool terminated,
              bool truncated) override;
  int greedyAction(const Observation& observation) const override;
  double explorationRate(int env) const override;
  std::vector<double> stateValues() const override;
  std::uint64_t memoryBytes() const override;
  std::string weights() const override;
  // Federated (federated/): the online network's parameters; the fleet's taken up into
  // the online network and copied to the target network.
  const std::vector<double>* sharedValues() const override;
  bool sharesNetwork() const override { return true; }
  void adoptValues(const std::vector<std::uint32_t>& entries,
                   const std::vector<double>& values) override;

  // Gradient steps taken so far.
  long long updates() const;

  // What memoryBytes() will be for these arguments, before anything is allocated: the
  // replay memory (learning.deep.replay_size transitions), the networks with their
  // gradients and Adam's moments, and the inputs' radio map.
  static std::uint64_t plannedMemoryBytes(const Scenario& scenario, int world_states, int actions);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyroute
