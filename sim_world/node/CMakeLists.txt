# The world process around the MDP: DDS on top, kept apart so the in-process path never
# links DDS.
add_library(skyroute_world_node world_node.cc)
target_link_libraries(skyroute_world_node PUBLIC skyroute_world skyroute_transport)
