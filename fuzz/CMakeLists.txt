# libFuzzer targets (-DSKYROUTE_FUZZ=ON, clang only: `make fuzz`, `make fuzz-corpus`).
# Each links the library whose reader it feeds; the whole tree is built with
# -fsanitize=fuzzer-no-link plus ASan and UBSan (top-level CMakeLists.txt), the targets
# with -fsanitize=fuzzer. Seed and regression inputs live in fuzz/corpus/<target>/.
set(SKYROUTE_FUZZ_TARGETS fuzz_scenario fuzz_fit_csv fuzz_drive_test_log fuzz_run_file
    fuzz_messages fuzz_tower_list fuzz_flight_plan PARENT_SCOPE)

function(skyroute_fuzz_target name)
  add_executable(${name} ${name}.cc)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

skyroute_fuzz_target(fuzz_scenario skyroute_common)
skyroute_fuzz_target(fuzz_fit_csv skyroute_channel)
skyroute_fuzz_target(fuzz_drive_test_log skyroute_channel)
skyroute_fuzz_target(fuzz_run_file skyroute_playback skyroute_run_storage)
skyroute_fuzz_target(fuzz_messages skyroute_transport skyroute_run_export)
skyroute_fuzz_target(fuzz_tower_list skyroute_common)
skyroute_fuzz_target(fuzz_flight_plan skyroute_mission)
add_custom_target(fuzz_targets DEPENDS fuzz_scenario fuzz_fit_csv fuzz_drive_test_log
                                       fuzz_run_file fuzz_messages fuzz_tower_list fuzz_flight_plan)
