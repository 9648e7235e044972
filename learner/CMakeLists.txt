add_library(skyroute_learner
  algorithms.cc
  exploration.cc
  learned_model.cc
  learner_batch.cc
  optimal_planner.cc
  shortest_path.cc
  rollout.cc
  model_based_learner.cc
  predicted_model.cc
  shaping.cc
  tabular_learner.cc
  td_learner.cc
  training.cc
)
target_link_libraries(skyroute_learner PUBLIC skyroute_world skyroute_common)

add_subdirectory(node)
