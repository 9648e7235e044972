# The Python module `skyroute` (issue 33): the package's Python files and the compiled
# _skyroute (pybind11) side by side in build/python/skyroute, so that
# PYTHONPATH=build/python imports it from the build tree; `cmake --install` puts the
# package into SKYROUTE_PYTHON_INSTALL_DIR.
# Debian's Python, whose numpy and torch the module and its tests use, unless told
# otherwise (a python3 earlier on PATH, pyenv's say, may have neither).
if(EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

set(SKYROUTE_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/skyroute)
# NO_EXTRAS: no link-time optimisation (its serial LTRANS warns), the symbols still hidden.
# The processes' shared command line is compiled in, as into each process's main.
pybind11_add_module(_skyroute MODULE NO_EXTRAS bindings.cc python_learner.cc
  ${PROJECT_SOURCE_DIR}/apps/process_cli.cc ${PROJECT_SOURCE_DIR}/apps/cli_checks.cc)
set_target_properties(_skyroute PROPERTIES CXX_VISIBILITY_PRESET hidden)
target_link_libraries(_skyroute PRIVATE skyroute_gym_env skyroute_planner skyroute_results
  skyroute_learner_node skyroute_experiment skyroute_run_request CLI11::CLI11)
set_target_properties(_skyroute PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SKYROUTE_PYTHON_PACKAGE_DIR})

set(SKYROUTE_PYTHON_FILES __init__.py fleet.py learners.py results.py spaces.py)
foreach(file ${SKYROUTE_PYTHON_FILES})
  configure_file(skyroute/${file} ${SKYROUTE_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()
configure_file(skyroute/_paths.py.in ${SKYROUTE_PYTHON_PACKAGE_DIR}/_paths.py @ONLY)
# The QoS profiles travel with the package, as with the binaries: a learner process
# started from Python (skyroute.LearnerNode) reads them from beside the package.
configure_file(${PROJECT_SOURCE_DIR}/transport/skyroute_qos.xml
               ${SKYROUTE_PYTHON_PACKAGE_DIR}/skyroute_qos.xml COPYONLY)

set(SKYROUTE_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the Python package skyroute (relative to the prefix)")
install(TARGETS _skyroute LIBRARY DESTINATION ${SKYROUTE_PYTHON_INSTALL_DIR}/skyroute)
list(TRANSFORM SKYROUTE_PYTHON_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/skyroute/)
install(FILES ${SKYROUTE_PYTHON_FILES} ${PROJECT_SOURCE_DIR}/transport/skyroute_qos.xml
        DESTINATION ${SKYROUTE_PYTHON_INSTALL_DIR}/skyroute)
# The scenario files beside the package, for the registered environment ids.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/
        DESTINATION ${SKYROUTE_PYTHON_INSTALL_DIR}/skyroute/scenarios)
