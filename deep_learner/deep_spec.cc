#include "deep_learner/deep_spec.h"

#include <string>
#include <vector>

#include "common/yaml_node.h"

namespace skyroute {
namespace {

// One key of learning.deep: an integer member (count) or a number (real), its range.
struct DeepKey {
  const char* key;
  int DeepSpec::*count;
  double DeepSpec::*real;
  double min, max;
  bool min_open;  // a real: min itself refused
};

constexpr DeepKey kDeepKeys[] = {
    {"hidden", &DeepSpec::hidden, nullptr, 1, 4096, false},
    {"learning_rate", nullptr, &DeepSpec::learning_rate, 0.0, 1.0, true},
    {"batch_size", &DeepSpec::batch_size, nullptr, 1, 65536, false},
    {"replay_size", &DeepSpec::replay_size, nullptr, 1, 100'000'000, false},
    {"n_step", &DeepSpec::n_step, nullptr, 1, 1000, false},
    {"target_update", &DeepSpec::target_update, nullptr, 1, 100'000'000, false},
    {"train_every", &DeepSpec::train_every, nullptr, 1, 100'000, false},
    {"warmup", &DeepSpec::warmup, nullptr, 0, 100'000'000, false},
    {"horizon", &DeepSpec::horizon, nullptr, 1, 1'000'000, false},
    {"epochs", &DeepSpec::epochs, nullptr, 1, 1000, false},
    {"clip", nullptr, &DeepSpec::clip, 0.0, 1.0, true},
    {"gae_lambda", nullptr, &DeepSpec::gae_lambda, 0.0, 1.0, false},
    {"entropy", nullptr, &DeepSpec::entropy, 0.0, 10.0, false},
};

}  // namespace

DeepSpec readDeepSpec(const Scenario& scenario) {
  DeepSpec spec;
  if (!scenario.learning.deep) return spec;
  const ConfigNode& node = *scenario.learning.deep;
  std::vector<std::string> keys;
  for (const DeepKey& k : kDeepKeys) keys.push_back(k.key);
  node.allowOnlyKeys(keys);
  for (const DeepKey& k : kDeepKeys) {
    if (k.count) {
      spec.*k.count = static_cast<int>(node.integer(k.key, spec.*k.count, static_cast<long long>(k.min),
                                                    static_cast<long long>(k.max)));
    } else {
      spec.*k.real = node.number(k.key, spec.*k.real, k.min, k.max, k.min_open);
    }
  }
  return spec;
}

}  // namespace skyroute
