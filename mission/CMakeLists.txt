# Flight plans out and in: a route of a run as QGroundControl / MAVLink missions,
# GeoJSON and KML; a mission made elsewhere flown through the coverage (`evaluate`).
add_library(skyroute_mission
  evaluation.cc
  evaluation_figure.cc
  export_formats.cc
  flight_plan.cc
  flight_schedule.cc
  fleet_evaluation.cc
  fleet_plans.cc
  geo_formats.cc
  mission_document.cc
  plan_formats.cc
  route.cc
  route_choice.cc
)
target_link_libraries(skyroute_mission
  PUBLIC skyroute_results skyroute_channel skyroute_common nlohmann_json::nlohmann_json
  PUBLIC skyroute_planner PRIVATE skyroute_world skyroute_render)
