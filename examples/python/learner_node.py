#!/usr/bin/env python3
"""A learner written in Python on skyroute's runs (docs/python.md, "A learner in
Python"): tabular Q-learning (the paper's eq. 1) in numpy, epsilon-greedy with the
scenario's exponential schedule, served under the name py_qlearning (called once per
environment) and py_qlearning_batch (once per tick for all its environments).

As the learner process of a distributed run, beside the world and channel processes:
    skyroute launch scenarios/paper.yaml --algo py_qlearning,qlearning,optimal \\
        --learner-exe "python3 examples/python/learner_node.py" --out results
In this process, the same bits:
    python3 examples/python/learner_node.py --inproc scenarios/paper.yaml --out results
"""
import sys

import numpy as np

import skyroute


class PyQLearning:
    """One (name, seed) learner over setup.envs environments sharing its table."""

    def __init__(self, setup):
        self.setup = setup
        self.rng = np.random.default_rng(setup.seed)  # its own stream: the same bits anywhere
        self.layers = setup.world_states // (setup.grid_shape[0] * setup.grid_shape[1])
        self.q = np.zeros((setup.world_states, setup.action_count))
        self.state = [0] * setup.envs
        self.action = [0] * setup.envs
        self.episode = [0] * setup.envs

    def epsilon(self, episode):
        s = self.setup
        decay = (s.epsilon_end / s.epsilon_start) ** (min(episode, s.epsilon_decay_episodes) /
                                                      s.epsilon_decay_episodes)
        return s.epsilon_start * decay

    def _state(self, observation):
        return skyroute.state_of(observation, self.setup.grid_shape, self.layers)

    def _choose(self, env, state):
        if self.rng.random() < self.epsilon(self.episode[env]):
            action = int(self.rng.integers(self.setup.action_count))
        else:
            action = int(np.argmax(self.q[state]))
        self.state[env], self.action[env] = state, action
        return action

    def begin_episode(self, env, episode, observation):
        self.episode[env] = episode
        return self._choose(env, self._state(observation))

    def observe(self, env, reward, observation, terminated, truncated):
        state, action, next_state = self.state[env], self.action[env], self._state(observation)
        target = reward if terminated else reward + self.setup.gamma * self.q[next_state].max()
        self.q[state, action] += self.setup.alpha * (target - self.q[state, action])
        if terminated or truncated:
            return None
        return self._choose(env, next_state)

    def greedy_action(self, observation):
        return int(np.argmax(self.q[self._state(observation)]))

    def exploration_rate(self, env):
        return self.epsilon(self.episode[env])

    def state_values(self):
        return self.q.max(axis=1)


class PyQLearningBatch(PyQLearning):
    """The same learner answering all its environments of a tick in one call (act), as
    a batched policy (a network evaluated on the whole batch) would: the rows are the
    environments, `starts` marks a first observation, `episodes` is -1 for an idle one.
    Taken row by row in order, it gives py_qlearning's bits."""

    def act(self, observations, rewards, terminations, truncations, starts, episodes):
        actions = np.zeros(len(observations), dtype=np.int64)
        for env in np.flatnonzero(episodes >= 0):
            if starts[env]:
                actions[env] = self.begin_episode(env, int(episodes[env]), observations[env])
            else:
                answer = self.observe(env, rewards[env], observations[env], terminations[env],
                                      truncations[env])
                actions[env] = -1 if answer is None else answer
        return actions


LEARNERS = {"py_qlearning": PyQLearning, "py_qlearning_batch": PyQLearningBatch}


def main(argv):
    if argv[:1] == ["--inproc"]:  # the in-process run, for comparison
        import argparse
        parser = argparse.ArgumentParser(description="py_qlearning in this process")
        parser.add_argument("--inproc", action="store_true")
        parser.add_argument("scenario")
        parser.add_argument("--algo", default="py_qlearning,optimal")
        parser.add_argument("--seeds")
        parser.add_argument("--parallel-envs", type=int)
        parser.add_argument("--out", required=True)
        args = parser.parse_args(argv)
        skyroute.train(args.scenario, args.algo, learners=LEARNERS, seeds=args.seeds,
                       parallel_envs=args.parallel_envs, out=args.out)
        return 0
    return skyroute.LearnerNode(LEARNERS).run()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
