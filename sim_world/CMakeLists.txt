add_library(skyroute_world
  grid_world.cc
  flight_energy.cc
  propulsion.cc
  rollout.cc
  world_batch.cc
)
target_link_libraries(skyroute_world PUBLIC skyroute_common)
skyroute_module_ready(skyroute_world)

add_subdirectory(node)
