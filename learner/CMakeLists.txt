add_library(skyroute_learner
  exploration.cc
  learner_batch.cc
  learner_factory.cc
  optimal_planner.cc
  rollout.cc
  td_learner.cc
  training.cc
)
target_link_libraries(skyroute_learner PUBLIC skyroute_world skyroute_common)

# The learner process around the learners: DDS on top, kept apart so the in-process
# path never links DDS.
add_library(skyroute_learner_node learner_node.cc)
target_link_libraries(skyroute_learner_node PUBLIC skyroute_learner skyroute_transport)
