// A dense tabular action-value function Q(s, a), keyed by a dense state index.
#pragma once

#include <vector>

namespace skyroute {

class QTable {
 public:
  QTable(int states, int actions, double initial)
      : states_(states),
        actions_(actions),
        values_(static_cast<std::size_t>(states) * static_cast<std::size_t>(actions), initial) {}

  int states() const { return states_; }
  int actions() const { return actions_; }

  double* row(int state) { return values_.data() + offset(state); }
  const double* row(int state) const { return values_.data() + offset(state); }
  double& at(int state, int action) { return row(state)[action]; }
  double at(int state, int action) const { return row(state)[action]; }

  double maxValue(int state) const {
    const double* q = row(state);
    double best = q[0];
    for (int a = 1; a < actions_; ++a) best = q[a] > best ? q[a] : best;
    return best;
  }
  // The greedy action; the lowest index wins a tie, so rollouts are reproducible.
  int greedyAction(int state) const {
    const double* q = row(state);
    int best = 0;
    for (int a = 1; a < actions_; ++a) best = q[a] > q[best] ? a : best;
    return best;
  }

  const std::vector<double>& values() const { return values_; }
  std::size_t bytes() const { return values_.size() * sizeof(double); }
  friend bool operator==(const QTable& a, const QTable& b) {
    return a.states_ == b.states_ && a.actions_ == b.actions_ && a.values_ == b.values_;
  }

 private:
  std::size_t offset(int state) const {
    return static_cast<std::size_t>(state) * static_cast<std::size_t>(actions_);
  }
  int states_;
  int actions_;
  std::vector<double> values_;
};

}  // namespace skyroute
