// What a model-based learner knows of the world, built from its own transitions only (it
// never reads the world's transition table): for every (state, action) it has tried, the
// outcome it saw last, and for every state the tried pairs that led into it, so that
// prioritised sweeping can work backwards from a changed value. The world is
// deterministic, so the last outcome is the outcome (Sutton & Barto 2018, sec. 8.2, make
// the same assumption for tabular Dyna-Q).
#pragma once

#include <cstdint>
#include <vector>

namespace skyroute {

class LearnedModel {
 public:
  struct Outcome {
    double reward = 0.0;
    int next = -1;  // -1: never tried
    bool terminal = false;
  };

  LearnedModel(int states, int actions)
      : actions_(actions),
        outcomes_(static_cast<std::size_t>(states) * static_cast<std::size_t>(actions)),
        predecessors_(static_cast<std::size_t>(states)) {}

  // Dense index of a pair, as the Q-table orders them.
  int pair(int state, int action) const { return state * actions_ + action; }
  int stateOf(int pair) const { return pair / actions_; }
  int actionOf(int pair) const { return pair % actions_; }

  void record(int state, int action, double reward, int next, bool terminal);
  bool known(int pair) const { return outcomes_[static_cast<std::size_t>(pair)].next >= 0; }
  const Outcome& outcome(int pair) const { return outcomes_[static_cast<std::size_t>(pair)]; }
  // Every pair tried, in the order first tried (what Dyna-Q samples from).
  const std::vector<int>& tried() const { return tried_; }
  // The tried pairs whose outcome is `state`.
  const std::vector<int>& predecessors(int state) const {
    return predecessors_[static_cast<std::size_t>(state)];
  }

  // What the model holds now.
  std::uint64_t memoryBytes() const;
  // The model of `states` x `actions` holds at least this much (before it learns).
  static std::uint64_t bytesFor(std::uint64_t states, int actions) {
    return states *
           (static_cast<std::uint64_t>(actions) * sizeof(Outcome) + sizeof(std::vector<int>));
  }

 private:
  int actions_;
  std::vector<Outcome> outcomes_;
  std::vector<std::vector<int>> predecessors_;
  std::vector<int> tried_;
};

}  // namespace skyroute
