// The run's announcement and its episode statistics on the wire (transport/messages.h):
// every field where the learner process puts it, and the announcement back.
#include <gtest/gtest.h>

#include "transport/messages.h"

namespace skyroute {
namespace {

TEST(RunMessages, TheAnnouncementBothWays) {
  const RunAnnouncement a{"run-7", "s.yaml", "name: s\n", "qlearning,optimal", {3, 5}, 16};
  const msg::ScenarioText m = toMsg(a);
  EXPECT_EQ(m.run_id(), "run-7");
  EXPECT_EQ(m.algorithms(), "qlearning,optimal");
  EXPECT_EQ(m.parallel_envs(), 16);
  const RunAnnouncement back = fromMsg(m);
  EXPECT_EQ(back.source_file, "s.yaml");
  EXPECT_EQ(back.yaml, "name: s\n");
  EXPECT_EQ(back.seeds, (std::vector<std::uint64_t>{3, 5}));
  EXPECT_EQ(back.parallel_envs, 16);
}

TEST(RunMessages, EpisodeStatsOneColumnEntryPerFinishedEpisode) {
  const std::vector<FinishedEpisode> finished = {{{"sarsa", 2}, {41, -3.5, 17, 0.25, 0.1, false}},
                                                 {{"qlearning", 1}, {40, 7.7, 4, 1.0, 0.05, true}}};
  const msg::EpisodeStats m = toMsg("run-7", 123, finished);
  EXPECT_EQ(m.run_id(), "run-7");
  EXPECT_EQ(m.tick(), 123u);
  EXPECT_EQ(m.algorithm(), (std::vector<std::string>{"sarsa", "qlearning"}));
  EXPECT_EQ(m.seed(), (std::vector<std::uint64_t>{2, 1}));
  EXPECT_EQ(m.episode(), (std::vector<int32_t>{41, 40}));
  EXPECT_EQ(m.episode_return(), (std::vector<double>{-3.5, 7.7}));
  EXPECT_EQ(m.steps(), (std::vector<int32_t>{17, 4}));
  EXPECT_EQ(m.coverage_reliability(), (std::vector<double>{0.25, 1.0}));
  EXPECT_EQ(m.epsilon(), (std::vector<double>{0.1, 0.05}));
  EXPECT_EQ(m.reached_goal(), (std::vector<uint8_t>{0, 1}));
}

}  // namespace
}  // namespace skyroute
