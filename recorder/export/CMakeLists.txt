# Run files written as other tools read them: MCAP for Foxglove (written from its
# specification, chunks compressed with zstd) and CSV for pandas and spreadsheets.
# PkgConfig::ZSTD: found in recorder/, for the run files' chunks.
add_library(skyroute_run_export mcap_writer.cc mcap_export.cc idl_types.cc cdr_decode.cc csv_export.cc)
target_link_libraries(skyroute_run_export
  PUBLIC skyroute_run_storage
  PRIVATE skyroute_idl PkgConfig::ZSTD ZLIB::ZLIB)
