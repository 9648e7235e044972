// The launcher's heartbeat rules with times set by hand (no clock is read).
#include "launcher/heartbeat_watch.h"

#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace skyroute {
namespace {

using ::testing::HasSubstr;
using Clock = HeartbeatWatch::Clock;
using ms = std::chrono::milliseconds;

class HeartbeatRules : public ::testing::Test {
 protected:
  HeartbeatRules() : watch_({ms(30000), ms(3000)}) {
    watch_.started("skyroute-world", t0_);
    watch_.started("skyroute-channel", t0_);
  }
  std::optional<Stall> at(long long ms_after_start) {
    return watch_.stalled(t0_ + ms(ms_after_start),
                          [&](const std::string& name) { return running_.count(name) > 0; });
  }
  void beat(const std::string& sender, long long at_ms, std::uint64_t tick, std::uint32_t idle_ms,
            const std::string& busy = "") {
    watch_.heard({sender, tick, busy, idle_ms}, t0_ + ms(at_ms));
  }

  const Clock::time_point t0_ = Clock::time_point() + std::chrono::hours(1);
  HeartbeatWatch watch_;
  std::set<std::string> running_ = {"skyroute-world", "skyroute-channel"};
};

TEST_F(HeartbeatRules, AProcessThatNeverBeatsIsNamedAfterTheStartLimit) {
  beat("skyroute-world", 29900, 0, 0, "starting");
  EXPECT_FALSE(at(30000));  // exactly the limit: still allowed
  const auto stall = at(30001);
  ASSERT_TRUE(stall);
  EXPECT_EQ(stall->process, "skyroute-channel");
  EXPECT_EQ(stall->what,
            "skyroute-channel sent no heartbeat within 30.0 s of starting (--timeout)");
}

TEST_F(HeartbeatRules, SilenceOfThreeSecondsIsStoppedAnswering) {
  beat("skyroute-world", 1000, 41, 2);
  beat("skyroute-channel", 1000, 40, 1);
  beat("skyroute-channel", 1500, 77, 1);
  EXPECT_FALSE(at(3999));  // the world last beat 2.999 s ago
  const auto stall = at(4000);
  ASSERT_TRUE(stall);
  EXPECT_EQ(stall->what, "skyroute-world stopped answering: no heartbeat for 3.0 s (at tick 41)");
}

TEST_F(HeartbeatRules, AnIdleMainThreadOutsideALongStepIsNamed) {
  beat("skyroute-world", 1000, 10, 0);
  beat("skyroute-channel", 1000, 1243, 2999);
  EXPECT_FALSE(at(1000));
  beat("skyroute-channel", 1500, 1243, 3499);
  const auto stall = at(1500);
  ASSERT_TRUE(stall);
  EXPECT_EQ(stall->process, "skyroute-channel");
  EXPECT_EQ(stall->what,
            "skyroute-channel stopped making progress: its main thread has been idle for 3.5 s "
            "(at tick 1243) while its DDS threads still answer");
}

TEST_F(HeartbeatRules, ALongStepIsAllowedUpToTheLimitThenNamed) {
  beat("skyroute-world", 1000, 10, 0);
  beat("skyroute-channel", 1000, 5, 29000, "computing the optimum");
  EXPECT_FALSE(at(1000));
  beat("skyroute-channel", 1500, 5, 30500, "computing the optimum");
  const auto stall = at(1500);
  ASSERT_TRUE(stall);
  EXPECT_EQ(stall->what,
            "skyroute-channel has been computing the optimum for 30.5 s, longer than 30.0 s "
            "(--timeout) (at tick 5)");
}

TEST_F(HeartbeatRules, ProcessesThatEndedOrWereNeverStartedAreNotWatched) {
  beat("skyroute-world", 1000, 10, 0);
  beat("skyroute-channel", 1000, 10, 0);
  beat("skyroute-learner", 1000, 10, 99999);  // a stranger to this watch: ignored
  running_.erase("skyroute-world");           // it exited; its exit status tells
  EXPECT_FALSE(at(3500));
  ASSERT_TRUE(at(4000));
  EXPECT_EQ(at(4000)->process, "skyroute-channel");
}

// Found by the second hostile sweep: any cut of 3 s or more lost the run, and nothing
// was said while the launcher waited. The limit is --peer-timeout; a process gone quiet
// for three beats is said to be waited for, once, and its next beat says it is back.
TEST(HeartbeatNotices, AQuietProcessIsWaitedForUpToThePeerTimeoutAndItsReturnIsSaid) {
  const Clock::time_point t0 = Clock::time_point() + std::chrono::hours(1);
  HeartbeatWatch watch({ms(30000), ms(10000)});
  watch.started("skyroute-channel", t0);
  const auto running = [](const std::string&) { return true; };
  watch.heard({"skyroute-channel", 40, "", 1}, t0 + ms(1000));
  EXPECT_TRUE(watch.notices(t0 + ms(2499), running).empty());
  EXPECT_EQ(
      watch.notices(t0 + ms(2500), running),
      (std::vector<std::string>{"waiting for skyroute-channel: no heartbeat for 1.5 s (at "
                                "tick 40); it is named as lost after --peer-timeout 10.0 s"}));
  EXPECT_TRUE(watch.notices(t0 + ms(4000), running).empty());  // said once
  EXPECT_FALSE(watch.stalled(t0 + ms(10999), running));        // 9.999 s: still waited for
  watch.heard({"skyroute-channel", 41, "", 1}, t0 + ms(6200));
  EXPECT_EQ(watch.notices(t0 + ms(6200), running),
            (std::vector<std::string>{"skyroute-channel answers again after 5.2 s of silence"}));
  EXPECT_FALSE(watch.stalled(t0 + ms(16199), running));
  const auto stall = watch.stalled(t0 + ms(16200), running);
  ASSERT_TRUE(stall);
  EXPECT_EQ(stall->what,
            "skyroute-channel stopped answering: no heartbeat for 10.0 s (at tick 41)");
}

// Issue 30: a secured start whose DDS Security handshake stalls waits for ever; the sign
// is ten seconds in which every process only waits. A long step (building a map) is not
// waiting, and resets the count.
TEST_F(HeartbeatRules, TenSecondsInWhichEveryProcessOnlyWaitsIsAStalledStart) {
  const auto stalledAt = [&](long long at_ms, const std::set<std::string>& up_unheard = {}) {
    return watch_.startStalled(
        t0_ + ms(at_ms), [&](const std::string& name) { return running_.count(name) > 0; },
        up_unheard, HeartbeatWatch::startStallWindow(640));
  };
  beat("skyroute-world", 1000, 0, 0, "starting");
  EXPECT_FALSE(stalledAt(1000));  // the world is starting, the channel not heard
  beat("skyroute-world", 2000, 0, 0);
  beat("skyroute-channel", 2000, 0, 0, "building the radio map");
  EXPECT_FALSE(stalledAt(2000));
  beat("skyroute-channel", 3000, 0, 0);
  EXPECT_FALSE(stalledAt(3000));                                // both wait from here
  EXPECT_EQ(HeartbeatWatch::startStallWindow(640), ms(10006));  // the paper's map
  EXPECT_EQ(HeartbeatWatch::startStallWindow(1000000), ms(20000));
  EXPECT_FALSE(stalledAt(13005));
  const auto said = stalledAt(13006);
  ASSERT_TRUE(said);
  EXPECT_EQ(*said,
            "the secured start stalled: every process has waited 10.0 s for its peers and the "
            "run has not begun (every process answers the launcher, so two of them did not "
            "finish their DDS Security handshake; Fast DDS 2.9 does not restart a stalled "
            "handshake)");
  beat("skyroute-world", 13500, 0, 0, "building the environments");
  EXPECT_FALSE(stalledAt(13500));  // busy: the count starts again
  beat("skyroute-world", 14000, 0, 0);
  EXPECT_FALSE(stalledAt(14000));
  EXPECT_FALSE(stalledAt(24005));
  EXPECT_TRUE(stalledAt(24006));
}

TEST_F(HeartbeatRules, AProcessUpButNeverHeardWaitsOnlyWhenItsLogSaysItIsUp) {
  const auto stalledAt = [&](long long at_ms, const std::set<std::string>& up_unheard) {
    return watch_.startStalled(
        t0_ + ms(at_ms), [&](const std::string& name) { return running_.count(name) > 0; },
        up_unheard, HeartbeatWatch::startStallWindow(640));
  };
  beat("skyroute-world", 1000, 0, 0);
  EXPECT_FALSE(stalledAt(1000, {}));
  EXPECT_FALSE(stalledAt(20000, {}));  // the channel may not have started yet
  EXPECT_FALSE(stalledAt(20000, {"skyroute-channel"}));
  const auto said = stalledAt(30006, {"skyroute-channel"});
  ASSERT_TRUE(said);
  EXPECT_THAT(*said, HasSubstr("(skyroute-channel is up but the launcher never heard it: their "
                               "DDS Security handshake did not finish;"));
  running_.erase("skyroute-channel");  // one that has exited is not waited on
  EXPECT_TRUE(stalledAt(40000, {}));
}

}  // namespace
}  // namespace skyroute
