# Unit tests per component (mirroring the source folders) and end-to-end tests of the
# command line. Every test asserts exact expected behaviour; none measures speed (that is
# bench/). Two launch tests bound a time because the time is the behaviour promised: a
# process that dies is named within 5 s (the launcher polls every 20 ms, so the bound
# holds on any load), and a hung one within 7 s (its 3 s DDS participant lease, then up
# to 2 s to SIGKILL it, plus 2 s of slack). Waits for a process to come up are polls with
# a generous limit, never a sleep that a slow machine could outrun.
include(GoogleTest)

# PROPERTIES: ctest properties of every test the suite holds (RUN_SERIAL TRUE for one
# that loads both cores, so timing-sensitive tests never share the machine with it).
function(skyroute_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    SKYROUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SKYROUTE_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    $<$<BOOL:${SKYROUTE_TORCH}>:SKYROUTE_HAVE_TORCH=1>)
  if(T_PROPERTIES)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${T_PROPERTIES})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

skyroute_test(common_test
  SOURCES common/scenario_test.cc common/geometry_test.cc common/rng_test.cc
          common/seeds_stats_test.cc common/geo_test.cc common/tower_list_test.cc
          common/file_io_test.cc common/fleet_reader_test.cc common/mission_draw_test.cc
  LIBS skyroute_common ZLIB::ZLIB)

skyroute_test(cellular_channel_test
  SOURCES cellular_channel/empirical_model_test.cc cellular_channel/ideal_disc_model_test.cc
          cellular_channel/channel_models_test.cc cellular_channel/channel_fit_test.cc
          cellular_channel/site_search_test.cc cellular_channel/link_profile_test.cc
          cellular_channel/outage_probability_test.cc cellular_channel/mobility_test.cc
          cellular_channel/shared_network_test.cc cellular_channel/leg_bounds_test.cc
  LIBS skyroute_channel)

skyroute_test(sim_world_test
  SOURCES sim_world/grid_world_test.cc sim_world/propulsion_test.cc
          sim_world/flight_energy_test.cc sim_world/outage_reward_test.cc
          sim_world/mobility_legs_test.cc
  LIBS skyroute_world skyroute_channel)

skyroute_test(planner_test
  SOURCES planner/optimal_planner_test.cc planner/shortest_path_test.cc
          planner/mobility_optimum_test.cc planner/fleet_planner_test.cc
          planner/fleet_cbs_test.cc planner/fleet_interference_test.cc
          planner/resumable_values_test.cc planner/space_time_budget_test.cc
          planner/network_instants_test.cc
  LIBS skyroute_planner skyroute_channel)

skyroute_test(learner_test
  SOURCES learner/td_learner_test.cc learner/paper_scenario_test.cc learner/altitude_test.cc
          learner/model_based_learner_test.cc learner/deep_module_test.cc
  LIBS skyroute_learner skyroute_planner skyroute_channel)

skyroute_test(fleet_learning_test
  SOURCES fleet_learning/fleet_learning_test.cc
  LIBS skyroute_fleet_learning skyroute_planner skyroute_channel)

skyroute_test(federated_test
  SOURCES federated/model_update_test.cc federated/aggregation_test.cc
          federated/federation_test.cc
  LIBS skyroute_federated skyroute_planner skyroute_channel)

# The deep learners' own code, linked in; and through the module (deep_module_test).
if(SKYROUTE_TORCH)
  skyroute_test(deep_learner_test
    SOURCES deep_learner/deep_learner_test.cc deep_learner/deep_spec_test.cc
    LIBS skyroute_deep_learners skyroute_federated skyroute_planner skyroute_channel)
  add_dependencies(learner_test skyroute_deep)
endif()

skyroute_test(gym_env_test
  SOURCES gym_env/vector_env_test.cc gym_env/fleet_env_test.cc
  LIBS skyroute_gym_env)

# The Python module (python/) through Python's unittest, with Debian's Python.
if(SKYROUTE_PYTHON)
  # test_environments.py and test_learners.py (which launches DDS runs) apart, so they
  # run side by side.
  foreach(suite Environments Learners)
    string(TOLOWER ${suite} file)
    add_test(NAME python.${suite}
      COMMAND ${Python_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/python
              -p test_${file}.py -v)
    set_tests_properties(python.${suite} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SKYROUTE_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  endforeach()
  # The PyTorch example reaches the optimum's return for its seed (exit 0), else exit 1.
  add_test(NAME python.TheDqnExampleReachesTheOptimum
    COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/dqn_torch.py --seed 1)
  set_tests_properties(python.TheDqnExampleReachesTheOptimum PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  add_test(NAME python.TheInstalledPackageImportsAndSteps
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/installed_package.sh ${CMAKE_BINARY_DIR}
            ${Python_EXECUTABLE})
  add_test(NAME python.TheRandomAgentExampleRuns
    COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/random_agent.py
            --steps 200 --png ${CMAKE_CURRENT_BINARY_DIR}/random_agent.png)
  set_tests_properties(python.TheRandomAgentExampleRuns PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
endif()

skyroute_test(results_test
  SOURCES results/run_accumulator_test.cc
  LIBS skyroute_results)

skyroute_test(experiment_test
  SOURCES experiment/lockstep_runner_test.cc experiment/sweep_test.cc
  LIBS skyroute_experiment skyroute_channel)

skyroute_test(mission_test
  SOURCES mission/route_test.cc mission/export_formats_test.cc mission/real_readers_test.cc
          mission/flight_plan_test.cc mission/fleet_plans_test.cc
  LIBS skyroute_mission skyroute_planner skyroute_channel nlohmann_json::nlohmann_json)

skyroute_test(apps_test
  SOURCES apps/train_command_test.cc apps/channel_command_test.cc apps/sweep_command_test.cc
          apps/linked_libraries_test.cc apps/fleet_command_test.cc
  LIBS skyroute_app skyroute_render nlohmann_json::nlohmann_json ${OPENCV_IMGCODECS_LIBRARY})
add_dependencies(apps_test skyroute)

# Federated training's processes, launched (the netns test below runs them across hosts).
skyroute_test(federated_launch_test
  SOURCES federated/federated_launch_test.cc
  LIBS Threads::Threads)
add_dependencies(federated_launch_test skyroute)

skyroute_test(launch_test
  SOURCES apps/launch_test.cc
  LIBS skyroute_launcher skyroute_channel Threads::Threads nlohmann_json::nlohmann_json)
# A participant of another run on the run's domain, for the stray-process test.
add_executable(stray_participant apps/stray_participant.cc)
target_link_libraries(stray_participant PRIVATE skyroute_transport)
target_include_directories(stray_participant PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(launch_test skyroute stray_participant)

# Hangs the main thread it is signalled to, in the processes the stall test starts.
add_library(hang_main_thread MODULE apps/hang_main_thread.cc)
skyroute_test(stalled_process_test
  SOURCES apps/stalled_process_test.cc
  LIBS Threads::Threads)
target_compile_definitions(stalled_process_test PRIVATE
  SKYROUTE_HANG_LIB="$<TARGET_FILE:hang_main_thread>")
add_dependencies(stalled_process_test skyroute hang_main_thread)

skyroute_test(foreign_flood_test
  SOURCES apps/foreign_flood_test.cc
  LIBS skyroute_launcher skyroute_transport Threads::Threads)
add_dependencies(foreign_flood_test skyroute)

skyroute_test(bad_messages_test
  SOURCES apps/bad_messages_test.cc
  LIBS skyroute_launcher skyroute_transport)
add_dependencies(bad_messages_test skyroute-world skyroute-channel)

# Multi-host over the Discovery Server, with network namespaces (skips without root).
add_test(NAME netns.ThreeHostsOverTheDiscoveryServerEqualOneHost
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/netns/netns_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR})
set_tests_properties(netns.ThreeHostsOverTheDiscoveryServerEqualOneHost PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# Faults on one process's link (loss, delay, reordering, a cut) through a userspace relay
# between TUN devices: this kernel has no netem.
add_executable(fault_relay netns/fault_relay.cc)
add_test(NAME netns.ARunThroughALossyDelayedOrCutLinkGivesTheSameBits
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/netns/netns_fault_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR})
# Alone: its relay and run load both cores, and a launch beside it was starved into
# "stopped making progress" (Launch.AStrayProcessOfTheSameNameDoesNotAbortTheRun, 138 s
# instead of 15 s, in a fresh-clone CI run).
set_tests_properties(netns.ARunThroughALossyDelayedOrCutLinkGivesTheSameBits PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
  COST 1000 RUN_SERIAL TRUE)
add_dependencies(fault_relay skyroute)

# Federated training across hosts: three learner hosts and an aggregator host, secured.
add_test(NAME netns.AFederationOnThreeLearnerHostsAndAnAggregatorHostSecuredEqualsOneProcess
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/netns/netns_federation_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR})
# Alone: secured handshakes beside the other secured test starved one (issue 30).
set_tests_properties(netns.AFederationOnThreeLearnerHostsAndAnAggregatorHostSecuredEqualsOneProcess PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
  RUN_SERIAL TRUE)

# DDS Security across namespaces: a stranger, an unpermitted writer, a traffic capture.
add_executable(netns_probe security/netns_probe.cc)
target_link_libraries(netns_probe PRIVATE skyroute_transport)
target_include_directories(netns_probe PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME netns.ASecuredRunAcrossHostsLetsNoStrangerInAndNothingInClear
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/netns/netns_secure_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR})
set_tests_properties(netns.ASecuredRunAcrossHostsLetsNoStrangerInAndNothingInClear PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
add_dependencies(netns_probe skyroute)

find_package(SQLite3 REQUIRED)
skyroute_test(recorder_test
  SOURCES recorder/sqlite_run_storage_test.cc recorder/mcap_writer_test.cc
          recorder/idl_types_test.cc recorder/threaded_run_writer_test.cc
  LIBS skyroute_run_storage skyroute_run_export skyroute_transport SQLite::SQLite3 ZLIB::ZLIB)
skyroute_test(run_file_test
  SOURCES recorder/run_file_test.cc
  LIBS skyroute_playback skyroute_run_storage)
add_dependencies(run_file_test skyroute)

skyroute_test(security_test
  SOURCES security/security_init_test.cc security/secured_participant_test.cc
          security/secured_process_test.cc
  LIBS skyroute_security skyroute_launcher)
add_dependencies(security_test skyroute)

skyroute_test(recorder_node_test
  SOURCES recorder/recorder_node_test.cc
  LIBS skyroute_recorder_node skyroute_launcher)

skyroute_test(recording_test
  SOURCES recorder/recorder_test.cc
  LIBS skyroute_launcher skyroute_transport nlohmann_json::nlohmann_json SQLite::SQLite3 Threads::Threads)
add_dependencies(recording_test skyroute)
find_package(ZLIB REQUIRED)
skyroute_test(replay_test
  SOURCES recorder/replay_test.cc
  LIBS skyroute_launcher skyroute_run_storage skyroute_transport SQLite::SQLite3 Threads::Threads)
add_dependencies(replay_test skyroute)

# The figures are read back with OpenCV's imgcodecs, a PNG reader not ours.
skyroute_test(viz_render_test
  SOURCES viz_render/render_test.cc viz_render/png_writer_test.cc
          viz_render/matrix_figure_test.cc
  LIBS skyroute_render skyroute_channel ${OPENCV_IMGCODECS_LIBRARY})

skyroute_test(render_command_test
  SOURCES apps/render_command_test.cc
  LIBS skyroute_render skyroute_launcher ${OPENCV_IMGCODECS_LIBRARY})
add_dependencies(render_command_test skyroute)

skyroute_test(mission_commands_test
  SOURCES apps/mission_commands_test.cc
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(mission_commands_test skyroute)

skyroute_test(run_export_test
  SOURCES apps/run_export_test.cc
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(run_export_test skyroute)

# The fit against the real measurements, when this machine has them (skips otherwise).
add_test(NAME validation.EmpiricalFitMeetsTheRmseBoundOnTheSuburbanData
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/validate-channel-fit.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(validation.EmpiricalFitMeetsTheRmseBoundOnTheSuburbanData PROPERTIES SKIP_RETURN_CODE 77)

# The layer rule of docs/architecture.md over every #include of the tree.
skyroute_test(architecture_test
  SOURCES architecture/layers_test.cc
  LIBS)

skyroute_test(launcher_test
  SOURCES launcher/heartbeat_watch_test.cc launcher/run_watch_test.cc
  LIBS skyroute_launcher)

skyroute_test(transport_test
  SOURCES transport/run_filter_test.cc transport/policy_message_test.cc transport/run_message_test.cc
          transport/outage_message_test.cc transport/topic_selection_test.cc
          transport/fleet_message_test.cc
  LIBS skyroute_transport)

# ns-3 3.37 (libns3-dev) checks our channel models and handovers against its own; the
# tests skip, saying why, where it is not installed.
# Through pkg-config: Debian's ns3Config.cmake names helper programs the package does
# not install, and fails. Its .pc files' -I/usr\; is not used (the headers are in
# /usr/include/ns3, found by default).
find_package(PkgConfig REQUIRED)
pkg_check_modules(NS3 QUIET ns3-propagation ns3-mobility ns3-core)
pkg_check_modules(NS3_LTE QUIET ns3-lte ns3-internet ns3-point-to-point)
skyroute_test(ns3_test
  SOURCES ns3/ns3_path_loss_test.cc
  LIBS skyroute_channel)
if(NS3_FOUND)
  target_link_libraries(ns3_test PRIVATE ${NS3_LIBRARIES})
  target_compile_definitions(ns3_test PRIVATE SKYROUTE_HAVE_NS3)
endif()
skyroute_test(ns3_lte_test
  SOURCES ns3/ns3_handover_test.cc $<$<BOOL:${NS3_LTE_FOUND}>:ns3/ns3_lte_flight.cc>
  LIBS skyroute_channel
  PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
if(NS3_LTE_FOUND)
  target_link_libraries(ns3_lte_test PRIVATE ${NS3_LTE_LIBRARIES} ${NS3_LIBRARIES})
  target_compile_definitions(ns3_lte_test PRIVATE SKYROUTE_HAVE_NS3)
endif()
