# Storage of run files (SQLite, no DDS) and the recorder process around it (DDS, no SQL).
find_package(SQLite3 REQUIRED)
find_package(ZLIB REQUIRED)
add_library(skyroute_run_storage sqlite_run_storage.cc)
target_include_directories(skyroute_run_storage PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skyroute_run_storage PRIVATE SQLite::SQLite3 ZLIB::ZLIB)

# The version of the binaries, stored in every run file.
execute_process(COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE SKYROUTE_GIT_DESCRIBE
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SKYROUTE_GIT_DESCRIBE)
  set(SKYROUTE_GIT_DESCRIBE "unknown")
endif()

add_library(skyroute_recorder_node recorder_node.cc)
target_link_libraries(skyroute_recorder_node PUBLIC skyroute_run_storage skyroute_transport)
target_compile_definitions(skyroute_recorder_node PRIVATE
  SKYROUTE_VERSION="${PROJECT_VERSION}-${SKYROUTE_GIT_DESCRIBE}")
