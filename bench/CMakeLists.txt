add_executable(bench_training bench_training.cc)
target_link_libraries(bench_training PRIVATE skyroute_learner skyroute_channel benchmark::benchmark)
target_compile_definitions(bench_training PRIVATE SKYROUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
