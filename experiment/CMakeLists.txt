# The experiment runner: every (algorithm, seed) run of an experiment in this process,
# over worker threads, and the lockstep protocol passed by hand. No DDS.
add_library(skyroute_experiment experiment.cc in_process_run.cc lockstep_runner.cc sweep.cc)
target_link_libraries(skyroute_experiment
  PUBLIC skyroute_results skyroute_run_request skyroute_federated skyroute_learner skyroute_planner skyroute_common
  PRIVATE skyroute_channel skyroute_world Threads::Threads)
skyroute_module_ready(skyroute_experiment)
