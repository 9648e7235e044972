# The launcher: starts the run's processes, supervises them, watches its peers on DDS,
# and gathers a live run's results (for skyroute launch and skyroute-render --live).
add_library(skyroute_launcher launch.cc live_run.cc supervisor.cc)
target_link_libraries(skyroute_launcher
  PUBLIC skyroute_results skyroute_transport skyroute_common
  PRIVATE skyroute_learner skyroute_channel)
