// A learner that lies, for the robustness tests and benchmarks of federated training:
// rewrites an honest learner's encoded update (federation.h's UpdateTamper) before the
// aggregator receives it.
//   kGarbage     every entry a value drawn uniformly from [-scale, scale], claimed
//                visited 10^6 times in 10^9 steps (so weights favour it);
//   kNotFinite   the honest update with its first value NaN;
//   kWrongShape  the honest update with one entry too few.
// The first is well formed, so only the rule can resist it; the other two the
// aggregator drops.
#pragma once

#include <cstdint>
#include <string>

#include "common/rng.h"

namespace skyroute {

enum class Poison { kGarbage, kNotFinite, kWrongShape };

// "garbage", "not_finite", "wrong_shape" (skyroute-learner --poison); UsageError otherwise.
Poison poisonNamed(const std::string& name);

void poisonUpdate(std::string& update, Poison poison, Rng& rng, double scale = 1e4);

}  // namespace skyroute
