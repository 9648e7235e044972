#include "python/python_learner.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "apps/process_cli.h"
#include "common/error.h"
#include "common/file_io.h"
#include "experiment/in_process_run.h"
#include "learner/algorithms.h"
#include "learner/deep_inputs.h"
#include "learner/node/learner_node.h"
#include "results/run_report.h"
#include "run_request/run_request.h"

namespace py = pybind11;

namespace skyroute {
namespace {

// A Python object shared by C++ owners that may run without the GIL (the learner
// process's loop, the in-process run's workers): copies count in C++, the last one
// drops the Python reference holding the GIL.
using SharedObject = std::shared_ptr<py::object>;
SharedObject share(py::object object) {
  return SharedObject(new py::object(std::move(object)), [](py::object* o) {
    const py::gil_scoped_acquire gil;
    delete o;
  });
}

// What the learner's constructor is given (docs/python.md, "A learner in Python").
py::object setupOf(const std::string& name, const LearnerSetup& s, const DeepInputs& inputs) {
  py::array_t<float> low(inputs.size()), high(inputs.size());
  inputs.bounds(low.mutable_data(), high.mutable_data());
  const LearningSpec& learning = s.scenario.learning;
  return py::module_::import("types").attr("SimpleNamespace")(
      py::arg("name") = name, py::arg("seed") = s.seed, py::arg("envs") = s.envs,
      py::arg("action_count") = s.world.actionCount(), py::arg("observation_size") = inputs.size(),
      py::arg("observation_low") = low, py::arg("observation_high") = high,
      py::arg("grid_shape") = py::make_tuple(s.scenario.grid.cols(), s.scenario.grid.rows()),
      py::arg("world_states") = s.world.stateCount(), py::arg("episodes") = learning.episodes,
      py::arg("alpha") = learning.alpha, py::arg("gamma") = learning.gamma,
      py::arg("epsilon_start") = learning.epsilon.start,
      py::arg("epsilon_end") = learning.epsilon.end,
      py::arg("epsilon_decay_episodes") = learning.epsilon.decay_episodes,
      py::arg("scenario") = s.scenario.source_file);
}

// A learner answers its environments one call each, or all of a tick in one (act).
const std::vector<const char*> kEachMethods = {"begin_episode", "observe", "greedy_action"};
const std::vector<const char*> kTogetherMethods = {"act", "greedy_action"};

class PythonLearner : public Learner {
 public:
  PythonLearner(std::string name, const LearnerSetup& s, const py::object& factory)
      : name_(std::move(name)),
        inputs_(s.scenario, s.world.stateCount(), s.world.actionCount()),
        envs_(s.envs),
        actions_(s.world.actionCount()),
        world_states_(s.world.stateCount()) {
    const py::gil_scoped_acquire gil;
    learner_ =
        share(guarded("its constructor", [&] { return factory(setupOf(name_, s, inputs_)); }));
    together_ = py::hasattr(*learner_, "act");
    for (const char* method : together_ ? kTogetherMethods : kEachMethods)
      if (!py::hasattr(*learner_, method))
        throw UsageError("learner '" + name_ + "': the Python object has no method " + method);
  }

  bool answersTogether() const override { return together_; }

  // act(observations, rewards, terminations, truncations, starts, episodes): one row per
  // environment; an idle one's row is zeros with episode -1.
  std::vector<int> answerTogether(const std::vector<const EnvTick*>& ticks) override {
    const py::gil_scoped_acquire gil;
    const auto rows = static_cast<py::ssize_t>(ticks.size());
    py::array_t<float> observations({rows, static_cast<py::ssize_t>(inputs_.size())});
    py::array_t<double> rewards(rows);
    py::array_t<bool> terminations(rows), truncations(rows), starts(rows);
    py::array_t<std::int64_t> episodes(rows);
    std::fill_n(observations.mutable_data(), observations.size(), 0.0f);
    for (py::ssize_t i = 0; i < rows; ++i) {
      const EnvTick* t = ticks[static_cast<std::size_t>(i)];
      if (t) inputs_.encode(t->observation, observations.mutable_data(i, 0));
      rewards.mutable_at(i) = t ? t->reward : 0.0;
      terminations.mutable_at(i) = t && t->terminated;
      truncations.mutable_at(i) = t && t->truncated;
      starts.mutable_at(i) = t && t->begins;
      episodes.mutable_at(i) = t ? t->episode : -1;
    }
    const py::object answer = guarded("act", [&] {
      return learner_->attr("act")(observations, rewards, terminations, truncations, starts,
                                   episodes);
    });
    return checkedActions(answer, ticks);
  }

  int envs() const override { return envs_; }

  int beginEpisode(int env, int episode, const Observation& first) override {
    const py::gil_scoped_acquire gil;
    return action("begin_episode", [&] {
      return learner_->attr("begin_episode")(env, episode, observation(first));
    });
  }

  int observe(int env, double reward, const Observation& next, bool terminated,
              bool truncated) override {
    const py::gil_scoped_acquire gil;
    const bool over = terminated || truncated;
    const py::object answer = guarded("observe", [&] {
      return learner_->attr("observe")(env, reward, observation(next), terminated, truncated);
    });
    // At the end what it answers is not an action: the episode is over.
    return over ? -1 : checkedAction("observe", answer);
  }

  int greedyAction(const Observation& o) const override {
    const py::gil_scoped_acquire gil;
    return action("greedy_action", [&] { return learner_->attr("greedy_action")(observation(o)); });
  }

  double explorationRate(int env) const override {
    const py::gil_scoped_acquire gil;
    if (!py::hasattr(*learner_, "exploration_rate")) return 0.0;
    return guarded("exploration_rate", [&] { return learner_->attr("exploration_rate")(env); })
        .cast<double>();
  }

  std::vector<double> stateValues() const override {
    const py::gil_scoped_acquire gil;
    if (!py::hasattr(*learner_, "state_values")) return {};
    const py::object values =
        guarded("state_values", [&] { return learner_->attr("state_values")(); });
    if (values.is_none()) return {};
    auto out = values.cast<std::vector<double>>();
    if (out.size() != static_cast<std::size_t>(world_states_))
      throw ComponentFailure(
          "learner '" + name_ + "': state_values gave " + std::to_string(out.size()) +
          " values, expected one per world state (" + std::to_string(world_states_) + ")");
    return out;
  }

  std::uint64_t memoryBytes() const override { return 0; }  // Python's, not counted here

 private:
  py::array_t<float> observation(const Observation& o) const {
    py::array_t<float> out(inputs_.size());
    inputs_.encode(o, out.mutable_data());
    return out;
  }

  // A Python exception ends the process with the learner's name and Python's message.
  template <class Call>
  py::object guarded(const char* what, Call&& call) const {
    try {
      return call();
    } catch (py::error_already_set& e) {
      throw ComponentFailure("learner '" + name_ + "' raised in " + what + ": " + e.what());
    }
  }

  template <class Call>
  int action(const char* what, Call&& call) const {
    return checkedAction(what, guarded(what, call));
  }

  // act's answers: an action for every environment whose episode goes on, -1 where it
  // ended, 0 for the idle (not used).
  std::vector<int> checkedActions(const py::object& answer,
                                  const std::vector<const EnvTick*>& ticks) const {
    const py::array actions = py::array::ensure(answer);
    const char kind = actions ? actions.dtype().kind() : '?';
    if (!actions || (kind != 'i' && kind != 'u') || actions.ndim() != 1 ||
        actions.shape(0) != static_cast<py::ssize_t>(ticks.size()))
      throw ComponentFailure("learner '" + name_ + "': act returned " +
                             quotedExcerpt(std::string(py::repr(answer))) + ", not " +
                             std::to_string(ticks.size()) + " integer actions");
    const auto values = py::array_t<long long>::ensure(actions);
    std::vector<int> out(ticks.size(), 0);
    for (std::size_t i = 0; i < ticks.size(); ++i) {
      const EnvTick* t = ticks[i];
      if (!t) continue;
      if (!t->begins && (t->terminated || t->truncated)) {
        out[i] = -1;
        continue;
      }
      const long long a = values.at(static_cast<py::ssize_t>(i));
      if (a < 0 || a >= actions_)
        throw ComponentFailure("learner '" + name_ + "': act returned " + std::to_string(a) +
                               " for environment " + std::to_string(i) + ", not an action in 0.." +
                               std::to_string(actions_ - 1));
      out[i] = static_cast<int>(a);
    }
    return out;
  }

  int checkedAction(const char* what, const py::object& answer) const {
    // operator.index's rule (ints and numpy integers, not floats), without a module
    // lookup on every step.
    long long a = -1;
    if (PyObject* index = PyNumber_Index(answer.ptr())) {
      a = PyLong_AsLongLong(index);
      Py_DECREF(index);
    }
    if (PyErr_Occurred()) {
      PyErr_Clear();
      a = -1;
    }
    if (a < 0 || a >= actions_)
      throw ComponentFailure("learner '" + name_ + "': " + what + " returned " +
                             std::string(py::repr(answer)) + ", not an action in 0.." +
                             std::to_string(actions_ - 1));
    return static_cast<int>(a);
  }

  std::string name_;
  DeepInputs inputs_;
  int envs_;
  int actions_;
  int world_states_;
  bool together_ = false;
  SharedObject learner_;
};

void registerPythonLearner(const std::string& name, py::object factory) {
  if (!PyCallable_Check(factory.ptr()))
    throw py::type_error("learner '" + name + "': the factory must be callable (a class)");
  const SharedObject shared = share(std::move(factory));
  registerLearner(name, [name, shared](const LearnerSetup& setup) {
    return std::make_unique<PythonLearner>(name, setup, *shared);
  });
}

// skyroute-learner's command line and loop, with the learners registered here.
int learnerProcessMain(std::vector<std::string> args) {
  CLI::App app{
      "A skyroute learner process (as skyroute-learner) whose --algo may name the learners "
      "this Python program registered (skyroute.LearnerNode); `skyroute launch "
      "--learner-exe` starts it"};
  ProcessOptions options;
  addProcessOptions(app, options, true);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  const py::gil_scoped_release no_gil;
  return runProcessMain("skyroute-learner", static_cast<int>(argv.size()), argv.data(), app,
                        options, [](const auto& o) { return LearnerNode(o).run(); });
}

// `skyroute train --inproc` with the learners registered here; the exit status.
int train(const std::string& scenario, const std::string& algorithms, const std::string& seeds,
          int parallel_envs, const std::string& out, const std::string& figures, int jobs) {
  const py::gil_scoped_release no_gil;
  InProcessSettings settings;
  settings.jobs = jobs;
  const InProcessRun run(requestRun(RunAsked{scenario, algorithms, seeds, parallel_envs}),
                         settings);
  if (!out.empty()) checkOutputDirectory(out, "out");
  if (!figures.empty()) checkOutputDirectory(figures, "figures");
  const Experiment experiment = run.run(std::cerr);
  ReportOptions report;
  report.out = out;
  report.figures = figures;
  report.quiet = true;
  const RunRequest& request = run.request();
  return reportExperiment(request.scenario, *request.model, experiment, request.algorithms,
                          request.seeds, report, std::cout, std::cerr);
}

}  // namespace

void addLearnerBindings(py::module_& m) {
  m.def("register_learner", &registerPythonLearner, py::arg("name"), py::arg("factory"));
  m.def("clear_learners", &clearRegisteredLearners);
  m.def("learner_process_main", &learnerProcessMain, py::arg("argv"));
  m.def("train", &train, py::arg("scenario"), py::arg("algorithms"), py::arg("seeds"),
        py::arg("parallel_envs"), py::arg("out"), py::arg("figures"), py::arg("jobs"));
  // What the registered factories hold goes while Python still runs.
  py::module_::import("atexit").attr("register")(py::cpp_function(&clearRegisteredLearners));
}

}  // namespace skyroute
