// The launcher's reading of the processes' heartbeats (transport/heartbeat.h): which
// process of the run stopped, and how, from the beats heard and when. Plain data and
// clock values in, a message out, so the rules are tested with times set by hand:
//   - no beat within the start limit (--timeout) of starting: it never came up;
//   - no beat for the silence limit (--peer-timeout): it stopped answering (SIGSTOP, cut
//     off); before that, no beat for kQuietAfter (three beats) is a notice that it is
//     waited for, and its next beat a notice that it answers again (a partition that
//     heals loses nothing: the run goes on with the same bits);
//   - its main thread idle for the silence limit outside a long step: it hangs while
//     its DDS threads still answer;
//   - one long step for longer than the start limit (--timeout): it is stuck in it.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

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

struct WatchLimits {
  std::chrono::milliseconds step;     // --timeout: starting, or one long step
  std::chrono::milliseconds silence;  // --peer-timeout
};

class HeartbeatWatch {
 public:
  using Clock = std::chrono::steady_clock;
  // Three beats missed: the process has gone quiet.
  static constexpr std::chrono::milliseconds kQuietAfter{1500};

  explicit HeartbeatWatch(WatchLimits limits) : limits_(limits) {}

  // `name` was started at `at`; only started processes are watched.
  void started(const std::string& name, Clock::time_point at);
  void heard(const Beat& beat, Clock::time_point at);

  // What went wrong with the first watched process (in name order) for which
  // `running(name)` holds, at `now`; nothing when all is well.
  std::optional<Stall> stalled(Clock::time_point now,
                               const std::function<bool(const std::string&)>& running) const;
  // The notices since the last call: "waiting for NAME: no heartbeat for 1.5 s (at tick
  // T); it is named as lost after --peer-timeout 10.0 s", and "NAME answers again after
  // 5.2 s of silence".
  std::vector<std::string> notices(Clock::time_point now,
                                   const std::function<bool(const std::string&)>& running);
  std::string silenceText() const;  // "3.0 s"
  // Whether a secured run's start has stalled (issue 30): Fast DDS 2.9 does not restart
  // a DDS Security handshake that stalls, so two processes can wait for each other for
  // ever. The sign: for kStartStallWindow every running process has been waiting (its
  // last beat in no long step) or is up but never heard (`up_unheard`: its log names its
  // identity, so its participant exists), while the run has not begun (the caller asks
  // only then). `window`: startStallWindow of the run's map. Returns the sentence to
  // say; nothing while any process is busy.
  std::optional<std::string> startStalled(Clock::time_point now,
                                          const std::function<bool(const std::string&)>& running,
                                          const std::set<std::string>& up_unheard,
                                          std::chrono::milliseconds window);
  // 10 s, and 10 s more per million cells of the radio map (which travels while every
  // process waits: 1.6 s for 625,000 cells secured here, under load). A normal secured
  // start of the small map waits at most 1.5 s under load.
  static std::chrono::milliseconds startStallWindow(long long radio_map_cells);
  // Whether a heartbeat of `name` has been heard since it was started.
  bool heardFrom(const std::string& name) const {
    const auto it = watched_.find(name);
    return it != watched_.end() && it->second.last.has_value();
  }

 private:
  struct Watched {
    Clock::time_point started;
    std::optional<Beat> last;
    Clock::time_point heard_at;
    bool quiet = false;  // said to be waited for
  };
  std::optional<std::string> check(const std::string& name, const Watched& w,
                                   Clock::time_point now) const;

  WatchLimits limits_;
  std::map<std::string, Watched> watched_;
  std::vector<std::string> notices_;
  std::optional<Clock::time_point> all_waiting_since_;  // for startStalled
};

}  // namespace skyroute
