# Storage of run files (SQLite, no DDS) and the recorder process around it (DDS, no SQL).
find_package(SQLite3 REQUIRED)
add_library(skyroute_run_storage sqlite_run_storage.cc)
target_include_directories(skyroute_run_storage PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skyroute_run_storage PRIVATE SQLite::SQLite3)
