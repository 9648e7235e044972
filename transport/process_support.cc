#include "transport/process_support.h"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>

namespace skyroute {

std::atomic<bool>& stopRequested() {
  static std::atomic<bool> stop{false};
  return stop;
}

namespace {
void onStopSignal(int) {
  stopRequested().store(true);
}
}  // namespace

void installStopSignals() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

void dieWithParent() {
  const pid_t parent = getppid();
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) stopRequested().store(true);  // the parent died before prctl
}

void logLine(const std::string& process, const std::string& message) {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto millis =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm local{};
  localtime_r(&seconds, &local);
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "%02d:%02d:%02d.%03d", local.tm_hour, local.tm_min,
                local.tm_sec, static_cast<int>(millis));
  std::cerr << stamp << " " << process << ": " << message << std::endl;
}

void BadMessages::record(const std::string& topic, const std::string& reason,
                         const std::string& source, std::uint64_t count) {
  if (count == 0) return;
  total_ += count;
  const std::string key = topic + ": " + reason;
  const std::uint64_t before = counts_[key];
  counts_[key] += count;
  if (before == 0) {
    logLine(process_, "dropped a bad message on " + key + " (from " + source +
                          "); further ones of this kind are only counted");
  }
}

std::string BadMessages::summary() const {
  if (total_ == 0) return "no bad messages";
  std::string text = std::to_string(total_) + " bad messages dropped:";
  for (const auto& [key, count] : counts_) text += " [" + key + "] x" + std::to_string(count);
  return text;
}

}  // namespace skyroute
