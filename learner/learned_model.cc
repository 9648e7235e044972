#include "learner/learned_model.h"

#include <algorithm>

namespace skyroute {

void LearnedModel::record(int state, int action, double reward, int next, bool terminal) {
  const int p = pair(state, action);
  Outcome& o = outcomes_[static_cast<std::size_t>(p)];
  if (o.next < 0) {
    tried_.push_back(p);
  } else if (o.next != next) {
    // A different outcome than before (the world is not deterministic under this state
    // encoding): the pair no longer leads into its old state.
    auto& old = predecessors_[static_cast<std::size_t>(o.next)];
    old.erase(std::remove(old.begin(), old.end(), p), old.end());
  }
  if (o.next != next) predecessors_[static_cast<std::size_t>(next)].push_back(p);
  o = {reward, next, terminal};
}

std::uint64_t LearnedModel::memoryBytes() const {
  std::uint64_t bytes = outcomes_.capacity() * sizeof(Outcome) + tried_.capacity() * sizeof(int) +
                        predecessors_.capacity() * sizeof(std::vector<int>);
  for (const auto& p : predecessors_) bytes += p.capacity() * sizeof(int);
  return bytes;
}

}  // namespace skyroute
