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
if(SKYROUTE_TORCH)
  target_sources(skyroute_learner PRIVATE deep_inputs.cc deep_network.cc dqn_learner.cc
                                          ppo_learner.cc)
  target_link_libraries(skyroute_learner PRIVATE ${TORCH_LIBRARIES})
  # Tests and tools see which learners the registry has.
  target_compile_definitions(skyroute_learner PUBLIC SKYROUTE_HAVE_TORCH=1)
endif()

add_subdirectory(node)
