# The recorder process: DDS, no SQL (it is handed a RunWriter).
add_library(skyroute_recorder_node recorder_node.cc)
target_link_libraries(skyroute_recorder_node PUBLIC skyroute_run_storage skyroute_transport)
