// The Policy message carries a learner's state values, one per state (actions = 1), and
// still reads the whole Q-tables that run files recorded before hold, taking V(s) as the
// best of each row; and a deep learner's network.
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

// A deep learner's network travels as its bytes, zeros included; a table's as none.
TEST(PolicyMessage, CarriesANetworksBytes) {
  RunResult run;
  run.algorithm = "dqn";
  run.weights = std::string("PK\x03\x04\0\xff", 6);
  const msg::Policy m = toPolicyMsg("r", run);
  EXPECT_EQ(m.weights().size(), 6u);
  EXPECT_EQ(fromPolicyMsg(m).weights, run.weights);
  EXPECT_TRUE(toPolicyMsg("r", RunResult{}).weights().empty());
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
