# The results of a run as people and scripts read them: what a run produced
# (RunContents), Table II as one model with its writers, the result files, and the
# run's figures drawn through viz_render.
add_library(skyroute_results run_contents.cc table.cc result_files.cc run_figures.cc run_report.cc
  run_accumulator.cc sweep_table.cc json_input.cc fleet_table.cc fleet_figures.cc)
target_link_libraries(skyroute_results
  PUBLIC skyroute_planner skyroute_channel skyroute_world skyroute_render skyroute_common
         nlohmann_json::nlohmann_json)
skyroute_module_ready(skyroute_results)
