add_library(skyroute_common
  algorithm_table.cc
  allocator.cc
  disc_index.cc
  error.cc
  text_lines.cc
  file_io.cc
  fleet_reader.cc
  mission_draw.cc
  geo.cc
  geometry.cc
  lockstep.cc
  point_index.cc
  rng.cc
  scenario.cc
  scenario_places.cc
  scenario_blocks.cc
  scenario_reader.cc
  seeds.cc
  state_moves.cc
  stats.cc
  tower_list.cc
  yaml_node.cc
)
target_include_directories(skyroute_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skyroute_common PUBLIC yaml-cpp PRIVATE PROJ::proj ZLIB::ZLIB)
skyroute_module_ready(skyroute_common)
