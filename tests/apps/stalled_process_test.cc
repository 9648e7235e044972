// A stopped or hung process of any kind is named, correctly, within 5 s of stopping:
// each of the four processes of a recorded run is stopped (SIGSTOP: nothing of it runs)
// or has its main thread hung while its DDS threads go on (tests/apps/hang_main_thread.cc,
// preloaded into every process, hangs the thread it is sent to). The launcher names the
// process through its DDS lease or its heartbeats, not a peer that waited for it.
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <future>
#include <iostream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/apps/process_test_util.h"

namespace skyroute {
namespace {

using ::testing::HasSubstr;

struct Stall {
  const char* process;  // "world" for skyroute-world
  const char* how;      // "stop" (SIGSTOP) or "hang" (main thread only)
};

void PrintTo(const Stall& stall, std::ostream* out) {
  *out << stall.how << " skyroute-" << stall.process;
}

std::string label(const ::testing::TestParamInfo<Stall>& info) {
  return std::string(info.param.how) + "_" + info.param.process;
}

class StalledProcess : public test::TempDirTest, public ::testing::WithParamInterface<Stall> {};

TEST_P(StalledProcess, IsNamedWithin5s) {
  const std::string name = std::string("skyroute-") + GetParam().process;
  const bool hang = std::string(GetParam().how) == "hang";
  const std::string scenario = test::smallScenario(dir_, 20000);  // long enough to stall
  const std::string run_id = "stall" + std::to_string(::getpid());
  // The message that names the right process, and nothing else first.
  const std::string named = "error: " + name;
  // Under ASan the preloaded library loads before ASan's runtime, which must not object.
  const std::string env = std::string("LD_PRELOAD=") + SKYROUTE_HANG_LIB +
                          " ASAN_OPTIONS=${ASAN_OPTIONS}:verify_asan_link_order=0 ";
  auto launched = std::async(std::launch::async, [&] {
    return test::runCommandWatching(
        env + test::skyroute("launch " + scenario + " --algo qlearning --seeds 1-4 --run-id " +
                             run_id + " --record " + (dir_ / "run.db").string() + " --out " +
                             (dir_ / "o").string()),
        "error: ");
  });
  ASSERT_TRUE(
      test::waitForLogLine(dir_ / "o" / "logs" / "skyroute-world.log", "environments ready"));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // stepping by now
  const int pid = test::pidOf(name + " .*" + run_id);
  ASSERT_GT(pid, 0);
  const auto stalled_at = std::chrono::steady_clock::now();
  if (hang) {
    // To the main thread alone (its thread id is the pid).
    ASSERT_EQ(syscall(SYS_tgkill, pid, pid, SIGUSR2), 0);
  } else {
    ASSERT_EQ(kill(pid, SIGSTOP), 0);
  }
  const auto watched = launched.get();
  const auto& result = watched.outcome;
  EXPECT_EQ(result.status, 1) << result.output;
  ASSERT_TRUE(watched.seen_at.has_value()) << result.output;
  const std::string error = result.output.substr(result.output.find("error: "));
  EXPECT_THAT(error, testing::StartsWith(named)) << result.output;
  // A main thread hung while it held a lock of the DDS library's (inside a write) takes
  // the DDS threads with it: then its lease expires too, and either message is right.
  if (hang) {
    EXPECT_THAT(error, testing::AnyOf(HasSubstr("stopped making progress"),
                                      HasSubstr("stopped answering")));
  } else {
    EXPECT_THAT(error, HasSubstr("stopped answering"));
  }
  const double seconds = std::chrono::duration<double>(*watched.seen_at - stalled_at).count();
  std::cout << "named after " << seconds << " s: " << error.substr(0, error.find(';')) << "\n";
  EXPECT_LT(seconds, 5.0);
  EXPECT_EQ(test::processesMentioning(run_id), 0) << "processes left behind";
}

INSTANTIATE_TEST_SUITE_P(EveryProcess, StalledProcess,
                         ::testing::Values(Stall{"channel", "stop"}, Stall{"world", "stop"},
                                           Stall{"learner", "stop"}, Stall{"recorder", "stop"},
                                           Stall{"channel", "hang"}, Stall{"world", "hang"},
                                           Stall{"learner", "hang"}, Stall{"recorder", "hang"}),
                         label);

}  // namespace
}  // namespace skyroute
