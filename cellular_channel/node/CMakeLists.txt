# The channel process around the model: DDS on top, kept apart so the in-process path
# never links DDS.
add_library(skyroute_channel_node channel_node.cc fleet_channel_node.cc)
target_link_libraries(skyroute_channel_node PUBLIC skyroute_channel skyroute_transport)
