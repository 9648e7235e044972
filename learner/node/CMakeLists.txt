# The learner process around the learners: DDS on top, kept apart so the in-process
# path never links DDS.
add_library(skyroute_learner_node learner_node.cc)
target_link_libraries(skyroute_learner_node PUBLIC skyroute_learner skyroute_transport PRIVATE skyroute_planner)
skyroute_module_ready(skyroute_learner_node)
