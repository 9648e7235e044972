// The compiled half of the Python module `skyroute` (python/skyroute/__init__.py is the
// other): the environments of gym_env/vector_env.h over numpy arrays, and learners
// written in Python (python/python_learner.h). Observations,
// rewards and flags are written by C++ straight into the arrays returned, no copy
// after. Bad input raises ValueError (TypeError for a wrong dtype) with the message the
// command line prints.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "cellular_channel/channel_model.h"
#include "common/error.h"
#include "common/scenario.h"
#include "gym_env/env_figure.h"
#include "gym_env/fleet_env.h"
#include "gym_env/vector_env.h"
#include "planner/exact_optimum.h"
#include "python/python_learner.h"
#include "results/table.h"
#include "sim_world/rollout.h"

namespace py = pybind11;

namespace skyroute {
namespace {

// A scenario file read, its channel model and radio map: what an environment stands on,
// kept where the environment's references to them stay valid.
struct LoadedScenario {
  explicit LoadedScenario(const std::string& path)
      : scenario(std::make_unique<Scenario>(loadScenario(path))),
        model(makeChannelModel(*scenario)),
        radio(std::make_unique<RadioMap>(buildRadioMap(*scenario, *model))) {}
  std::unique_ptr<Scenario> scenario;
  std::unique_ptr<ChannelModel> model;
  std::unique_ptr<RadioMap> radio;
};

// What both environments give Python alike: their observation bounds, a reset into a
// new array, and a step into new arrays (rows: environments or agents).
template <class Env>
py::tuple boundsOf(const Env& env) {
  py::array_t<float> low(env.observationSize()), high(env.observationSize());
  env.observationBounds(low.mutable_data(), high.mutable_data());
  return py::make_tuple(low, high);
}

template <class Env>
py::array_t<float> resetOf(Env& env, py::ssize_t rows, std::optional<std::uint64_t> seed) {
  py::array_t<float> observations({rows, static_cast<py::ssize_t>(env.observationSize())});
  env.reset(seed, observations.mutable_data());
  return observations;
}

template <class Env>
py::tuple stepOf(Env& env, py::ssize_t rows, const std::int64_t* actions) {
  py::array_t<float> observations({rows, static_cast<py::ssize_t>(env.observationSize())});
  py::array_t<double> rewards(rows);
  py::array_t<bool> terminated(rows), truncated(rows);
  env.step(actions, observations.mutable_data(), rewards.mutable_data(),
           reinterpret_cast<std::uint8_t*>(terminated.mutable_data()),
           reinterpret_cast<std::uint8_t*>(truncated.mutable_data()));
  return py::make_tuple(observations, rewards, terminated, truncated);
}

// The environments of a scenario, owned with it.
class PythonVectorEnv {
 public:
  PythonVectorEnv(const std::string& scenario_path, int num_envs, std::uint64_t seed,
                  bool autoreset)
      : loaded_(scenario_path),
        scenario_(*loaded_.scenario),
        env_(scenario_, *loaded_.radio, num_envs, seed, autoreset) {}

  int numEnvs() const { return env_.numEnvs(); }
  int observationSize() const { return env_.observationSize(); }
  int actionCount() const { return env_.actionCount(); }
  std::string name() const { return scenario_.name; }
  py::tuple gridShape() const {
    return py::make_tuple(scenario_.grid.cols(), scenario_.grid.rows());
  }
  py::tuple bounds() const { return boundsOf(env_); }
  py::array_t<float> reset(std::optional<std::uint64_t> seed) {
    return resetOf(env_, numEnvs(), seed);
  }

  // The map with the first environments' paths this episode, RGB (height, width, 3).
  py::array_t<std::uint8_t> render() {
    if (!figure_) figure_ = std::make_unique<EnvFigure>(scenario_, *loaded_.model);
    const cv::Mat image = figure_->draw(env_.trails());
    py::array_t<std::uint8_t> rgb({image.rows, image.cols, 3});
    for (int row = 0; row < image.rows; ++row)
      std::copy(image.ptr<std::uint8_t>(row), image.ptr<std::uint8_t>(row) + 3 * image.cols,
                rgb.mutable_data(row, 0, 0));
    return rgb;
  }

  py::tuple step(const py::array& actions) {
    const py::array_t<std::int64_t> checked = checkedActions(actions);
    const py::tuple stepped = stepOf(env_, numEnvs(), checked.data());
    return py::make_tuple(stepped[0], stepped[1], stepped[2], stepped[3], infos());
  }

 private:
  py::array_t<std::int64_t> checkedActions(const py::array& actions) const {
    const char kind = actions.dtype().kind();
    if (kind != 'i' && kind != 'u')
      throw py::type_error("actions must be integers, got dtype " +
                           std::string(py::str(actions.dtype())));
    if (actions.ndim() != 1 || actions.shape(0) != numEnvs()) {
      std::string got = "(";
      for (py::ssize_t d = 0; d < actions.ndim(); ++d)
        got += (d ? ", " : "") + std::to_string(actions.shape(d));
      throw py::value_error("actions must have shape (" + std::to_string(numEnvs()) + ",), got " +
                            got + (actions.ndim() == 1 ? ",)" : ")"));
    }
    return py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>(actions);
  }

  // What the world made of the step besides the observation, slot by slot.
  py::dict infos() const {
    const ObservationBatch& b = env_.lastBatch();
    py::dict infos;
    infos["cell"] = py::array_t<std::int32_t>(b.cell.size(), b.cell.data());
    infos["serving_site"] = py::array_t<std::int32_t>(b.serving_site.size(), b.serving_site.data());
    py::array_t<bool> reliable(b.size());
    for (std::size_t i = 0; i < b.size(); ++i)
      reliable.mutable_data()[i] = (b.flags[i] & kReliable) != 0;
    infos["reliable"] = reliable;
    infos["length_m"] = py::array_t<double>(b.length_m.size(), b.length_m.data());
    infos["reliable_length_m"] =
        py::array_t<double>(b.reliable_length_m.size(), b.reliable_length_m.data());
    return infos;
  }

  LoadedScenario loaded_;
  const Scenario& scenario_;
  VectorEnv env_;
  std::unique_ptr<EnvFigure> figure_;  // made on the first render()
};

// A scenario's fleet (gym_env/fleet_env.h) over numpy arrays, agents in mission order.
class PythonFleetEnv {
 public:
  PythonFleetEnv(const std::string& scenario_path, std::uint64_t seed)
      : loaded_(scenario_path), env_(*loaded_.scenario, *loaded_.radio, seed) {}

  std::vector<std::string> agentIds() const {
    std::vector<std::string> ids;
    for (int a = 0; a < env_.agents(); ++a) ids.push_back(env_.agentId(a));
    return ids;
  }
  int observationSize() const { return env_.observationSize(); }
  int actionCount() const { return env_.actionCount(); }
  py::tuple bounds() const { return boundsOf(env_); }
  py::array_t<float> reset(std::optional<std::uint64_t> seed) {
    return resetOf(env_, env_.agents(), seed);
  }
  // actions: one per agent (those of agents no longer flying are ignored).
  py::tuple step(const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& a) {
    if (a.ndim() != 1 || a.shape(0) != env_.agents()) throw py::value_error("one action per agent");
    return stepOf(env_, env_.agents(), a.data());
  }
  std::vector<int> cells() const {
    std::vector<int> cells;
    for (int a = 0; a < env_.agents(); ++a) cells.push_back(env_.cell(a));
    return cells;
  }
  std::vector<std::pair<int, int>> conflicts() const { return env_.conflicts(); }

 private:
  LoadedScenario loaded_;
  FleetEnv env_;
};

// The exact optimum of a scenario (planner/exact_optimum.h) as plain Python: its route
// flown once from the take-off, the actions that fly it, its metrics and V(s).
py::dict optimum(const std::string& scenario_path) {
  const LoadedScenario loaded(scenario_path);
  const Scenario& scenario = *loaded.scenario;
  GridWorld world(scenario, *loaded.radio);
  const OptimalPlan plan = exactPlan(world, scenario.learning.gamma);
  py::list actions;
  const Rollout route = rollout(
      world,
      [&](const Observation& o) {
        const int a = plan.policy[static_cast<std::size_t>(o.mdp_state)];
        actions.append(a);
        return a;
      },
      0);
  py::list path;
  for (const Cell& c : route.path) path.append(py::make_tuple(c.x, c.y, c.z));
  py::dict result;
  result["actions"] = actions;
  result["path"] = path;
  result["return"] = route.stats.episode_return;
  result["steps"] = route.stats.steps;
  result["length_m"] = route.stats.length_m;
  result["reliable_length_m"] = route.stats.reliable_length_m;
  result["coverage_reliability"] = route.stats.coverageReliability();
  result["reached_goal"] = route.stats.reached_goal;
  result["values"] = py::array_t<double>(plan.values.size(), plan.values.data());
  return result;
}

// Table II's metrics of a route given as actions from the take-off (the paths the
// tables measure: energy, outage, handovers and the rest, as `train` reports them).
py::dict evaluate(const std::vector<int>& actions, const std::string& scenario_path) {
  const LoadedScenario loaded(scenario_path);
  const Scenario& scenario = *loaded.scenario;
  const ChannelModel* model = loaded.model.get();
  GridWorld world(scenario, *loaded.radio);
  Experiment experiment;
  experiment.channel_model = scenario.channel.model;
  experiment.optimum = planOptimal(scenario, world, 0);
  RunResult route;
  route.algorithm = "route";
  route.greedy.path.push_back(world.reset(0).position);
  for (std::size_t i = 0; i < actions.size(); ++i) {
    if (world.done())
      throw py::value_error("action " + std::to_string(i) + " comes after the episode ended");
    if (actions[i] < 0 || actions[i] >= world.actionCount())
      throw py::value_error("action " + std::to_string(i) + " (" + std::to_string(actions[i]) +
                            ") is outside the action set (0.." +
                            std::to_string(world.actionCount() - 1) + ")");
    route.greedy.path.push_back(world.step(actions[i]).observation.position);
  }
  route.greedy.stats = world.stats();
  experiment.runs.push_back(route);
  ResultsTable table = summarise(scenario, experiment, {"route"});
  HandoverCounter handovers(scenario, *model);
  addHandovers(table, handovers);
  OutageCounter outages(scenario, *model);
  addOutages(table, outages);
  const AlgorithmSummary& row = table.rows.front();
  py::dict metrics;
  for (int m = 0; m < kPathMetricCount; ++m)
    if (table.shows(static_cast<PathMetric>(m)))
      metrics[pathMetrics()[static_cast<std::size_t>(m)].key] =
          row.per_run.front()[static_cast<std::size_t>(m)];
  metrics["reached_goal"] = route.greedy.stats.reached_goal;
  metrics["optimal_return"] = row.optimal_return;
  return metrics;
}

}  // namespace
}  // namespace skyroute

PYBIND11_MODULE(_skyroute, m) {
  m.doc() = "skyroute's environments stepped in C++ (see the package skyroute)";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const skyroute::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  py::class_<skyroute::PythonVectorEnv>(m, "VectorEnvCore")
      .def(py::init<const std::string&, int, std::uint64_t, bool>(), py::arg("scenario"),
           py::arg("num_envs"), py::arg("seed"), py::arg("autoreset"))
      .def_property_readonly("num_envs", &skyroute::PythonVectorEnv::numEnvs)
      .def_property_readonly("observation_size", &skyroute::PythonVectorEnv::observationSize)
      .def_property_readonly("action_count", &skyroute::PythonVectorEnv::actionCount)
      .def_property_readonly("name", &skyroute::PythonVectorEnv::name)
      .def_property_readonly("grid_shape", &skyroute::PythonVectorEnv::gridShape)
      .def("bounds", &skyroute::PythonVectorEnv::bounds)
      .def("reset", &skyroute::PythonVectorEnv::reset, py::arg("seed") = py::none())
      .def("step", &skyroute::PythonVectorEnv::step, py::arg("actions"))
      .def("render", &skyroute::PythonVectorEnv::render);
  py::class_<skyroute::PythonFleetEnv>(m, "FleetEnvCore")
      .def(py::init<const std::string&, std::uint64_t>(), py::arg("scenario"), py::arg("seed"))
      .def_property_readonly("agent_ids", &skyroute::PythonFleetEnv::agentIds)
      .def_property_readonly("observation_size", &skyroute::PythonFleetEnv::observationSize)
      .def_property_readonly("action_count", &skyroute::PythonFleetEnv::actionCount)
      .def("bounds", &skyroute::PythonFleetEnv::bounds)
      .def("reset", &skyroute::PythonFleetEnv::reset, py::arg("seed") = py::none())
      .def("step", &skyroute::PythonFleetEnv::step, py::arg("actions"))
      .def("cells", &skyroute::PythonFleetEnv::cells)
      .def("conflicts", &skyroute::PythonFleetEnv::conflicts);
  m.def("optimum", &skyroute::optimum, py::arg("scenario"));
  m.def("evaluate", &skyroute::evaluate, py::arg("actions"), py::arg("scenario"));
  skyroute::addLearnerBindings(m);
}
