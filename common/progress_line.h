// A progress line on the terminal for long jobs: done out of total, rate, elapsed and
// time left, redrawn a few times a second from a counter other threads advance.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>

namespace skyroute {

std::string formatDuration(double seconds);

inline std::string formatDuration(double seconds) {
  char text[32];
  if (seconds < 60) {
    std::snprintf(text, sizeof text, "%.1fs", seconds);
  } else {
    std::snprintf(text, sizeof text, "%dm%02ds", static_cast<int>(seconds) / 60,
                  static_cast<int>(seconds) % 60);
  }
  return text;
}

// Redraws one progress line on the terminal a few times a second until stopped.
class ProgressLine {
 public:
  ProgressLine(std::ostream& out, std::string label, long long total,
               const std::atomic<long long>& done)
      : out_(out),
        label_(std::move(label)),
        total_(total),
        done_(done),
        started_(std::chrono::steady_clock::now()) {
    thread_ = std::thread([this] { loop(); });
  }
  ~ProgressLine() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
    draw();
    out_ << "\n";
  }

 private:
  void loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!wake_.wait_for(lock, std::chrono::milliseconds(250), [this] { return stop_; })) draw();
  }
  void draw() {
    const long long done = done_.load(std::memory_order_relaxed);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
    const double left = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
    char line[160];
    std::snprintf(line, sizeof line,
                  "\r%s: %lld/%lld episodes (%3.0f%%)  %.0f episodes/s  "
                  "elapsed %s  left %s   ",
                  label_.c_str(), done, total_,
                  total_ ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 100.0,
                  rate, formatDuration(elapsed).c_str(), formatDuration(left).c_str());
    out_ << line << std::flush;
  }

  std::ostream& out_;
  std::string label_;
  long long total_;
  const std::atomic<long long>& done_;
  std::chrono::steady_clock::time_point started_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace skyroute
