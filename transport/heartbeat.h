// Heartbeats: how the launcher tells a process that stopped (SIGSTOP, cut off) or whose
// main thread hangs while its DDS threads still answer from one that is waiting as it
// should. A thread of the process's own publishes, every kPeriod, how long the main
// thread has gone without calling touch() (every wait for a peer touches, every handled
// sample too), the tick it reached, and the long step it is in, if any (while it runs a
// long step the main thread does not touch). The launcher names a process whose beats
// stop, or whose main thread is idle outside a long step, kSilenceLimit after it stopped
// (launcher/heartbeat_watch.h).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "transport/dds_node.h"

namespace skyroute {

namespace heartbeat {
inline constexpr auto kPeriod = std::chrono::milliseconds(500);
inline constexpr auto kSilenceLimit = std::chrono::milliseconds(3000);
}  // namespace heartbeat

class Heartbeat {
 public:
  // Starts beating at once, in the long step "starting" (until the first touch()).
  Heartbeat(DdsNode& node, std::string run_id, std::string sender);
  ~Heartbeat();  // stops the thread (no beat after it)
  Heartbeat(const Heartbeat&) = delete;
  Heartbeat& operator=(const Heartbeat&) = delete;

  // The main thread made progress (or is waiting for a peer, within its timeout). Ends
  // the "starting" step.
  void touch();
  void tick(std::uint64_t tick) { tick_.store(tick, std::memory_order_relaxed); }
  // The process's part of the run is over; it is tearing down (allowed up to --timeout).
  void finishing() { busy_.store("finishing"); }

  // While one lives, the main thread is in a long step of its own (a string literal:
  // "writing the run file"), not hung; the launcher allows it up to --timeout.
  class Busy {
   public:
    Busy(Heartbeat& heartbeat, const char* step);
    ~Busy();
    Busy(const Busy&) = delete;
    Busy& operator=(const Busy&) = delete;

   private:
    Heartbeat& heartbeat_;
    const char* previous_;
  };

 private:
  void beatUntilStopped();
  void beat();

  eprosima::fastdds::dds::DataWriter* writer_;
  const std::string run_id_;
  const std::string sender_;
  std::atomic<std::int64_t> last_touch_ns_;
  std::atomic<std::uint64_t> tick_{0};
  static constexpr const char* kStarting = "starting";
  std::atomic<const char*> busy_{kStarting};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;  // last: starts once everything above is set
};

}  // namespace skyroute
