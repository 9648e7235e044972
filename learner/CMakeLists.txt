add_library(skyroute_learner
  algorithms.cc
  deep_inputs.cc
  deep_module.cc
  exploration.cc
  learned_model.cc
  learner_batch.cc
  model_based_learner.cc
  predicted_model.cc
  shaping.cc
  tabular_learner.cc
  td_learner.cc
  training.cc
)
# The deep learners' module is opened, never linked (learner/deep_module.h).
target_link_libraries(skyroute_learner PUBLIC skyroute_world skyroute_common PRIVATE ${CMAKE_DL_LIBS})
skyroute_module_ready(skyroute_learner)

add_subdirectory(node)
