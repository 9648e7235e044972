add_library(skyroute_channel
  channel_factory.cc
  empirical_model.cc
  link_responder.cc
  radio_map_builder.cc
)
target_link_libraries(skyroute_channel PUBLIC skyroute_common)
