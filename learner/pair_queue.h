// Prioritised sweeping's queue: each (state, action) pair at most once, at the highest
// priority it was queued at, popped largest first (on equal priorities the higher pair
// index first, so the order is reproducible). An indexed binary max-heap: raising a
// queued pair moves it up in place, so the queue never holds more than one entry per
// pair (a heap with stale duplicates grew to 35 M entries on a 160,000-cell map).
#pragma once

#include <cstdint>
#include <vector>

namespace skyroute {

class PairQueue {
 public:
  explicit PairQueue(std::size_t pairs) : position_(pairs, -1), priority_(pairs, 0.0) {}

  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  // 0 when the pair is not queued.
  double priorityOf(int pair) const { return priority_[static_cast<std::size_t>(pair)]; }

  // Queues `pair` at `priority`, or raises it there; a lower priority is ignored.
  void raise(int pair, double priority) {
    const auto p = static_cast<std::size_t>(pair);
    if (priority <= priority_[p]) return;
    priority_[p] = priority;
    if (position_[p] < 0) {
      position_[p] = static_cast<std::int64_t>(heap_.size());
      heap_.push_back(pair);
    }
    siftUp(static_cast<std::size_t>(position_[p]));
  }

  int pop() {
    const int top = heap_.front();
    moveTo(heap_.back(), 0);
    heap_.pop_back();
    if (!heap_.empty()) siftDown(0);
    position_[static_cast<std::size_t>(top)] = -1;
    priority_[static_cast<std::size_t>(top)] = 0.0;
    return top;
  }

  // The queue of `pairs` pairs, all of them queued.
  static std::uint64_t bytesFor(std::uint64_t pairs) {
    return pairs * (sizeof(std::int64_t) + sizeof(double) + sizeof(int));
  }
  std::uint64_t memoryBytes() const {
    return position_.capacity() * sizeof(std::int64_t) + priority_.capacity() * sizeof(double) +
           heap_.capacity() * sizeof(int);
  }

 private:
  bool above(int a, int b) const {
    const double pa = priority_[static_cast<std::size_t>(a)],
                 pb = priority_[static_cast<std::size_t>(b)];
    return pa != pb ? pa > pb : a > b;
  }
  void moveTo(int pair, std::size_t at) {
    heap_[at] = pair;
    position_[static_cast<std::size_t>(pair)] = static_cast<std::int64_t>(at);
  }
  void siftUp(std::size_t at) {
    const int pair = heap_[at];
    while (at > 0 && above(pair, heap_[(at - 1) / 2])) {
      moveTo(heap_[(at - 1) / 2], at);
      at = (at - 1) / 2;
    }
    moveTo(pair, at);
  }
  void siftDown(std::size_t at) {
    const int pair = heap_[at];
    for (;;) {
      std::size_t child = 2 * at + 1;
      if (child >= heap_.size()) break;
      if (child + 1 < heap_.size() && above(heap_[child + 1], heap_[child])) ++child;
      if (!above(heap_[child], pair)) break;
      moveTo(heap_[child], at);
      at = child;
    }
    moveTo(pair, at);
  }

  std::vector<std::int64_t> position_;  // index in heap_, -1 when not queued
  std::vector<double> priority_;
  std::vector<int> heap_;
};

}  // namespace skyroute
