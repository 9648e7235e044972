#include "experiment/lockstep_runner.h"

#include "cellular_channel/link_responder.h"
#include "sim_world/world_batch.h"

namespace skyroute {

std::vector<RunResult> runLockstepInProcess(const Scenario& scenario, const RadioMap& radio,
                                            const std::vector<LearnerSlot>& learners,
                                            int parallel_envs,
                                            std::atomic<long long>* episodes_done) {
  const GridWorld world(scenario, radio);
  LearnerBatch learner_batch(scenario, world, learners, parallel_envs);
  WorldBatch world_batch(world, learner_batch.slotSeeds());
  ActionBatch actions = learner_batch.start();
  long long reported = 0;
  while (!learner_batch.finished()) {
    const LinkQuery query = world_batch.begin(actions);
    const LinkReport report = answerLinkQuery(query, radio);
    actions = learner_batch.step(world_batch.finish(report));
    learner_batch.takeFinished();  // the in-process run keeps curves, not a feed
    if (episodes_done && learner_batch.episodesDone() != reported) {
      episodes_done->fetch_add(learner_batch.episodesDone() - reported, std::memory_order_relaxed);
      reported = learner_batch.episodesDone();
    }
  }
  return learner_batch.results(world);
}

}  // namespace skyroute
