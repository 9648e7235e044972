#include "learner/exploration.h"

#include <cmath>

namespace skyroute {

double epsilonAt(const EpsilonSpec& spec, int episode) {
  if (spec.schedule == EpsilonSchedule::kConstant || episode >= spec.decay_episodes) {
    return spec.schedule == EpsilonSchedule::kConstant ? spec.start : spec.end;
  }
  const double progress = static_cast<double>(episode) / spec.decay_episodes;
  if (spec.schedule == EpsilonSchedule::kLinear) {
    return spec.start + (spec.end - spec.start) * progress;
  }
  if (spec.start <= 0.0) return 0.0;
  return spec.start * std::pow(spec.end / spec.start, progress);
}

}  // namespace skyroute
