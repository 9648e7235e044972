// The launcher's watch across threads, as ThreadSanitizer sees it (make sanitize-thread):
// heartbeats published by a thread of another participant of the run are read by the
// watch, and when they stop, the watch names the process on the next poll. The child
// it watches is a real process (sleep) standing in for skyroute-world; the beats come
// from a Heartbeat in this process under the same name and run id.
#include "launcher/run_watch.h"

#include <unistd.h>

#include <chrono>
#include <optional>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/test_domain.h"
#include "transport/heartbeat.h"

namespace skyroute {
namespace {

TEST(RunWatch, NamesAProcessWhoseHeartbeatsStop) {
  const std::string run_id = "watch" + std::to_string(getpid());
  const test::HeldDomain held(140, 20);
  const int domain = held.id();
  std::vector<std::unique_ptr<ChildProcess>> children;
  RunWatch watch(domain, run_id, children, {std::chrono::seconds(30), std::chrono::seconds(3)},
                 [](const RunContents&) { return false; });
  children.push_back(std::make_unique<ChildProcess>(
      "skyroute-world", std::vector<std::string>{"/bin/sleep", "60"}, "/dev/null"));
  watch.watchStarted();
  std::atomic<long long> episodes{0};
  std::optional<DdsNode> beating;
  beating.emplace("skyroute-world", domain, qosFilePath(), nullptr, run_id);
  std::optional<Heartbeat> heartbeat;
  heartbeat.emplace(*beating, run_id, "skyroute-world");
  // Beating: the watch is content for longer than the silence limit.
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(4);
  while (std::chrono::steady_clock::now() < until) {
    heartbeat->touch();
    EXPECT_FALSE(watch.poll(episodes));  // the child still runs
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  heartbeat.reset();  // the beats stop (the participant stays)
  const auto stopped = std::chrono::steady_clock::now();
  std::string named;
  while (named.empty() && std::chrono::steady_clock::now() - stopped < std::chrono::seconds(10)) {
    try {
      watch.poll(episodes);
    } catch (const RunFailed& e) {
      named = e.what();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_THAT(named, ::testing::StartsWith("skyroute-world stopped answering: no heartbeat for 3"));
  EXPECT_LT(std::chrono::steady_clock::now() - stopped, std::chrono::seconds(5));
}

}  // namespace
}  // namespace skyroute
