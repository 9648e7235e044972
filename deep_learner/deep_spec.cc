#include "deep_learner/deep_spec.h"

#include "common/config_block.h"

namespace skyroute {

DeepSpec readDeepSpec(const Scenario& scenario) {
  DeepSpec spec;
  if (!scenario.learning.deep) return spec;
  using D = DeepSpec;
  readBlock<D>(
      *scenario.learning.deep, spec,
      {integerKey("hidden", &D::hidden, 1, 4096),
       numberKey("learning_rate", &D::learning_rate, 0.0, 1.0, /*min_open=*/true),
       integerKey("batch_size", &D::batch_size, 1, 65536),
       integerKey("replay_size", &D::replay_size, 1, 100'000'000),
       integerKey("n_step", &D::n_step, 1, 1000),
       integerKey("target_update", &D::target_update, 1, 100'000'000),
       integerKey("train_every", &D::train_every, 1, 100'000),
       integerKey("warmup", &D::warmup, 0, 100'000'000),
       integerKey("horizon", &D::horizon, 1, 1'000'000), integerKey("epochs", &D::epochs, 1, 1000),
       numberKey("clip", &D::clip, 0.0, 1.0, /*min_open=*/true),
       numberKey("gae_lambda", &D::gae_lambda, 0.0, 1.0),
       numberKey("entropy", &D::entropy, 0.0, 10.0)});
  return spec;
}

}  // namespace skyroute
