// Splits the indices 0 .. count-1 into contiguous blocks, one per hardware thread, and
// runs body(begin, end) on each: for work whose items are independent (the cells of a
// radio map), so the result is the same for any number of threads.
#pragma once

#include <algorithm>
#include <thread>
#include <vector>

namespace skyroute {

// `min_per_thread` items make a thread worth starting (64 cheap radio-map cells; 1 for
// items of milliseconds).
template <class Body>
void parallelBlocks(int count, Body body, int min_per_thread = 64) {
  const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1,
                                 std::max(1, count / min_per_thread));
  if (threads == 1) return body(0, count);
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t) {
    const int begin = static_cast<int>(static_cast<long long>(count) * t / threads);
    const int end = static_cast<int>(static_cast<long long>(count) * (t + 1) / threads);
    workers.emplace_back([&body, begin, end] { body(begin, end); });
  }
  for (std::thread& w : workers) w.join();
}

}  // namespace skyroute
