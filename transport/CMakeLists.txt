# DDS plumbing shared by every process: participants and endpoints from the QoS
# profile, conversions between the plain lockstep batches and the IDL types, and the
# count-and-drop handling of bad messages.
add_library(skyroute_transport
  control.cc
  dds_node.cc
  fleet_messages.cc
  heartbeat.cc
  messages.cc
  participant_security.cc
  process_node.cc
  process_options.cc
  process_roles.cc
  process_support.cc
  raw_type.cc
  run_filter.cc
  topic_selection.cc
)
target_link_libraries(skyroute_transport PUBLIC skyroute_idl skyroute_common)
skyroute_module_ready(skyroute_transport)
target_compile_definitions(skyroute_transport PRIVATE
  SKYROUTE_QOS_INSTALLED="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/skyroute_qos.xml")
# The profile file travels with the binaries.
configure_file(skyroute_qos.xml ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/skyroute_qos.xml COPYONLY)
