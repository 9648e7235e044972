// learning.deep as the deep learners' module reads it: every key read, the defaults
// kept, and a bad key or value named with its file, line and key path.
#include <gtest/gtest.h>

#include "common/error.h"
#include "deep_learner/deep_spec.h"
#include "tests/test_scenarios.h"

namespace skyroute {
namespace {

std::string errorOf(const std::string& deep_block) {
  try {
    readDeepSpec(parseScenario(std::string(test::kTinyYaml) + deep_block, "bad.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(DeepSpec, EveryKeyReadAndTheDefaultsKept) {
  const DeepSpec d = readDeepSpec(test::tinyScenario(
      "learning:\n  deep: {hidden: 32, n_step: 5, horizon: 64, clip: 0.1, warmup: 0}\n"));
  EXPECT_EQ(d.hidden, 32);
  EXPECT_EQ(d.n_step, 5);
  EXPECT_EQ(d.horizon, 64);
  EXPECT_EQ(d.clip, 0.1);
  EXPECT_EQ(d.warmup, 0);
  EXPECT_EQ(d.batch_size, 64);  // the default
  EXPECT_EQ(d.learning_rate, 5e-4);
  EXPECT_EQ(readDeepSpec(test::tinyScenario()).hidden, 128);
}

TEST(DeepSpec, ABadKeyOrValueIsNamedWithItsLine) {
  EXPECT_EQ(errorOf("learning:\n  deep: {n_step: 0}\n"),
            "bad.yaml:11:18: learning.deep.n_step: must be in [1, 1000], got 0");
  EXPECT_EQ(errorOf("learning:\n  deep: {clip: 0}\n"),
            "bad.yaml:11:16: learning.deep.clip: must be in (0, 1], got 0");
  EXPECT_EQ(errorOf("learning:\n  deep: {layers: 3}\n"),
            "bad.yaml:11:10: learning.deep.layers: unknown key (expected one of: hidden, "
            "learning_rate, batch_size, replay_size, n_step, target_update, train_every, warmup, "
            "horizon, epochs, clip, gae_lambda, entropy)");
}

}  // namespace
}  // namespace skyroute
