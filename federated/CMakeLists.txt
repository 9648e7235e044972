# Federated training: the learners' updates and their codec, the aggregation rules, the
# aggregator and the federation in one process.
add_library(skyroute_federated model_update.cc aggregation.cc federation.cc held_out.cc
  poisoning.cc)
target_link_libraries(skyroute_federated PUBLIC skyroute_learner skyroute_world skyroute_common)
skyroute_module_ready(skyroute_federated)
add_subdirectory(node)
