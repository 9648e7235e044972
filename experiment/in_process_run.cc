#include "experiment/in_process_run.h"

#include <ostream>

#include "experiment/experiment.h"

namespace skyroute {

InProcessRun::InProcessRun(RunRequest request, InProcessSettings settings)
    : request_(std::move(request)), settings_(settings) {}

void InProcessRun::announce(std::ostream& out, bool progress) const {
  if (progress)
    for (const std::string& note : request_.scenario.placement_notes)
      out << "placed: " << note << "\n";
  if (settings_.progress || request_.memoryWorthStating())
    out << "memory: " << request_.memoryNote() << "\n";
}

Experiment InProcessRun::run(std::ostream& progress_out) const {
  ExperimentOptions options;
  options.algorithms = request_.algorithms;
  options.seeds = request_.seeds;
  options.jobs = settings_.jobs;
  options.progress = settings_.progress;
  const RadioMap radio = buildRadioMap(request_.scenario, *request_.model);
  return runExperiment(request_.scenario, radio, request_.model->name(), options, progress_out);
}

}  // namespace skyroute
