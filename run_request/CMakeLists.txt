# What a run is asked for, checked once, for the in-process and the distributed run alike.
add_library(skyroute_run_request run_request.cc)
target_link_libraries(skyroute_run_request
  PUBLIC skyroute_channel skyroute_common
  PRIVATE skyroute_learner)
skyroute_module_ready(skyroute_run_request)
