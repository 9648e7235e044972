# The world process around the MDP: DDS on top, kept apart so the in-process path never
# links DDS.
# A fleet's world process flies its UAVs' plans as the planner samples them.
add_library(skyroute_world_node world_node.cc fleet_world_node.cc)
target_link_libraries(skyroute_world_node PUBLIC skyroute_world skyroute_transport
  PRIVATE skyroute_planner skyroute_channel)
