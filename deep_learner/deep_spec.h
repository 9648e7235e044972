// The deep learners' networks and updates, read from the scenario's learning.deep block
// by this module (the scenario keeps the block as written). The defaults are the usual
// ones of DQN (Mnih et al. 2015, with Hessel et al. 2018's n-step returns) and PPO
// (Schulman et al. 2017), scaled down to small networks; every key, its range and its
// member are one row of deep_spec.cc (common/config_block.h), which both the allowed keys
// and the read come from.
#pragma once

#include "common/scenario.h"

namespace skyroute {

struct DeepSpec {
  int hidden = 128;             // units of each of the two hidden layers
  double learning_rate = 5e-4;  // Adam's step size
  int batch_size = 64;          // transitions per gradient step (PPO: per minibatch)
  int replay_size = 50000;      // DQN: transitions the replay memory holds
  int n_step = 3;               // DQN: rewards summed before bootstrapping
  int target_update = 1000;     // DQN: learner steps between copies to the target network
  int train_every = 4;          // DQN: learner steps per gradient step
  int warmup = 1000;            // DQN: learner steps before the first gradient step
  int horizon = 256;            // PPO: steps per environment between updates
  int epochs = 4;               // PPO: passes over each batch of steps
  double clip = 0.2;            // PPO: the ratio's clipping range
  double gae_lambda = 0.95;     // PPO: lambda of the generalised advantage estimate
  double entropy = 0.01;        // PPO: weight of the entropy bonus
};

// The scenario's learning.deep (the defaults where it is not given). Throws ConfigError
// naming file, line and key for an unknown key or a value out of range.
DeepSpec readDeepSpec(const Scenario& scenario);

}  // namespace skyroute
