#include "federated/aggregation.h"

#include <algorithm>
#include <functional>

#include "common/error.h"
#include "common/seeds.h"

namespace skyroute {
namespace {

std::size_t entriesOf(const std::vector<const LearnerTable*>& tables) {
  return tables.front()->values.size();
}

// sum_k w_k Q_k / sum_k w_k at entry i, uniform weights when they sum to 0. The one
// learner of positive weight gives its value exactly (w Q / w need not be Q in doubles),
// so a federation of one learns as the learner alone.
double weightedMean(const std::vector<const LearnerTable*>& tables, std::size_t i,
                    const std::function<double(const LearnerTable&)>& weight) {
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
  std::vector<double> combine(const std::vector<const LearnerTable*>& tables) const override {
    std::vector<double> fleet(entriesOf(tables));
    for (std::size_t i = 0; i < fleet.size(); ++i) {
      fleet[i] = weightedMean(tables, i, stepsOf);
    }
    return fleet;
  }
};

class VisitWeighted final : public AggregationRule {
 public:
  std::vector<double> combine(const std::vector<const LearnerTable*>& tables) const override {
    std::vector<double> fleet(entriesOf(tables));
    for (std::size_t i = 0; i < fleet.size(); ++i) {
      const bool tried = std::any_of(tables.begin(), tables.end(),
                                     [i](const LearnerTable* t) { return t->visits[i] > 0; });
      fleet[i] = tried ? weightedMean(tables, i,
                                      [i](const LearnerTable& t) {
                                        return static_cast<double>(t.visits[i]);
                                      })
                       : weightedMean(tables, i, stepsOf);
    }
    return fleet;
  }
};

class Minimum final : public AggregationRule {
 public:
  std::vector<double> combine(const std::vector<const LearnerTable*>& tables) const override {
    std::vector<double> fleet = tables.front()->values;
    for (const LearnerTable* t : tables)
      for (std::size_t i = 0; i < fleet.size(); ++i) fleet[i] = std::min(fleet[i], t->values[i]);
    return fleet;
  }
};

// The mean of the sorted values of entry i between `cut` from each end.
class OrderStatistic final : public AggregationRule {
 public:
  // cut(K): how many values each end drops; the median keeps the middle one or two.
  explicit OrderStatistic(std::function<std::size_t(std::size_t)> cut) : cut_(std::move(cut)) {}
  std::vector<double> combine(const std::vector<const LearnerTable*>& tables) const override {
    std::vector<double> fleet(entriesOf(tables)), column(tables.size());
    const std::size_t cut = cut_(tables.size());
    for (std::size_t i = 0; i < fleet.size(); ++i) {
      for (std::size_t k = 0; k < tables.size(); ++k) column[k] = tables[k]->values[i];
      std::sort(column.begin(), column.end());
      double sum = 0.0;
      for (std::size_t k = cut; k < column.size() - cut; ++k) sum += column[k];
      fleet[i] = sum / static_cast<double>(column.size() - 2 * cut);
    }
    return fleet;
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
