// Splits the indices 0 .. count-1 into contiguous blocks, one per hardware thread, and
// runs body(begin, end) on each: for work whose items are independent (the cells of a
// radio map), so the result is the same for any number of threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace skyroute {

// `min_per_thread` items make a thread worth starting (64 cheap radio-map cells; 1 for
// items of milliseconds).
// The threads worth starting for `count` items: one per hardware thread, at most one
// per `min_per_thread` items.
inline int threadsFor(int count, int min_per_thread) {
  return std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1,
                    std::max(1, count / min_per_thread));
}

template <class Body>
void parallelBlocks(int count, Body body, int min_per_thread = 64) {
  const int threads = threadsFor(count, min_per_thread);
  if (threads == 1) return body(0, count);
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t) {
    const int begin = static_cast<int>(static_cast<long long>(count) * t / threads);
    const int end = static_cast<int>(static_cast<long long>(count) * (t + 1) / threads);
    workers.emplace_back([&body, begin, end] { body(begin, end); });
  }
  for (std::thread& w : workers) w.join();
}

// Runs body(i) for each index 0 .. count-1 on every hardware thread, each thread taking
// the next index not yet taken: for items of very unequal cost (a quiet leg of a few
// microseconds beside one flown through the state machine for a millisecond), which
// contiguous blocks would leave on one thread. Each body(i) writes only item i's
// result, so the result is the same for any number of threads.
template <class Body>
void parallelItems(int count, Body body, int min_per_thread = 1) {
  const int threads = threadsFor(count, min_per_thread);
  std::atomic<int> next{0};
  const auto work = [&] {
    for (int i = next.fetch_add(1); i < count; i = next.fetch_add(1)) body(i);
  };
  if (threads == 1) return work();
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t) workers.emplace_back(work);
  work();
  for (std::thread& w : workers) w.join();
}

}  // namespace skyroute
