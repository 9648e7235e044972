# Run files: their storage (SQLite, no DDS) here; the recorder process around it (DDS, no
# SQL) in node/; reading runs back, playing and resimulating them in playback/.
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
add_library(skyroute_run_storage sample_chunk.cc sqlite_run_reader.cc sqlite_run_storage.cc
            sqlite_statement.cc threaded_run_writer.cc)
target_link_libraries(skyroute_run_storage PUBLIC skyroute_common Threads::Threads)
target_link_libraries(skyroute_run_storage PRIVATE SQLite::SQLite3 ZLIB::ZLIB PkgConfig::ZSTD)

add_subdirectory(node)
add_subdirectory(playback)
add_subdirectory(export)
