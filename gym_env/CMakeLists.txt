# The environments with Gymnasium's semantics, stepped in C++ (vector_env.h), and their
# picture (env_figure.h); a scenario's fleet as a multi-agent one (fleet_env.h): what the Python module (python/) wraps.
add_library(skyroute_gym_env vector_env.cc env_figure.cc fleet_env.cc)
target_link_libraries(skyroute_gym_env
  PUBLIC skyroute_planner skyroute_learner skyroute_channel skyroute_render skyroute_world)
skyroute_module_ready(skyroute_gym_env)
