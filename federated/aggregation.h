// How a federation's aggregator combines its learners' tables into the fleet's, entry by
// entry, chosen by name (`federation.rule`):
//   fedavg          sum_k n_k Q_k / sum_k n_k, n_k the learner's real steps so far
//                   (McMahan et al. 2017, "Communication-efficient learning of deep
//                   networks from decentralized data", the weighted average of eq. 2);
//   visit_weighted  sum_k v_k Q_k / sum_k v_k, v_k how often learner k took the pair
//                   itself, so an entry only one learner tried keeps its value; fedavg's
//                   value for an entry nobody tried;
//   trimmed_mean    the mean after dropping the floor(trim K) highest and lowest values;
//   median          the coordinate-wise median (the mean of the middle two for even K).
//   minimum         the coordinate-wise minimum: where every learner's values are upper
//                   bounds of Q* the least is the tightest bound (below).
// trimmed_mean and median are Yin et al. 2018 ("Byzantine-robust distributed learning: towards
// optimal statistical rates"): a minority of learners sending anything moves them only
// within the honest values' range.
// Why minimum: the tabular learners start from admissible optimism (Q = 0 on rewards
// shaped by a potential that no route beats, learner/shaping.h, or q_init above every
// return), the moves are deterministic, and a model-based learner's backups with alpha 1
// apply the Bellman optimality operator, which keeps an upper bound an upper bound
// (it is monotone and Q* is its fixed point). So each learner's Q_k >= Q*, min_k Q_k too,
// and it is the tightest: it takes, entry by entry, what the best-informed learner knows.
// It is not robust: one learner sending low values pulls every entry down.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/scenario.h"

namespace skyroute {

// What the aggregator holds of one learner: its latest values, its visit counts and its
// real steps.
struct LearnerTable {
  std::vector<double> values;
  std::vector<std::uint32_t> visits;
  std::uint64_t steps = 0;
  bool network = false;  // its last update was a network's parameters (floats)
};

class AggregationRule {
 public:
  virtual ~AggregationRule() = default;
  // The fleet's value of entry `entry` from `tables` (at least one, all of one size).
  virtual double combine(const std::vector<const LearnerTable*>& tables,
                         std::size_t entry) const = 0;
  // Every entry's.
  std::vector<double> combineAll(const std::vector<const LearnerTable*>& tables) const;
};

// The rule of that kind (common/scenario.h names them); `trim` is trimmed_mean's share
// cut from each end, in [0, 0.5).
std::unique_ptr<AggregationRule> makeAggregationRule(AggregationKind kind, double trim = 0.2);
// By name; throws UsageError for another name, listing them, or a trim outside [0, 0.5).
std::unique_ptr<AggregationRule> makeAggregationRule(const std::string& name, double trim = 0.2);

}  // namespace skyroute
