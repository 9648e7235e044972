// The Policy message carries a learner's state values, one per state (actions = 1), and
// still reads the whole Q-tables that run files recorded before hold, taking V(s) as the
// best of each row.
#include <gtest/gtest.h>

#include "transport/messages.h"

namespace skyroute {
namespace {

TEST(PolicyMessage, CarriesStateValuesBothWays) {
  RunResult run;
  run.algorithm = "dyna_q";
  run.seed = 4;
  run.state_values = {-1.5, 0.25, 9.0};
  const msg::Policy m = toPolicyMsg("r", run);
  EXPECT_EQ(m.states(), 3);
  EXPECT_EQ(m.actions(), 1);
  EXPECT_EQ(fromPolicyMsg(m).state_values, run.state_values);
}

TEST(PolicyMessage, AnOlderQTableGivesTheBestOfEachRow) {
  msg::Policy m = toPolicyMsg("r", RunResult{});
  EXPECT_EQ(m.states(), 0);
  m.states(2);
  m.actions(3);
  m.q_values({-1.0, 4.0, 2.0, -3.0, -2.5, -7.0});
  EXPECT_EQ(fromPolicyMsg(m).state_values, (std::vector<double>{4.0, -2.5}));
  m.q_values({1.0, 2.0});  // not states x actions
  EXPECT_THROW(fromPolicyMsg(m), BadMessage);
}

}  // namespace
}  // namespace skyroute
