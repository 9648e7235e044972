add_executable(bench_training bench_training.cc)
target_link_libraries(bench_training PRIVATE skyroute_experiment skyroute_planner skyroute_learner skyroute_channel benchmark::benchmark)
target_compile_definitions(bench_training PRIVATE SKYROUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_lockstep bench_lockstep.cc)
target_link_libraries(bench_lockstep PRIVATE skyroute_launcher skyroute_security skyroute_transport)
target_compile_definitions(bench_lockstep PRIVATE SKYROUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(bench_lockstep skyroute-world skyroute-channel)

add_executable(bench_codec bench_codec.cc)
target_link_libraries(bench_codec PRIVATE skyroute_transport skyroute_channel skyroute_world benchmark::benchmark)
target_compile_definitions(bench_codec PRIVATE SKYROUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_storage bench_storage.cc)
target_link_libraries(bench_storage PRIVATE skyroute_run_storage benchmark::benchmark)

add_executable(bench_render bench_render.cc)
target_link_libraries(bench_render PRIVATE skyroute_planner skyroute_render skyroute_learner skyroute_channel benchmark::benchmark)
target_compile_definitions(bench_render PRIVATE SKYROUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_tower_list bench_tower_list.cc)
target_link_libraries(bench_tower_list PRIVATE skyroute_common ZLIB::ZLIB CLI11::CLI11)

add_executable(bench_optimum bench_optimum.cc)
target_link_libraries(bench_optimum PRIVATE skyroute_planner skyroute_learner skyroute_channel CLI11::CLI11)

add_executable(bench_city_scale bench_city_scale.cc)
target_link_libraries(bench_city_scale PRIVATE skyroute_planner skyroute_results skyroute_render skyroute_learner skyroute_channel CLI11::CLI11)
add_dependencies(bench_city_scale skyroute)

add_executable(bench_federated bench_federated.cc)
target_link_libraries(bench_federated PRIVATE skyroute_federated skyroute_planner skyroute_channel CLI11::CLI11)
target_compile_definitions(bench_federated PRIVATE SKYROUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_generalisation bench_generalisation.cc)
target_link_libraries(bench_generalisation PRIVATE skyroute_federated skyroute_planner skyroute_channel CLI11::CLI11)
target_compile_definitions(bench_generalisation PRIVATE SKYROUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_learners bench_learners.cc)
target_link_libraries(bench_learners PRIVATE skyroute_planner skyroute_learner skyroute_channel CLI11::CLI11)
target_compile_definitions(bench_learners PRIVATE SKYROUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_fleet bench_fleet.cc)
target_link_libraries(bench_fleet PRIVATE skyroute_planner skyroute_channel CLI11::CLI11)

add_executable(bench_gym_env bench_gym_env.cc)
target_link_libraries(bench_gym_env PRIVATE skyroute_gym_env CLI11::CLI11)
target_compile_definitions(bench_gym_env PRIVATE SKYROUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_fleet_flight bench_fleet_flight.cc)
target_link_libraries(bench_fleet_flight PRIVATE skyroute_launcher skyroute_planner skyroute_channel CLI11::CLI11)
add_dependencies(bench_fleet_flight skyroute-world skyroute-channel)
