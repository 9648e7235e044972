# The deep learners (DQN, PPO) on libtorch, as a module that the learner registry opens
# only when --algo names one of them (learner/deep_module.h), so that no other command
# loads libtorch. skyroute_deep_learners holds their code (the tests link it);
# skyroute_deep is the module, lib/libskyroute_deep.so, with one exported entry point.
add_library(skyroute_deep_learners STATIC
  deep_network.cc
  deep_spec.cc
  dqn_learner.cc
  ppo_learner.cc
)
target_link_libraries(skyroute_deep_learners PUBLIC skyroute_learner ${TORCH_LIBRARIES})
set_target_properties(skyroute_deep_learners PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(skyroute_deep MODULE deep_module_entry.cc)
target_link_libraries(skyroute_deep PRIVATE skyroute_deep_learners)
# The static libraries inside stay the module's own (nothing but the entry point is
# exported), and a symbol missing at link time is an error, not a failure at dlopen.
target_link_options(skyroute_deep PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
set_target_properties(skyroute_deep PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}
  CXX_VISIBILITY_PRESET hidden)
