# The command-line front end: a library with the commands (so tests can drive them)
# and a thin main.
add_library(skyroute_app
  channel_command.cc
  experiment.cc
  info_command.cc
  run_file.cc
  launch_command.cc
  live_run.cc
  lockstep_runner.cc
  render_command.cc
  replay_command.cc
  report.cc
  supervisor.cc
  train_command.cc
)
target_link_libraries(skyroute_app
  PUBLIC skyroute_learner skyroute_channel skyroute_render skyroute_world skyroute_transport skyroute_run_storage
         skyroute_common
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE CLI11::CLI11 Threads::Threads)

add_executable(skyroute main.cc)
target_link_libraries(skyroute PRIVATE skyroute_app CLI11::CLI11)

# The distributed processes: thin mains over the component node libraries.
add_executable(skyroute-world world_main.cc)
target_link_libraries(skyroute-world PRIVATE skyroute_world_node CLI11::CLI11)
add_executable(skyroute-channel channel_main.cc)
target_link_libraries(skyroute-channel PRIVATE skyroute_channel_node CLI11::CLI11)
add_executable(skyroute-learner learner_main.cc)
target_link_libraries(skyroute-learner PRIVATE skyroute_learner_node CLI11::CLI11)
# `skyroute launch` starts these, so building skyroute builds them.
add_dependencies(skyroute skyroute-world skyroute-channel skyroute-learner)
add_executable(skyroute-recorder recorder_main.cc)
target_link_libraries(skyroute-recorder PRIVATE skyroute_recorder_node CLI11::CLI11)
add_dependencies(skyroute skyroute-recorder)
add_executable(skyroute-render render_main.cc)
target_link_libraries(skyroute-render PRIVATE skyroute_app CLI11::CLI11)
add_dependencies(skyroute skyroute-render)
