#include "transport/heartbeat.h"

#include <algorithm>
#include <limits>

#include "idl/skyroute_runPubSubTypes.h"

namespace skyroute {

namespace {

std::int64_t steadyNanoseconds() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

Heartbeat::Heartbeat(DdsNode& node, std::string run_id, std::string sender)
    : writer_(node.makeWriter<msg::HeartbeatPubSubType>(topic::kHeartbeat, profile::kHeartbeat)),
      run_id_(std::move(run_id)),
      sender_(std::move(sender)),
      last_touch_ns_(steadyNanoseconds()),
      thread_([this] { beatUntilStopped(); }) {}

Heartbeat::~Heartbeat() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void Heartbeat::touch() {
  last_touch_ns_.store(steadyNanoseconds(), std::memory_order_relaxed);
  // A plain load first: the exchange is needed once, the touch comes with every sample.
  if (busy_.load(std::memory_order_relaxed) != kStarting) return;
  const char* expected = kStarting;
  busy_.compare_exchange_strong(expected, nullptr);
}

Heartbeat::Busy::Busy(Heartbeat& heartbeat, const char* step)
    : heartbeat_(heartbeat), previous_(heartbeat.busy_.exchange(step)) {}

Heartbeat::Busy::~Busy() {
  heartbeat_.busy_.store(previous_);
  heartbeat_.touch();  // the step ended: that is progress
}

void Heartbeat::beatUntilStopped() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    lock.unlock();
    beat();
    lock.lock();
    wake_.wait_for(lock, heartbeat::kPeriod, [this] { return stopping_; });
  }
}

void Heartbeat::beat() {
  msg::Heartbeat m;
  m.run_id(run_id_);
  m.sender(sender_);
  m.tick(tick_.load(std::memory_order_relaxed));
  const char* busy = busy_.load();
  m.busy(busy ? busy : "");
  const std::int64_t idle_ns = steadyNanoseconds() - last_touch_ns_.load(std::memory_order_relaxed);
  m.main_idle_ms(static_cast<std::uint32_t>(
      std::min<std::int64_t>(idle_ns / 1000000, std::numeric_limits<std::uint32_t>::max())));
  writer_->write(&m);  // best effort: never blocks; a lost beat is replaced by the next
}

}  // namespace skyroute
