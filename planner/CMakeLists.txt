# The exact planner: the optimum every learned route is measured against, apart from the
# learners so that what reports, exports and the launcher need never links a learner.
add_library(skyroute_planner
  exact_optimum.cc
  fleet_cbs.cc
  fleet_interference.cc
  fleet_network.cc
  fleet_planner.cc
  fleet_separation.cc
  leg_mdp.cc
  network_instants.cc
  network_rates.cc
  optimal_planner.cc
  priced_values.cc
  resumable_values.cc
  shortest_path.cc
  space_time_search.cc
)
target_link_libraries(skyroute_planner PUBLIC skyroute_world skyroute_channel skyroute_common)
skyroute_module_ready(skyroute_planner)
