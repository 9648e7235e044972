# The launcher: starts the run's processes, supervises them, watches its peers on DDS,
# and gathers a live run's results (for skyroute launch and skyroute-render --live).
add_library(skyroute_launcher fleet_launch.cc heartbeat_watch.cc launch.cc live_run.cc
  run_setup.cc run_watch.cc supervisor.cc)
target_link_libraries(skyroute_launcher
  PUBLIC skyroute_results skyroute_run_request skyroute_transport skyroute_planner
  skyroute_common
  PRIVATE skyroute_channel)
