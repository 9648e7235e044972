# Runs read back: decoding a run file, playing it on DDS, resimulating it. Through the
# RunReader interface, so any storage that implements it plays.
add_library(skyroute_playback run_file.cc player.cc resimulation.cc)
target_link_libraries(skyroute_playback
  PUBLIC skyroute_run_storage skyroute_results skyroute_transport
  PRIVATE skyroute_world skyroute_channel)
