#include "common/lockstep.h"

#include "common/run_result.h"

namespace skyroute {

std::vector<LearnerSlot> learnerSlots(const std::vector<std::string>& algorithms,
                                      const std::vector<std::uint64_t>& seeds) {
  std::vector<LearnerSlot> slots;
  for (const auto& algorithm : algorithms) {
    if (algorithm == kOptimalName) continue;
    for (std::uint64_t seed : seeds) slots.push_back({algorithm, seed});
  }
  return slots;
}

std::vector<std::uint64_t> slotSeeds(const std::vector<LearnerSlot>& learners, int parallel_envs) {
  std::vector<std::uint64_t> seeds;
  for (const LearnerSlot& l : learners)
    for (int e = 0; e < parallel_envs; ++e) seeds.push_back(l.seed);
  return seeds;
}

}  // namespace skyroute
