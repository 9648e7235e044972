// Epsilon-greedy exploration (the paper's eq. 3) and its per-episode schedule, shared
// by every tabular learner.
#pragma once

#include <cstdint>

#include "common/rng.h"
#include "common/scenario.h"

namespace skyroute {

// Epsilon for 0-based episode `episode` under `spec` (see EpsilonSpec).
double epsilonAt(const EpsilonSpec& spec, int episode);

class EpsilonGreedy {
 public:
  EpsilonGreedy(std::uint64_t seed, const char* stream) : rng_(seed, stream) {}

  void setEpsilon(double epsilon) { epsilon_ = epsilon; }
  double epsilon() const { return epsilon_; }

  // With probability epsilon a uniformly random action, else a greedy one; ties among
  // greedy actions are broken uniformly at random, so an untrained table still explores.
  int choose(const double* q, int actions) {
    if (epsilon_ > 0.0 && rng_.uniform01() < epsilon_) {
      return static_cast<int>(rng_.below(static_cast<std::uint32_t>(actions)));
    }
    int best = 0;
    int ties = 1;
    for (int a = 1; a < actions; ++a) {
      if (q[a] > q[best]) {
        best = a;
        ties = 1;
      } else if (q[a] == q[best]) {
        ++ties;
      }
    }
    if (ties == 1) return best;
    std::uint32_t pick = rng_.below(static_cast<std::uint32_t>(ties));
    for (int a = best;; ++a) {
      if (q[a] == q[best] && pick-- == 0) return a;
    }
  }

 private:
  Rng rng_;
  double epsilon_ = 0.0;
};

}  // namespace skyroute
