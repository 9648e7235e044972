#include "federated/aggregation.h"

#include <algorithm>
#include <functional>

#include "common/error.h"
#include "common/seeds.h"

namespace skyroute {

std::vector<double> AggregationRule::combineAll(
    const std::vector<const LearnerTable*>& tables) const {
  std::vector<double> fleet(tables.front()->values.size());
  for (std::size_t i = 0; i < fleet.size(); ++i) fleet[i] = combine(tables, i);
  return fleet;
}

namespace {

// sum_k w_k Q_k / sum_k w_k at entry i, uniform weights when they sum to 0. The one
// learner of positive weight gives its value exactly (w Q / w need not be Q in doubles),
// so a federation of one learns as the learner alone.
template <class Weight>
double weightedMean(const std::vector<const LearnerTable*>& tables, std::size_t i,
                    const Weight& weight) {
  double sum = 0.0, weights = 0.0;
  int weighted = 0;
  const LearnerTable* only = nullptr;
  for (const LearnerTable* t : tables) {
    const double w = weight(*t);
    if (w <= 0.0) continue;
    sum += w * t->values[i];
    weights += w;
    ++weighted;
    only = t;
  }
  if (weighted == 1) return only->values[i];
  if (weights > 0.0) return sum / weights;
  sum = 0.0;
  for (const LearnerTable* t : tables) sum += t->values[i];
  return sum / static_cast<double>(tables.size());
}

double stepsOf(const LearnerTable& t) {
  return static_cast<double>(t.steps);
}

class FedAvg final : public AggregationRule {
 public:
  double combine(const std::vector<const LearnerTable*>& tables, std::size_t i) const override {
    return weightedMean(tables, i, stepsOf);
  }
};

class VisitWeighted final : public AggregationRule {
 public:
  double combine(const std::vector<const LearnerTable*>& tables, std::size_t i) const override {
    const bool tried = std::any_of(tables.begin(), tables.end(),
                                   [i](const LearnerTable* t) { return t->visits[i] > 0; });
    if (!tried) return weightedMean(tables, i, stepsOf);
    return weightedMean(tables, i,
                        [i](const LearnerTable& t) { return static_cast<double>(t.visits[i]); });
  }
};

class Minimum final : public AggregationRule {
 public:
  double combine(const std::vector<const LearnerTable*>& tables, std::size_t i) const override {
    double least = tables.front()->values[i];
    for (const LearnerTable* t : tables) least = std::min(least, t->values[i]);
    return least;
  }
};

// The mean of the sorted values of entry i between `cut` from each end.
class OrderStatistic final : public AggregationRule {
 public:
  // cut(K): how many values each end drops; the median keeps the middle one or two.
  explicit OrderStatistic(std::function<std::size_t(std::size_t)> cut) : cut_(std::move(cut)) {}
  double combine(const std::vector<const LearnerTable*>& tables, std::size_t i) const override {
    std::vector<double> column(tables.size());
    for (std::size_t k = 0; k < tables.size(); ++k) column[k] = tables[k]->values[i];
    std::sort(column.begin(), column.end());
    const std::size_t cut = cut_(tables.size());
    double sum = 0.0;
    for (std::size_t k = cut; k < column.size() - cut; ++k) sum += column[k];
    return sum / static_cast<double>(column.size() - 2 * cut);
  }

 private:
  std::function<std::size_t(std::size_t)> cut_;
};

}  // namespace

std::unique_ptr<AggregationRule> makeAggregationRule(AggregationKind kind, double trim) {
  if (!(trim >= 0.0 && trim < 0.5))
    throw UsageError("federation.trim must be in [0, 0.5), not " + std::to_string(trim));
  switch (kind) {
    case AggregationKind::kFedAvg:
      return std::make_unique<FedAvg>();
    case AggregationKind::kVisitWeighted:
      return std::make_unique<VisitWeighted>();
    case AggregationKind::kTrimmedMean:
      return std::make_unique<OrderStatistic>([trim](std::size_t k) {
        return std::min(static_cast<std::size_t>(trim * static_cast<double>(k)), (k - 1) / 2);
      });
    case AggregationKind::kMedian:
      return std::make_unique<OrderStatistic>([](std::size_t k) { return (k - 1) / 2; });
    case AggregationKind::kMinimum:
      return std::make_unique<Minimum>();
  }
  throw UsageError("no such aggregation rule");
}

std::unique_ptr<AggregationRule> makeAggregationRule(const std::string& name, double trim) {
  for (const Named<AggregationKind>& rule : kAggregationNames)
    if (name == rule.name) return makeAggregationRule(rule.value, trim);
  throw UsageError("no aggregation rule '" + name + "' (" +
                   joinNames(namesOf(kAggregationNames), ", ") + ")");
}

}  // namespace skyroute
