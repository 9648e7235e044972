# Learning in the fleet: every UAV a learner of its own, trained in the sky the others
# fly (their routes refuse its conflicting moves, their load prices its network), by
# best responses.
add_library(skyroute_fleet_learning shared_sky.cc fleet_learning.cc fleet_together.cc)
target_link_libraries(skyroute_fleet_learning PUBLIC skyroute_planner skyroute_learner
  skyroute_world skyroute_channel skyroute_common)
skyroute_module_ready(skyroute_fleet_learning)
