// Learners written in Python (issue 33): a Python object behind the Learner interface
// of learner/learner.h, registered by name (registerLearner), so the lockstep, the
// learning curves, the greedy paths and the result files are the C++ learners' own,
// in this process (skyroute.train) and as the learner process of a launched run
// (skyroute.LearnerNode, `launch --learner-exe`). The object sees the observations of
// skyroute.make_vector (learner/deep_inputs.h) and answers with action indices.
#pragma once

#include <pybind11/pybind11.h>

namespace skyroute {

// learner_process_main(argv), register_learner(name, factory), clear_learners() and
// train(...) on the module `_skyroute`.
void addLearnerBindings(pybind11::module_& m);

}  // namespace skyroute
