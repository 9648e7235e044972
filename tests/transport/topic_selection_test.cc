// The recording's topic selection (transport/topic_selection.h), which the recorder and
// the lockstep processes each apply: they must agree topic by topic.
#include "transport/topic_selection.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "transport/dds_node.h"

namespace skyroute {
namespace {

std::vector<std::string> recorded(const std::vector<std::string>& topics,
                                  const std::string& exclude) {
  checkTopicSelection(topics, exclude);
  std::vector<std::string> kept;
  for (const char* t : topic::kRecordable)
    if (recordsTopic(topics, exclude, t)) kept.push_back(t);
  if (recordsTopic(topics, exclude, topic::kHeartbeat)) kept.push_back(topic::kHeartbeat);
  return kept;
}

// A fleet's flight keeps all five fleet topics, a federation its exchange.
TEST(TopicSelection, TheDefaultLeavesOutTheTwoDerivedAnswers) {
  EXPECT_EQ(
      recorded({}, ""),
      (std::vector<std::string>{
          "skyroute_scenario", "skyroute_radio_map", "skyroute_action", "skyroute_link_query",
          "skyroute_episode_stats", "skyroute_policy", "skyroute_control", "skyroute_fleet_plan",
          "skyroute_fleet_state", "skyroute_fleet_link", "skyroute_fleet_sites",
          "skyroute_fleet_states_sent", "skyroute_model_update", "skyroute_fleet_model"}));
  EXPECT_EQ(effectiveExclude({}, ""), "link_report|observation");
}

TEST(TopicSelection, AllIsEveryTopicButTheHeartbeat) {
  EXPECT_EQ(recorded({"all"}, ""),
            std::vector<std::string>(std::begin(topic::kRecordable), std::end(topic::kRecordable)));
  EXPECT_EQ(effectiveExclude({"all"}, ""), "");
}

TEST(TopicSelection, AListOrAnExpressionReplacesTheDefault) {
  EXPECT_EQ(recorded({"skyroute_observation"}, ""),
            (std::vector<std::string>{"skyroute_observation", "skyroute_control"}));
  EXPECT_EQ(recorded({}, "policy|fleet|model"),
            (std::vector<std::string>{"skyroute_scenario", "skyroute_radio_map", "skyroute_action",
                                      "skyroute_link_query", "skyroute_link_report",
                                      "skyroute_observation", "skyroute_episode_stats",
                                      "skyroute_control"}));
  EXPECT_EQ(recorded({"all"},
                     "radio|query|report|observation|action|episode|scenario|fleet|model_update"),
            (std::vector<std::string>{"skyroute_policy", "skyroute_control"}));
}

TEST(TopicSelection, AllStandsAloneAndUnknownTopicsAreNamed) {
  EXPECT_THROW(checkTopicSelection({"all", "skyroute_policy"}, ""), UsageError);
  try {
    checkTopicSelection({"skyroute_heartbeat"}, "", "--record-");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("--record-topics: no topic skyroute_heartbeat"));
  }
  EXPECT_THROW(checkTopicSelection({}, "("), UsageError);
}

}  // namespace
}  // namespace skyroute
