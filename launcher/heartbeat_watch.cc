#include "launcher/heartbeat_watch.h"

#include <cstdio>
#include <utility>

#include "transport/heartbeat.h"

namespace skyroute {

namespace {

std::string seconds(std::chrono::steady_clock::duration d) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", std::chrono::duration<double>(d).count());
  return text;
}

}  // namespace

void HeartbeatWatch::started(const std::string& name, Clock::time_point at) {
  watched_[name] = Watched{at, std::nullopt, at};
}

void HeartbeatWatch::heard(const Beat& beat, Clock::time_point at) {
  const auto it = watched_.find(beat.sender);
  if (it == watched_.end()) return;  // not a process this launcher started
  if (it->second.quiet) {
    notices_.push_back(beat.sender + " answers again after " + seconds(at - it->second.heard_at) +
                       " of silence");
    it->second.quiet = false;
  }
  it->second.last = beat;
  it->second.heard_at = at;
}

std::vector<std::string> HeartbeatWatch::notices(
    Clock::time_point now, const std::function<bool(const std::string&)>& running) {
  for (auto& [name, w] : watched_) {
    if (!w.last || w.quiet || !running(name) || now - w.heard_at < kQuietAfter) continue;
    w.quiet = true;
    notices_.push_back("waiting for " + name + ": no heartbeat for " + seconds(now - w.heard_at) +
                       " (at tick " + std::to_string(w.last->tick) +
                       "); it is named as lost after --peer-timeout " + silenceText());
  }
  return std::exchange(notices_, {});
}

std::string HeartbeatWatch::silenceText() const {
  return seconds(limits_.silence);
}

std::optional<std::string> HeartbeatWatch::startStalled(
    Clock::time_point now, const std::function<bool(const std::string&)>& running,
    const std::set<std::string>& up_unheard, std::chrono::milliseconds window) {
  std::string unheard;
  for (const auto& [name, w] : watched_) {
    if (!running(name)) continue;
    const bool waiting = w.last ? w.last->busy.empty() : up_unheard.count(name) > 0;
    if (!waiting) {
      all_waiting_since_.reset();
      return std::nullopt;
    }
    if (!w.last) unheard += (unheard.empty() ? "" : ", ") + name;
  }
  if (!all_waiting_since_) all_waiting_since_ = now;
  if (now - *all_waiting_since_ < window) return std::nullopt;
  return "the secured start stalled: every process has waited " + seconds(window) +
         " for its peers and the run has not begun (" +
         (unheard.empty() ? std::string("every process answers the launcher, so two of them "
                                        "did not finish their DDS Security handshake")
                          : unheard +
                                " is up but the launcher never heard it: their DDS "
                                "Security handshake did not finish") +
         "; Fast DDS 2.9 does not restart a stalled handshake)";
}

std::chrono::milliseconds HeartbeatWatch::startStallWindow(long long radio_map_cells) {
  return std::chrono::milliseconds(10000 + radio_map_cells / 100);  // 10 s per million
}

std::optional<Stall> HeartbeatWatch::stalled(
    Clock::time_point now, const std::function<bool(const std::string&)>& running) const {
  for (const auto& [name, w] : watched_) {
    if (!running(name)) continue;
    if (auto what = check(name, w, now)) return Stall{name, *what};
  }
  return std::nullopt;
}

std::optional<std::string> HeartbeatWatch::check(const std::string& name, const Watched& w,
                                                 Clock::time_point now) const {
  if (!w.last) {
    if (now - w.started <= limits_.step) return std::nullopt;
    return name + " sent no heartbeat within " + seconds(limits_.step) + " of starting (--timeout)";
  }
  const Beat& beat = *w.last;
  const std::string at_tick = " (at tick " + std::to_string(beat.tick) + ")";
  if (now - w.heard_at >= limits_.silence) {
    return name + " stopped answering: no heartbeat for " + seconds(now - w.heard_at) + at_tick;
  }
  const auto idle = std::chrono::milliseconds(beat.main_idle_ms);
  if (beat.busy.empty() && idle >= limits_.silence) {
    return name + " stopped making progress: its main thread has been idle for " + seconds(idle) +
           at_tick + " while its DDS threads still answer";
  }
  if (!beat.busy.empty() && idle > limits_.step) {
    return name + " has been " + beat.busy + " for " + seconds(idle) + ", longer than " +
           seconds(limits_.step) + " (--timeout)" + at_tick;
  }
  return std::nullopt;
}

}  // namespace skyroute
