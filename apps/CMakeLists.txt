# The command line only: each subcommand's CLI11 wiring over the libraries below (so
# tests can drive them), and the thin mains of every executable.
add_library(skyroute_app
  channel_command.cc
  cli_checks.cc
  fleet_command.cc
  info_command.cc
  mission_commands.cc
  process_cli.cc
  render_command.cc
  sweep_command.cc
  replay_command.cc
  run_export_command.cc
  security_command.cc
  train_command.cc
)
# PUBLIC: what the commands' headers show (their options); the rest is private.
target_link_libraries(skyroute_app
  PUBLIC skyroute_launcher skyroute_playback skyroute_results skyroute_transport skyroute_common
  PRIVATE skyroute_mission skyroute_fleet_learning skyroute_run_export skyroute_experiment skyroute_run_request skyroute_channel
          skyroute_run_storage skyroute_planner
          skyroute_security CLI11::CLI11
          Threads::Threads)

add_executable(skyroute main.cc)
target_link_libraries(skyroute PRIVATE skyroute_app CLI11::CLI11)

# The distributed processes: thin mains over the component node libraries; the shared
# command line is compiled into each (process_cli.cc), so they link no other command.
foreach(role world channel learner)
  add_executable(skyroute-${role} ${role}_main.cc process_cli.cc cli_checks.cc)
  target_link_libraries(skyroute-${role} PRIVATE skyroute_${role}_node CLI11::CLI11)
  # `skyroute launch` starts these, so building skyroute builds them.
  add_dependencies(skyroute skyroute-${role})
endforeach()
# A federation's learners are skyroute-learner --learner-index; its aggregator is its own.
target_link_libraries(skyroute-learner PRIVATE skyroute_federated_node)
add_executable(skyroute-aggregator aggregator_main.cc process_cli.cc cli_checks.cc)
target_link_libraries(skyroute-aggregator PRIVATE skyroute_federated_node CLI11::CLI11)
add_dependencies(skyroute skyroute-aggregator)
add_executable(skyroute-recorder recorder_main.cc process_cli.cc cli_checks.cc)
target_link_libraries(skyroute-recorder PRIVATE skyroute_recorder_node skyroute_run_storage CLI11::CLI11)
target_compile_definitions(skyroute-recorder PRIVATE SKYROUTE_VERSION="${SKYROUTE_VERSION}")
add_dependencies(skyroute skyroute-recorder)
add_executable(skyroute-render render_main.cc)
target_link_libraries(skyroute-render PRIVATE skyroute_app CLI11::CLI11)
add_dependencies(skyroute skyroute-render)
# The deep learners' module, opened by the learners of a run that names DQN or PPO.
if(TARGET skyroute_deep)
  add_dependencies(skyroute skyroute_deep)
endif()
