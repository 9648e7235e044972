"""Learners written in Python on skyroute's runs (docs/python.md, "A learner in
Python"): a class registered under a name that --algo then accepts, trained by the
lockstep as the C++ learners are, with their learning curves, greedy paths, Table II
and result files.

    class MyLearner:
        def __init__(self, setup): ...                   # one per (name, seed)
        def begin_episode(self, env, episode, observation): return action
        def observe(self, env, reward, observation, terminated, truncated):
            return action                                # ignored at the episode's end
        def greedy_action(self, observation): return action
        # optional: exploration_rate(env) -> float, state_values() -> world_states floats

    skyroute.train("paper.yaml", ["my_learner"], learners={"my_learner": MyLearner},
                   seeds=[1], out="results")             # in this process
    skyroute.LearnerNode({"my_learner": MyLearner}).run()  # the learner process of
    # `skyroute launch paper.yaml --algo my_learner --learner-exe "python3 this.py"`

Observations are those of make_vector (float32 arrays); `setup` holds name, seed, envs,
action_count, observation_size, observation_low/high, grid_shape, world_states,
episodes, alpha, gamma, epsilon_start/end/decay_episodes and the scenario's path. A
learner keeps its randomness its own (seeded from setup.seed): the in-process run and
the distributed one then give the same bits. An exception in a learner ends the run
with the learner's name and Python's message.
"""
import os
import sys

import numpy as np

from . import _skyroute
from .results import read_results


def _register(learners):
    for name, factory in dict(learners or {}).items():
        _skyroute.register_learner(str(name), factory)


def _names(items):
    if isinstance(items, str):
        return items
    return ",".join(str(item) for item in items)


def state_of(observations, grid_shape, layers=1):
    """The world state (layer * cells + row * columns + column) of each observation, from
    its x and y (2 (i + 0.5) / n - 1) and its layer (2 z / (layers - 1) - 1, 0 with one
    layer): what a tabular learner indexes by."""
    obs = np.atleast_2d(np.asarray(observations, dtype=np.float64))
    cols, rows = grid_shape

    def index(value, n):
        return np.rint((value + 1.0) * n / 2.0 - 0.5).astype(np.int64)

    layer = np.rint((obs[:, 2] + 1.0) * (layers - 1) / 2.0).astype(np.int64) if layers > 1 else 0
    states = (layer * rows + index(obs[:, 1], rows)) * cols + index(obs[:, 0], cols)
    return states if np.ndim(observations) > 1 else int(states[0])


def train(scenario, algorithms, learners=None, seeds=None, parallel_envs=None, out=None,
          figures=None, jobs=1):
    """`skyroute train --inproc` in this process, with the Python learners `learners`
    ({name: class}) beside the C++ ones: algorithms and seeds as lists or as the command
    line writes them ("qlearning,my_learner", "1-4"). Writes the result files into `out`
    (and the figures into `figures`) and returns read_results(out), or None without out.
    Bad input raises ValueError with the command line's message."""
    from . import _scenario_path
    _register(learners)
    status = _skyroute.train(_scenario_path(scenario), _names(algorithms),
                             "" if seeds is None else _names(seeds), int(parallel_envs or 0),
                             "" if out is None else str(out),
                             "" if figures is None else str(figures), int(jobs))
    if status != 0:
        raise RuntimeError(f"the run's report failed with exit status {status}")
    return read_results(out) if out is not None else None


class LearnerNode:
    """The learner process of a launched run (as skyroute-learner), serving the learners
    `learners` ({name: class}) and skyroute's own: `skyroute launch SCENARIO --algo NAME
    --learner-exe "python3 SCRIPT"` starts the script, which calls run()."""

    def __init__(self, learners):
        self._learners = dict(learners)

    def run(self, argv=None):
        """Runs the process on the command line launch gives (sys.argv by default; --help
        lists it) and returns its exit status, for sys.exit."""
        _register(self._learners)
        # The QoS profiles beside the package (the binaries' copy is beside them, not
        # beside the Python interpreter); --qos or SKYROUTE_QOS still choose another.
        qos = os.path.join(os.path.dirname(os.path.abspath(__file__)), "skyroute_qos.xml")
        if os.path.exists(qos):
            os.environ.setdefault("SKYROUTE_QOS", qos)
        args = list(sys.argv) if argv is None else [sys.argv[0] if sys.argv else "learner",
                                                    *argv]
        return _skyroute.learner_process_main([str(a) for a in args])
