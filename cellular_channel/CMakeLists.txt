add_library(skyroute_channel
  channel_factory.cc
  channel_fit.cc
  coverage_sampler.cc
  interference.cc
  empirical_disc_model.cc
  empirical_fit_model.cc
  empirical_model.cc
  handover.cc
  leg_bounds.cc
  mobility.cc
  mobility_legs.cc
  link_profile.cc
  outage_probability.cc
  ideal_disc_model.cc
  link_responder.cc
  measured_map_model.cc
  radio_map_builder.cc
  shadowing.cc
  shared_network.cc
  added_uav.cc
  site_search.cc
  tr36777_model.cc
)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(skyroute_channel PUBLIC skyroute_common PRIVATE Eigen3::Eigen Threads::Threads)
skyroute_module_ready(skyroute_channel)

add_subdirectory(node)
