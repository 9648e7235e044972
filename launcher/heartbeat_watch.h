// The launcher's reading of the processes' heartbeats (transport/heartbeat.h): which
// process of the run stopped, and how, from the beats heard and when. Plain data and
// clock values in, a message out, so the rules are tested with times set by hand:
//   - no beat within the start limit (--timeout) of starting: it never came up;
//   - no beat for heartbeat::kSilenceLimit: it stopped answering (SIGSTOP, cut off);
//   - its main thread idle for kSilenceLimit outside a long step: it hangs while its DDS
//     threads still answer;
//   - one long step for longer than the start limit (--timeout): it is stuck in it.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>

namespace skyroute {

struct Beat {
  std::string sender;
  std::uint64_t tick = 0;
  std::string busy;  // the long step under way; empty: serving
  std::uint32_t main_idle_ms = 0;
};

// A process that stopped, and what the launcher says about it.
struct Stall {
  std::string process;
  std::string what;  // a sentence that starts with the process's name
};

class HeartbeatWatch {
 public:
  using Clock = std::chrono::steady_clock;
  explicit HeartbeatWatch(std::chrono::milliseconds step_limit) : step_limit_(step_limit) {}

  // `name` was started at `at`; only started processes are watched.
  void started(const std::string& name, Clock::time_point at);
  void heard(const Beat& beat, Clock::time_point at);

  // What went wrong with the first watched process (in name order) for which
  // `running(name)` holds, at `now`; nothing when all is well.
  std::optional<Stall> stalled(Clock::time_point now,
                               const std::function<bool(const std::string&)>& running) const;

 private:
  struct Watched {
    Clock::time_point started;
    std::optional<Beat> last;
    Clock::time_point heard_at;
  };
  std::optional<std::string> check(const std::string& name, const Watched& w,
                                   Clock::time_point now) const;

  std::chrono::milliseconds step_limit_;
  std::map<std::string, Watched> watched_;
};

}  // namespace skyroute
