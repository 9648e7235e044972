"""A scenario's fleet (its fleet: block) as a multi-agent environment with PettingZoo's
Parallel API: every mission an agent, named by its id, all moving at once
(gym_env/fleet_env.h; docs/python.md says what is simplified against the planners).

    env = skyroute.make_fleet("scenarios/paper_fleet.yaml", seed=0)
    observations, infos = env.reset(seed=0)
    while env.agents:
        actions = {agent: policy(observations[agent]) for agent in env.agents}
        observations, rewards, terminations, truncations, infos = env.step(actions)

An agent whose episode ended leaves env.agents, as PettingZoo's parallel environments
do; infos[agent]["conflicts"] lists the agents closer than the separation after the
step. With pettingzoo importable the class is a pettingzoo.ParallelEnv.
"""
import numpy as np

from . import _skyroute, spaces

try:
    import pettingzoo
except ImportError:
    pettingzoo = None

_ParallelBase = pettingzoo.ParallelEnv if pettingzoo is not None else object


class FleetEnv(_ParallelBase):
    metadata = {"name": "skyroute_fleet_v0", "render_modes": []}

    def __init__(self, scenario, seed=0):
        self._core = _skyroute.FleetEnvCore(scenario, seed)
        self.possible_agents = list(self._core.agent_ids)
        self.agents = []
        low, high = self._core.bounds()
        self._observation_space = spaces.box(low, high)
        self._action_space = spaces.discrete(self._core.action_count)
        self.render_mode = None

    def observation_space(self, agent):
        return self._observation_space

    def action_space(self, agent):
        return self._action_space

    def _infos(self, agents):
        cells = self._core.cells()
        index = {agent: i for i, agent in enumerate(self.possible_agents)}
        near = {agent: [] for agent in agents}
        for a, b in self._core.conflicts():
            for one, other in ((a, b), (b, a)):
                if self.possible_agents[one] in near:
                    near[self.possible_agents[one]].append(self.possible_agents[other])
        return {agent: {"cell": cells[index[agent]], "conflicts": near[agent]}
                for agent in agents}

    def reset(self, seed=None, options=None):
        observations = self._core.reset(seed)
        self.agents = list(self.possible_agents)
        return ({agent: observations[i] for i, agent in enumerate(self.possible_agents)},
                self._infos(self.agents))

    def step(self, actions):
        if not self.agents:
            raise ValueError("step after every agent's episode ended: call reset() first")
        if set(actions) != set(self.agents):
            missing = sorted(set(self.agents) - set(actions))
            extra = sorted(set(actions) - set(self.agents))
            raise ValueError(f"actions must name exactly the agents flying: missing {missing}, "
                             f"not flying {extra}")
        batch = np.zeros(len(self.possible_agents), dtype=np.int64)
        for i, agent in enumerate(self.possible_agents):
            if agent in actions:
                action = actions[agent]
                if not isinstance(action, (int, np.integer)) or isinstance(action, bool):
                    raise TypeError(f"agent {agent}: action must be an integer, got "
                                    f"{type(action).__name__}")
                batch[i] = action
        observations, rewards, terminated, truncated = self._core.step(batch)
        flying = self.agents
        index = {agent: i for i, agent in enumerate(self.possible_agents)}
        result = (
            {a: observations[index[a]] for a in flying},
            {a: float(rewards[index[a]]) for a in flying},
            {a: bool(terminated[index[a]]) for a in flying},
            {a: bool(truncated[index[a]]) for a in flying},
            self._infos(flying),
        )
        self.agents = [a for a in flying if not (terminated[index[a]] or truncated[index[a]])]
        return result

    def close(self):
        pass


def make_fleet(scenario, seed=0):
    """The fleet of the scenario file as a parallel multi-agent environment."""
    from . import _scenario_path
    return FleetEnv(_scenario_path(scenario), seed)
