// The aggregation rules, each on tables worked out by hand.
#include "federated/aggregation.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace skyroute {
namespace {

struct Three {
  // Entry 0: only learner 0 tried it; entry 1: all three; entry 2: nobody.
  LearnerTable a{{-2.0, -3.0, 0.0}, {4, 1, 0}, 10};
  LearnerTable b{{0.0, -6.0, 0.0}, {0, 2, 0}, 20};
  LearnerTable c{{0.0, 30.0, 0.0}, {0, 1, 0}, 70};
  std::vector<const LearnerTable*> all{&a, &b, &c};
  std::vector<double> by(const std::string& rule) const {
    return makeAggregationRule(rule)->combineAll(all);
  }
};

TEST(Aggregation, FedAvgWeighsEachLearnerByItsSteps) {
  // (10 x -2 + 0 + 0) / 100; (10 x -3 + 20 x -6 + 70 x 30) / 100.
  EXPECT_EQ(Three().by("fedavg"), (std::vector<double>{-0.2, 19.5, 0.0}));
}

TEST(Aggregation, VisitWeightedKeepsAnEntryOnlyOneLearnerTriedAndWeighsTheOthersByVisits) {
  // Entry 0 is learner 0's exactly; entry 1: (1 x -3 + 2 x -6 + 1 x 30) / 4 = 3.75.
  EXPECT_EQ(Three().by("visit_weighted"), (std::vector<double>{-2.0, 3.75, 0.0}));
}

TEST(Aggregation, TheMedianAndTheTrimmedMeanIgnoreOneOutlier) {
  EXPECT_EQ(Three().by("median"), (std::vector<double>{0.0, -3.0, 0.0}));
  // Five learners, trim 0.2: one dropped from each end.
  LearnerTable t[5] = {
      {{1.0}, {1}, 1}, {{2.0}, {1}, 1}, {{4.0}, {1}, 1}, {{-100.0}, {1}, 1}, {{1e9}, {1}, 1}};
  const std::vector<const LearnerTable*> five{&t[0], &t[1], &t[2], &t[3], &t[4]};
  EXPECT_EQ(makeAggregationRule("trimmed_mean", 0.2)->combineAll(five),
            std::vector<double>{7.0 / 3.0});
  EXPECT_EQ(makeAggregationRule("median")->combineAll(five), std::vector<double>{2.0});
  // Four: the median is the mean of the middle two.
  const std::vector<const LearnerTable*> four{&t[0], &t[1], &t[2], &t[3]};
  EXPECT_EQ(makeAggregationRule("median")->combineAll(four), std::vector<double>{1.5});
  // trim 0 is the plain mean.
  EXPECT_EQ(makeAggregationRule("trimmed_mean", 0.0)->combineAll(four),
            std::vector<double>{-93.0 / 4.0});
}

TEST(Aggregation, TheMinimumTakesTheTightestBound) {
  EXPECT_EQ(Three().by("minimum"), (std::vector<double>{-2.0, -6.0, 0.0}));
}

TEST(Aggregation, OneLearnersTableIsTheFleetsUnderEveryRule) {
  const LearnerTable one{{0.1, -1.7, 1.0 / 3.0}, {3, 0, 7}, 13};
  for (const Named<AggregationKind>& rule : kAggregationNames)
    EXPECT_EQ(makeAggregationRule(rule.value)->combineAll({&one}), one.values) << rule.name;
}

TEST(Aggregation, AnUnknownRuleOrTrimIsRefused) {
  EXPECT_THROW(makeAggregationRule("mean"), UsageError);
  EXPECT_THROW(makeAggregationRule("trimmed_mean", 0.5), UsageError);
  try {
    makeAggregationRule("krum");
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("fedavg, visit_weighted, trimmed_mean, median, minimum"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace skyroute
