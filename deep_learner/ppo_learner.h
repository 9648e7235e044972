// Proximal policy optimisation (Schulman et al. 2017), the clipped objective with
// generalised advantage estimation (Schulman et al. 2016):
//   delta_t = r_t + gamma V(s_t+1) - V(s_t)           (V(s_t+1) = 0 where s_t+1 ends the
//   A_t = delta_t + gamma lambda A_t+1                  episode at the destination; a
//   L = -E[min(rho A, clip(rho, 1 - eps, 1 + eps) A)]    truncated one bootstraps)
//       + 0.5 E[(V - (A + V_old))^2] - c_H E[H(pi)]
// rho = pi(a|s) / pi_old(a|s). Every deep.horizon steps of each environment the batch of
// steps is passed over deep.epochs times in shuffled minibatches of deep.batch_size
// (advantages normalised per batch), with Adam and gradients clipped to norm 0.5. The
// actor and the critic are separate two-layer networks (deep_learner/deep_network.h). The
// action is drawn from pi(.|s) with the learner's own stream; the greedy action is the
// most probable one. The learning curve's exploration rate is the mean probability the
// policy gives to actions other than its most probable one, over the episode's steps.
#pragma once

#include <memory>

#include "learner/learner.h"

namespace skyroute {

class PpoLearner final : public Learner {
 public:
  PpoLearner(const Scenario& scenario, int world_states, int actions, std::uint64_t seed,
             int envs = 1);
  ~PpoLearner() override;

  int envs() const override;
  int beginEpisode(int env, int episode, const Observation& first) override;
  int observe(int env, double reward, const Observation& next, bool terminated,
              bool truncated) override;
  int greedyAction(const Observation& observation) const override;
  double explorationRate(int env) const override;
  std::vector<double> stateValues() const override;
  std::uint64_t memoryBytes() const override;
  // The network with its gradients and Adam's moments and the inputs' radio map, before
  // anything is allocated (the rollout of the current update comes on top).
  static std::uint64_t plannedMemoryBytes(const Scenario& scenario, int world_states, int actions);
  std::string weights() const override;

  // Policy updates (batches of steps learned from) so far.
  long long updates() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyroute
