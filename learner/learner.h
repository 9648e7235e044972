// The interface of a learning agent, driven one step at a time by observations, so the
// same object learns in one process or behind DDS topics. Learners are chosen by name
// (makeLearner, learner/algorithms.h) from the command line.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/scenario.h"
#include "sim_world/grid_world.h"

namespace skyroute {

// One environment's part of a tick, for a learner that answers its environments
// together: the first observation of its episode `episode` (begins), or the outcome of
// its last action as observe() takes it.
struct EnvTick {
  bool begins = false;
  int episode = -1;
  double reward = 0.0;
  Observation observation;
  bool terminated = false;
  bool truncated = false;
};

class Learner {
 public:
  virtual ~Learner() = default;

  // A learner may drive several environments at once (`parallel_envs`), all sharing
  // its table; `env` (0-based, below envs()) says which one a call is about.
  virtual int envs() const = 0;

  // Starts 0-based episode `episode` of environment `env` at `first`; returns the first
  // action.
  virtual int beginEpisode(int env, int episode, const Observation& first) = 0;

  // Learns from the outcome of env's last action; returns its next action, or -1 when
  // its episode is over (terminated or truncated).
  virtual int observe(int env, double reward, const Observation& next, bool terminated,
                      bool truncated) = 0;

  // A learner may instead answer all its environments of a tick in one call (a Python
  // learner's batch callback): `ticks` has one entry per environment, nullptr for one
  // idle this tick; the answers are what beginEpisode / observe would return (ignored
  // for the idle). LearnerBatch then calls only this, never beginEpisode or observe.
  virtual bool answersTogether() const { return false; }
  virtual std::vector<int> answerTogether(const std::vector<const EnvTick*>& ticks) {
    (void)ticks;
    return {};
  }

  // The action of the learned greedy policy (no exploration, no learning).
  virtual int greedyAction(const Observation& observation) const = 0;

  // The exploration rate the learning curve records for env's episode: epsilon of
  // epsilon-greedy; a learner that explores otherwise gives its own measure, or 0.
  virtual double explorationRate(int env) const = 0;
  // The learner's estimate of the optimal value of every world state (layer * cells +
  // cell), on the unshaped rewards, for figures and comparisons.
  virtual std::vector<double> stateValues() const = 0;
  // What the learner holds now: its table, model, queues and traces.
  virtual std::uint64_t memoryBytes() const = 0;
  // A deep learner's network parameters as a state dict in torch.save's format
  // (deep_learner/deep_network.h); empty for the tabular learners.
  virtual std::string weights() const { return {}; }

  // Federated learning (federated/): what the learner shares, read in place: a tabular
  // learner's Q-values (state-major), or with sharesNetwork() a deep learner's network
  // parameters (DQN's online network); nullptr for a learner that cannot federate.
  // adoptValues takes the fleet's values of `entries` (ascending indices) up in its own's
  // place, between two steps.
  virtual const std::vector<double>* sharedValues() const { return nullptr; }
  virtual bool sharesNetwork() const { return false; }
  virtual void adoptValues(const std::vector<std::uint32_t>& entries,
                           const std::vector<double>& values) {
    (void)entries;
    (void)values;
  }
};

// What building a learner may read.
struct LearnerSetup {
  const Scenario& scenario;
  const GridWorld& world;
  std::uint64_t seed;
  int envs;
};

// Dense state index of an observation for a tabular learner.
class StateEncoder {
 public:
  StateEncoder(StateEncoding encoding, int cells, int actions)
      : encoding_(encoding), cells_(cells), actions_(actions) {}
  int stateCount() const {
    return encoding_ == StateEncoding::kCell ? cells_ : cells_ * (actions_ + 1);
  }
  int worldStates() const { return cells_; }
  // The encoded states of world state `state`: one, or one per heading.
  int statesPerWorldState() const { return encoding_ == StateEncoding::kCell ? 1 : actions_ + 1; }
  // With headings, "no heading yet" is the extra value `actions`.
  int encode(const Observation& o) const {
    if (encoding_ == StateEncoding::kCell) return o.cell;
    return o.cell * (actions_ + 1) + (o.heading < 0 ? actions_ : o.heading);
  }

 private:
  StateEncoding encoding_;
  int cells_;
  int actions_;
};

}  // namespace skyroute
