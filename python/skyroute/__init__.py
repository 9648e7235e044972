"""skyroute from Python: skyroute's single-UAV environments stepped in C++, with the
Gymnasium API (docs/python.md).

    import skyroute
    envs = skyroute.make_vector("scenarios/paper.yaml", num_envs=64, seed=0)
    observations, infos = envs.reset(seed=0)
    observations, rewards, terminations, truncations, infos = envs.step(actions)

make_vector's stepping runs in C++ for the whole batch (gym_env/vector_env.h), with
Gymnasium 1.0's next-step autoreset; make() is one environment, the same bits as slot 0
of a batch with its seed. When the gymnasium package is importable the environments are
gymnasium.Env and gymnasium.vector.VectorEnv objects with gymnasium.spaces, registered
as skyroute/Paper-v0 and one id per scenario file (skyroute/IdealDisc-v0 for
ideal_disc.yaml); without it, the same methods and skyroute.spaces' plain spaces.
"""
import os

import numpy as np

from . import _skyroute, spaces
from .results import read_results

try:
    import gymnasium
except ImportError:
    gymnasium = None

_EnvBase = gymnasium.Env if gymnasium is not None else object
_VectorBase = gymnasium.vector.VectorEnv if gymnasium is not None else object

INFO_KEYS = ("cell", "serving_site", "reliable", "length_m", "reliable_length_m")


def scenarios_dir():
    """The scenario files: installed beside the package, else the source tree's."""
    beside = os.path.join(os.path.dirname(__file__), "scenarios")
    if os.path.isdir(beside):
        return beside
    from . import _paths
    return _paths.SOURCE_SCENARIOS


def _scenario_path(scenario):
    path = os.fspath(scenario)
    if not os.path.exists(path) and os.path.exists(os.path.join(scenarios_dir(), path)):
        return os.path.join(scenarios_dir(), path)  # a bare name such as "paper.yaml"
    return path


def _render_mode(mode):
    if mode not in (None, "rgb_array"):
        raise ValueError(f"render_mode must be None or 'rgb_array', got {mode!r}")
    return mode


def _seed(seed):
    if seed is None:
        return None
    if isinstance(seed, (list, tuple)):  # Gymnasium's per-env seeds: slot i takes seed + i
        if list(seed) != list(range(seed[0], seed[0] + len(seed))):
            raise ValueError("per-env seeds must be consecutive (slot i resets with seed + i)")
        seed = seed[0]
    if not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    return int(seed)


class VectorEnv(_VectorBase):
    """num_envs single-UAV environments of one scenario, stepped together in C++."""

    metadata = {"render_modes": ["rgb_array"], "autoreset_mode": "NextStep"}

    def __init__(self, scenario, num_envs, seed=0, render_mode="rgb_array"):
        self._core = _skyroute.VectorEnvCore(_scenario_path(scenario), int(num_envs),
                                             _seed(seed), True)
        self.num_envs = self._core.num_envs
        self.grid_shape = self._core.grid_shape  # (columns, rows) of the map's cells
        low, high = self._core.bounds()
        self.single_observation_space = spaces.box(low, high)
        self.single_action_space = spaces.discrete(self._core.action_count)
        self.observation_space = spaces.batched_box(low, high, self.num_envs)
        self.action_space = spaces.batched_discrete(self._core.action_count, self.num_envs)
        self.render_mode = _render_mode(render_mode)
        if gymnasium is not None and hasattr(gymnasium.vector, "AutoresetMode"):
            self.metadata = dict(self.metadata,
                                 autoreset_mode=gymnasium.vector.AutoresetMode.NEXT_STEP)

    def reset(self, *, seed=None, options=None):
        return self._core.reset(_seed(seed)), {}

    def step(self, actions):
        observations, rewards, terminations, truncations, infos = self._core.step(
            np.asarray(actions))
        for key in INFO_KEYS:  # Gymnasium's vector infos: every env has every key
            infos["_" + key] = np.ones(self.num_envs, dtype=bool)
        return observations, rewards, terminations, truncations, infos

    def render(self):
        """The map over its RSRP heatmap with the first 8 environments' paths this
        episode: an RGB array (height, width, 3) of uint8; None with render_mode None."""
        return self._core.render() if self.render_mode else None

    def close(self, **kwargs):
        pass


class Env(_EnvBase):
    """One single-UAV environment; a step after the end is refused until reset()."""

    metadata = {"render_modes": ["rgb_array"]}

    def __init__(self, scenario, seed=0, render_mode="rgb_array"):
        self._core = _skyroute.VectorEnvCore(_scenario_path(scenario), 1, _seed(seed), False)
        self.grid_shape = self._core.grid_shape  # (columns, rows) of the map's cells
        low, high = self._core.bounds()
        self.observation_space = spaces.box(low, high)
        self.action_space = spaces.discrete(self._core.action_count)
        self.render_mode = _render_mode(render_mode)

    def reset(self, *, seed=None, options=None):
        return self._core.reset(_seed(seed))[0], {}

    def step(self, action):
        if not isinstance(action, (int, np.integer)) or isinstance(action, bool):
            raise TypeError(f"action must be an integer, got {type(action).__name__}")
        observations, rewards, terminations, truncations, infos = self._core.step(
            np.asarray([action], dtype=np.int64))
        info = {key: infos[key][0].item() for key in INFO_KEYS}
        return (observations[0], float(rewards[0]), bool(terminations[0]),
                bool(truncations[0]), info)

    def render(self):
        """The map with this episode's path so far: RGB (height, width, 3) uint8."""
        return self._core.render() if self.render_mode else None

    def close(self):
        pass


def make_vector(scenario, num_envs, seed=0, render_mode="rgb_array"):
    """A batch of num_envs environments of the scenario file (slot i seeded seed + i)."""
    return VectorEnv(scenario, num_envs, seed, render_mode)


def make(scenario, seed=0, render_mode="rgb_array"):
    """One environment of the scenario file."""
    return Env(scenario, seed, render_mode)


def optimum(scenario):
    """The scenario's exact optimum (planner/exact_optimum.h): a dict of its route flown
    from the take-off ("actions", "path" as (x, y, layer) cells, take-off first), its
    "return", "steps", "length_m", "reliable_length_m", "coverage_reliability",
    "reached_goal", and "values", V(s) per state as a numpy array."""
    return _skyroute.optimum(_scenario_path(scenario))


def evaluate(actions, scenario):
    """Table II's metrics of the route the actions fly from the take-off (as `train`
    reports a greedy path: length, coverage reliability, energy, outage, handovers and
    the rest the scenario's channel gives, return and gap to the optimum), a dict keyed
    as summary.json; "reached_goal" says whether the actions reach the destination."""
    return _skyroute.evaluate([int(a) for a in actions], _scenario_path(scenario))


def _environment_id(file_name):
    stem = os.path.splitext(file_name)[0]
    return "skyroute/" + "".join(part.capitalize() for part in stem.split("_")) + "-v0"


def _register():
    """Every scenario file as a Gymnasium environment id (skyroute/Paper-v0, ...)."""
    if gymnasium is None or not os.path.isdir(scenarios_dir()):
        return
    for file_name in sorted(os.listdir(scenarios_dir())):
        if not file_name.endswith(".yaml"):
            continue
        env_id = _environment_id(file_name)
        if env_id in gymnasium.registry:
            continue
        path = os.path.join(scenarios_dir(), file_name)
        gymnasium.register(id=env_id, entry_point=Env, kwargs={"scenario": path},
                           vector_entry_point=VectorEnv)


_register()

from .fleet import FleetEnv, make_fleet  # noqa: E402 (after _scenario_path, which it uses)
from .learners import LearnerNode, state_of, train  # noqa: E402
