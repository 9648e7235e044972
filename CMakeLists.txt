cmake_minimum_required(VERSION 3.22)
project(skyroute VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# SKYROUTE_SANITIZE=address,undefined (or thread) builds everything with the sanitizers:
# `make test SANITIZE=address,undefined` runs the suite so, in a build tree of its own.
set(SKYROUTE_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
if(SKYROUTE_SANITIZE)
  add_compile_options(-fsanitize=${SKYROUTE_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SKYROUTE_SANITIZE})
endif()

# SKYROUTE_FUZZ=ON (clang): the libFuzzer targets of fuzz/, every library instrumented
# for coverage and built with ASan and UBSan (`make fuzz`, `make fuzz-corpus`).
option(SKYROUTE_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(SKYROUTE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SKYROUTE_FUZZ needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings on and clean for every target of the project.
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

find_package(PROJ REQUIRED CONFIG)
find_package(ZLIB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

# The deep learners (deep_learner/dqn_learner.h, deep_learner/ppo_learner.h) on Debian's libtorch.
# Off by default in the sanitizer and fuzz trees: libtorch is not built with the
# sanitizers, and those trees check the project's own code.
if(SKYROUTE_SANITIZE OR SKYROUTE_FUZZ)
  set(SKYROUTE_TORCH_DEFAULT OFF)
else()
  set(SKYROUTE_TORCH_DEFAULT ON)
endif()
option(SKYROUTE_TORCH "Build the deep learners (DQN, PPO) with libtorch" ${SKYROUTE_TORCH_DEFAULT})
if(SKYROUTE_TORCH)
  find_package(Torch REQUIRED CONFIG)
endif()

# The Python module (python/, issue 33). Off in the sanitizer and fuzz trees, as the
# deep learners: Python is not built with the sanitizers.
option(SKYROUTE_PYTHON "Build the Python module skyroute (pybind11)" ${SKYROUTE_TORCH_DEFAULT})

# The static libraries that the deep learners' module links into a shared object are
# compiled position-independent; -fno-semantic-interposition keeps their calls inlined
# as in the programs (what is inlined never changes a result: no FMA contraction in
# ISO C++ mode).
function(skyroute_module_ready target)
  if(SKYROUTE_TORCH OR SKYROUTE_PYTHON)
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -fno-semantic-interposition)
    endif()
  endif()
endfunction()

# The version of the binaries, stored in every run file.
execute_process(COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE SKYROUTE_GIT_DESCRIBE
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SKYROUTE_GIT_DESCRIBE)
  set(SKYROUTE_GIT_DESCRIBE "unknown")
endif()
set(SKYROUTE_VERSION "${PROJECT_VERSION}-${SKYROUTE_GIT_DESCRIBE}")

add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(cellular_channel)
add_subdirectory(sim_world)
add_subdirectory(planner)
add_subdirectory(learner)
if(SKYROUTE_TORCH)
  add_subdirectory(deep_learner)
endif()
add_subdirectory(run_request)
add_subdirectory(federated)
add_subdirectory(fleet_learning)
add_subdirectory(transport)
add_subdirectory(recorder)
add_subdirectory(security)
add_subdirectory(viz_render)
add_subdirectory(results)
add_subdirectory(experiment)
add_subdirectory(launcher)
add_subdirectory(mission)
add_subdirectory(gym_env)
if(SKYROUTE_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(apps)
add_subdirectory(bench)
if(SKYROUTE_FUZZ)
  add_subdirectory(fuzz)
endif()

enable_testing()
add_subdirectory(tests)
