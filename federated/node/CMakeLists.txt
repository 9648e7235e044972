# Federated training's processes: a federation's learner (skyroute-learner --learner-index)
# and the aggregator (skyroute-aggregator), DDS on top of the federation, kept apart so
# the in-process path never links DDS.
add_library(skyroute_federated_node federation_messages.cc federated_learner_node.cc aggregator_node.cc)
target_link_libraries(skyroute_federated_node PUBLIC skyroute_federated skyroute_transport
  PRIVATE skyroute_planner)
skyroute_module_ready(skyroute_federated_node)
